/**
 * @file debug.h
 * DEBUG_PRINT as in src/utils/interface/debug.h (console over radio/USB):
 * define DEBUG_MODULE before including it.
 */
#ifndef PB_HOST_DEBUG_H
#define PB_HOST_DEBUG_H

#include "console.h"

#ifdef DEBUG_MODULE
#define DEBUG_FMT(fmt) DEBUG_MODULE ": " fmt
#endif
#ifndef DEBUG_FMT
#define DEBUG_FMT(fmt) fmt
#endif

#define DEBUG_PRINT(fmt, ...) consolePrintf(DEBUG_FMT(fmt), ##__VA_ARGS__)

#endif /* PB_HOST_DEBUG_H */
