/**
 * @file console.h
 * Declaration of consolePrintf (src/modules/interface/console.h): text to the ground console.
 */
#ifndef PB_HOST_CONSOLE_H
#define PB_HOST_CONSOLE_H

int consolePrintf(const char* format, ...) __attribute__((format(printf, 1, 2)));

#endif /* PB_HOST_CONSOLE_H */
