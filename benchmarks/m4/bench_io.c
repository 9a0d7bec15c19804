/**
 * @file bench_io.c
 * Semihosting calls: r0 = operation, r1 = argument, bkpt 0xAB.
 */
#include "bench_io.h"

#include <string.h>

#define SYS_WRITE0 0x04
#define SYS_EXIT 0x18
#define ADP_STOPPED_APPLICATION_EXIT 0x20026
#define ADP_STOPPED_RUN_TIME_ERROR 0x20023

static uint32_t semihost(uint32_t op, uint32_t arg) {
  register uint32_t r0 __asm("r0") = op;
  register uint32_t r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void benchWrite(const char* text) {
  semihost(SYS_WRITE0, (uint32_t)(uintptr_t)text);
}

void benchWriteU32(uint32_t value) {
  char buf[11];
  int i = 10;
  buf[i] = '\0';
  do {
    buf[--i] = (char)('0' + value % 10u);
    value /= 10u;
  } while (value != 0u);
  benchWrite(&buf[i]);
}

void benchWriteFloatBits(float value) {
  uint32_t bits;
  memcpy(&bits, &value, sizeof(bits));
  char buf[9];
  for (int i = 0; i < 8; i++) {
    const uint32_t nibble = (bits >> (28 - 4 * i)) & 0xFu;
    buf[i] = (char)(nibble < 10u ? '0' + nibble : 'a' + nibble - 10u);
  }
  buf[8] = '\0';
  benchWrite(buf);
}

void benchExit(int success) {
  semihost(SYS_EXIT, success ? ADP_STOPPED_APPLICATION_EXIT : ADP_STOPPED_RUN_TIME_ERROR);
  for (;;) {
  }
}
