/**
 * @file commander.h
 * Declarations of src/modules/interface/commander.h (crazyflie-firmware 2026.08).
 */
#ifndef PB_HOST_COMMANDER_H
#define PB_HOST_COMMANDER_H

#include <stdbool.h>
#include <stdint.h>

#include "stabilizer_types.h"

#define COMMANDER_PRIORITY_DISABLE 0
#define COMMANDER_PRIORITY_LOWEST 1
#define COMMANDER_PRIORITY_HIGHLEVEL 1
#define COMMANDER_PRIORITY_CRTP 2
#define COMMANDER_PRIORITY_EXTRX 3

void commanderSetSetpoint(setpoint_t* setpoint, int priority);
int commanderGetActivePriority(void);
void commanderRelaxPriority(void);
uint32_t commanderGetInactivityTime(void);

#endif /* PB_HOST_COMMANDER_H */
