/**
 * @file bench_io.h
 * Output of the on-target benchmark through Arm semihosting (bkpt 0xAB):
 * text lines of integers and float bit patterns, parsed by benchmarks/m4bench.py.
 * No printf: nothing here formats a float, so no double code is linked.
 */
#ifndef BENCH_IO_H
#define BENCH_IO_H

#include <stdint.h>

/** Write a NUL-terminated string to the host console (SYS_WRITE0). */
void benchWrite(const char* text);

/** Write an unsigned integer in decimal. */
void benchWriteU32(uint32_t value);

/** Write a float's bit pattern as 8 hex digits (decoded exactly on the host). */
void benchWriteFloatBits(float value);

/** End the QEMU run (SYS_EXIT): success 1 exits QEMU with 0, else with 1. */
void benchExit(int success) __attribute__((noreturn));

#endif /* BENCH_IO_H */
