/**
 * @file host_console.c
 * Host stand-in for the firmware's console (console.c): what the app prints
 * (DEBUG_PRINT) waits in a buffer for the client's console port.
 */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "console.h"
#include "host_exports.h"

#define CONSOLE_SIZE 8192

static char consoleBuf[CONSOLE_SIZE];
static int consoleLen;

int consolePrintf(const char* format, ...) {
  char line[256];
  va_list ap;
  va_start(ap, format);
  const int n = vsnprintf(line, sizeof(line), format, ap);
  va_end(ap);
  const int len = (int)strlen(line);
  if (consoleLen + len < CONSOLE_SIZE) {
    memcpy(consoleBuf + consoleLen, line, (size_t)len);
    consoleLen += len;
  }
  return n;
}

int32_t pbHostConsoleRead(char* buf, int32_t cap) {
  if (buf == NULL || cap <= 0) {
    return 0;
  }
  int32_t n = consoleLen < cap ? consoleLen : cap;
  memcpy(buf, consoleBuf, (size_t)n);
  memmove(consoleBuf, consoleBuf + n, (size_t)(consoleLen - n));
  consoleLen -= n;
  return n;
}
