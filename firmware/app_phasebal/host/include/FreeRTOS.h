/**
 * @file FreeRTOS.h
 * Declaration-only stand-in for the subset of FreeRTOS (kernel 10.x as
 * vendored by crazyflie-firmware 2026.08, port GCC/ARM_CM4F) and of the
 * firmware's FreeRTOSConfig.h that app_phasebal uses. On the host the
 * definitions are in host/src/host_freertos.c; on the drone, the firmware's.
 */
#ifndef PB_HOST_FREERTOS_H
#define PB_HOST_FREERTOS_H

#include <stdint.h>

typedef uint32_t TickType_t;
typedef long BaseType_t;
typedef unsigned long UBaseType_t;

#define pdFALSE ((BaseType_t)0)
#define pdTRUE ((BaseType_t)1)

#define configTICK_RATE_HZ ((TickType_t)1000)

/* From the firmware's FreeRTOSConfig.h: ms and Hz to ticks (1 tick = 1 ms). */
#define M2T(X) ((unsigned int)(X))
#define F2T(X) ((unsigned int)((configTICK_RATE_HZ / (X))))
#define T2M(X) ((unsigned int)(X))

#endif /* PB_HOST_FREERTOS_H */
