/**
 * @file host_pm.c
 * Host stand-in for the firmware's power management (pm_stm32f4.c): a battery
 * that sags with flight time (or the voltage the simulation sets), the charge
 * level by the firmware's LiPo table, and the low-power state after 5 s below
 * pm.lowVoltage.
 */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "host_state.h"
#include "log.h"
#include "param.h"
#include "pm.h"

static float vbatLog = 4.1f;            /* pm.vbat (V) */
static int8_t pmStateLog;           /* pm.state: 0 battery, 3 low power */
static uint8_t batteryLevelLog;     /* pm.batteryLevel, % */
static uint16_t vbatMvLog;          /* pm.vbatMV */
static float pmLowVoltage = 3.2f;   /* pm.lowVoltage (V) */
static float pmCriticalLowVoltage = 3.0f;
static uint32_t batteryLowTick;      /* last pm task tick with the voltage above pm.lowVoltage */
static float batteryOverride = -1.0f;   /* V, set by the simulation; <= 0: the sag model;
                                         * NaN: a broken reading, passed on as it is */

static bool overridden(float volts) {
  return volts > 0.0f || isnan(volts);
}

/* pm.vbatMV of a reading, 0 for one that is not a voltage (NaN, negative, above 65 V). */
static uint16_t millivolts(float volts) {
  return (volts >= 0.0f && volts < 65.0f) ? (uint16_t)(volts * 1000.0f) : 0u;
}

float pmGetBatteryVoltage(void) {
  return vbatLog;
}

/* The firmware's pm task: low power once the voltage has stayed below pm.lowVoltage
 * for 5 s (DEFAULT_BAT_LOW_DURATION_TO_TRIGGER_SEC of a Crazyflie 2.x). */
bool pmIsBatteryLow(void) {
  return pmStateLog == 3;
}

/* The pm task, every 100 ms: charge level and low-power state (pm_stm32f4.c). */
static void pmTask(void) {
  /* Charge from voltage by the firmware's LiPo table: 0..90 % in 10 % steps. */
  static const float chargeCurve[10] = {3.00f, 3.78f, 3.83f, 3.87f, 3.89f,
                                        3.92f, 3.96f, 4.00f, 4.04f, 4.10f};
  int charge = 0;
  while (charge < 9 && vbatLog > chargeCurve[charge]) {
    charge++;
  }
  batteryLevelLog = (uint8_t)(vbatLog < chargeCurve[0] ? 0 : charge * 10);
  if (vbatLog > pmLowVoltage) {
    batteryLowTick = hostState.tick;
  }
  pmStateLog = hostState.tick - batteryLowTick > 5000u ? 3 : 0; /* lowPower : battery */
}

void hostPmStart(void) {
  batteryLowTick = hostState.tick;
  pmTask();
  vbatMvLog = millivolts(vbatLog);
}

void hostPmStep(double flightSeconds) {
  /* pm.vbatMV is last tick's pm.vbat: the logs are written before the battery steps. */
  vbatMvLog = millivolts(vbatLog);
  vbatLog = overridden(batteryOverride) ? batteryOverride : (float)(4.1 - 0.004 * flightSeconds);
  if (hostState.tick % 100u == 0u) {
    pmTask();
  }
}

void pbHostSetBattery(float volts) {
  batteryOverride = volts;
  vbatLog = overridden(volts) ? volts : vbatLog;
}

/* Names and types as the firmware's (the virtual drone's TOC is the firmware's full list,
 * see sitl/firmware_toc.py). */
PARAM_GROUP_START(pm)
PARAM_ADD_CORE(PARAM_FLOAT | PARAM_PERSISTENT, lowVoltage, &pmLowVoltage)
PARAM_ADD_CORE(PARAM_FLOAT | PARAM_PERSISTENT, criticalLowVoltage, &pmCriticalLowVoltage)
PARAM_GROUP_STOP(pm)

LOG_GROUP_START(pm)
LOG_ADD_CORE(LOG_FLOAT, vbat, &vbatLog)
LOG_ADD(LOG_UINT16, vbatMV, &vbatMvLog)
LOG_ADD_CORE(LOG_INT8, state, &pmStateLog)
LOG_ADD_CORE(LOG_UINT8, batteryLevel, &batteryLevelLog)
LOG_GROUP_STOP(pm)
