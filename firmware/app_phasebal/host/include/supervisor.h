/**
 * @file supervisor.h
 * Declarations of src/modules/interface/supervisor.h (crazyflie-firmware 2026.08) used by the app.
 */
#ifndef PB_HOST_SUPERVISOR_H
#define PB_HOST_SUPERVISOR_H

#include <stdbool.h>
#include <stdint.h>

uint16_t supervisorGetInfoBitfield(void);
bool supervisorCanFly(void);
bool supervisorIsFlying(void);
bool supervisorIsTumbled(void);
bool supervisorRequestArming(const bool doArm);
bool supervisorIsArmed();
bool supervisorIsLocked();
bool supervisorIsCrashed();

#endif /* PB_HOST_SUPERVISOR_H */
