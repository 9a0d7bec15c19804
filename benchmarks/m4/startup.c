/**
 * @file startup.c
 * Minimal Cortex-M4F start-up for the on-target benchmark: vector table,
 * .data/.bss set-up, FPU enable, then benchMain(). Any fault ends the run
 * through semihosting with a failure status, so a crash never hangs QEMU.
 */
#include <stdint.h>

#include "bench_io.h"

extern uint32_t _stackTop;
extern uint32_t _dataStart, _dataEnd, _dataLoad, _bssStart, _bssEnd;

int benchMain(void);
void benchResetHandler(void);

#define CPACR (*(volatile uint32_t*)0xE000ED88u)

static void benchFault(void) {
  benchWrite("FAULT\n");
  benchExit(0);
}

void benchResetHandler(void) {
  /* CP10 and CP11 full access: without it the first VFP instruction faults. */
  CPACR |= (0xFu << 20);
  __asm volatile("dsb\n\tisb" ::: "memory");
  const uint32_t* src = &_dataLoad;
  for (uint32_t* dst = &_dataStart; dst < &_dataEnd;) {
    *dst++ = *src++;
  }
  for (uint32_t* dst = &_bssStart; dst < &_bssEnd;) {
    *dst++ = 0u;
  }
  const int ok = benchMain();
  benchExit(ok == 0);
}

typedef void (*benchVector_t)(void);

__attribute__((section(".vectors"), used)) static const benchVector_t VECTORS[16] = {
  (benchVector_t)(uintptr_t)&_stackTop,
  benchResetHandler,
  benchFault, /* NMI */
  benchFault, /* HardFault */
  benchFault, /* MemManage */
  benchFault, /* BusFault */
  benchFault, /* UsageFault */
  0, 0, 0, 0,
  benchFault, /* SVCall */
  benchFault, /* DebugMon */
  0,
  benchFault, /* PendSV */
  benchFault, /* SysTick */
};
