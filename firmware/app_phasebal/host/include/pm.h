/**
 * @file pm.h
 * Battery calls of src/hal/interface/pm.h (crazyflie-firmware 2026.08).
 */
#ifndef PB_HOST_PM_H
#define PB_HOST_PM_H

#include <stdbool.h>

float pmGetBatteryVoltage(void);
bool pmIsBatteryLow(void);

#endif /* PB_HOST_PM_H */
