/**
 * @file host_freertos.c
 * Host stand-in for FreeRTOS and usec_time.c as the app sees them: the app
 * task ("APP", appMain) is a thread; the tick is simulated and lock-stepped
 * (host_exports.h). Exactly one thread runs at a time: the app runs when its
 * vTaskDelayUntil / vTaskDelay / appchannelReceiveDataPacket wait is over and
 * hands back to the simulation at its next wait (a strict semaphore hand-over),
 * so a run is deterministic.
 */
#define _GNU_SOURCE
#include <pthread.h>
#include <semaphore.h>
#include <stddef.h>

#include "FreeRTOS.h"
#include "host_state.h"
#include "task.h"
#include "usec_time.h"

enum { WAIT_START, WAIT_DELAY, WAIT_QUEUE, WAIT_RUNNING, WAIT_EXITED };

static pthread_t appThread;
static sem_t semApp, semHost;
static int started, shutdownFlag, waitKind = WAIT_START;
static uint32_t wakeTick;
static bool (*queueReady)(void); /* the queue a WAIT_QUEUE waits on */
static void (*taskEntry)(void);   /* the task's function: appMain */

static void handToHost(void) {
  sem_post(&semHost);
  sem_wait(&semApp);
  if (shutdownFlag) {
    waitKind = WAIT_EXITED;
    sem_post(&semHost);
    pthread_exit(NULL);
  }
}

static void* appThreadMain(void* arg) {
  (void)arg;
  sem_wait(&semApp);
  if (!shutdownFlag) {
    waitKind = WAIT_RUNNING;
    taskEntry();
  }
  waitKind = WAIT_EXITED;
  sem_post(&semHost);
  return NULL;
}

TickType_t xTaskGetTickCount(void) {
  return hostState.tick;
}

uint64_t usecTimestamp(void) {
  return (uint64_t)hostState.tick * 1000u;
}

void vTaskDelay(const TickType_t ticks) {
  if (ticks == 0u) {
    return;
  }
  wakeTick = hostState.tick + ticks;
  waitKind = WAIT_DELAY;
  handToHost();
}

BaseType_t xTaskDelayUntil(TickType_t* const previous, const TickType_t increment) {
  const TickType_t target = *previous + increment;
  *previous = target;
  if ((int32_t)(target - hostState.tick) <= 0) {
    return pdFALSE;
  }
  wakeTick = target;
  waitKind = WAIT_DELAY;
  handToHost();
  return pdTRUE;
}

void hostTaskInit(void) {
  sem_init(&semApp, 0, 0);
  sem_init(&semHost, 0, 0);
}

bool hostTaskCreate(void (*entry)(void)) {
  if (entry == NULL) {
    return false;
  }
  taskEntry = entry;
  if (pthread_create(&appThread, NULL, appThreadMain, NULL) != 0) {
    return false;
  }
  started = 1;
  return true;
}

bool hostTaskStarted(void) {
  return started != 0;
}

bool hostTaskExited(void) {
  return waitKind == WAIT_EXITED;
}

void hostTaskWaitQueue(uint32_t wakeAt, bool (*ready)(void)) {
  wakeTick = wakeAt;
  queueReady = ready;
  waitKind = WAIT_QUEUE;
  handToHost();
}

void hostTaskRunIfDue(void) {
  bool due = false;
  if (waitKind == WAIT_START) {
    due = true;
  } else if (waitKind == WAIT_DELAY) {
    due = (int32_t)(hostState.tick - wakeTick) >= 0;
  } else if (waitKind == WAIT_QUEUE) {
    due = (queueReady != NULL && queueReady()) ||
          (wakeTick != 0xffffffffu && (int32_t)(hostState.tick - wakeTick) >= 0);
  }
  if (due) {
    waitKind = WAIT_RUNNING;
    sem_post(&semApp);
    sem_wait(&semHost);
  }
}

void hostTaskShutdown(void) {
  if (!started || shutdownFlag) {
    return;
  }
  shutdownFlag = 1;
  if (waitKind != WAIT_EXITED) {
    sem_post(&semApp);
    sem_wait(&semHost);
  }
  pthread_join(appThread, NULL);
}
