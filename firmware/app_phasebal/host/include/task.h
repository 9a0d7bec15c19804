/**
 * @file task.h
 * Declarations of the FreeRTOS task calls app_phasebal uses (kernel 10.x:
 * vTaskDelayUntil is a macro over xTaskDelayUntil).
 */
#ifndef PB_HOST_TASK_H
#define PB_HOST_TASK_H

#include "FreeRTOS.h"

/** Ticks (ms) since the scheduler started. */
TickType_t xTaskGetTickCount(void);

/** Block the calling task for xTicksToDelay ticks. */
void vTaskDelay(const TickType_t xTicksToDelay);

/** Block until *pxPreviousWakeTime + xTimeIncrement, then advance *pxPreviousWakeTime by it. */
BaseType_t xTaskDelayUntil(TickType_t* const pxPreviousWakeTime, const TickType_t xTimeIncrement);

#define vTaskDelayUntil(pxPreviousWakeTime, xTimeIncrement)            \
  do {                                                                 \
    (void)xTaskDelayUntil((pxPreviousWakeTime), (xTimeIncrement));     \
  } while (0)

#endif /* PB_HOST_TASK_H */
