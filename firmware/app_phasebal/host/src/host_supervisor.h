/**
 * @file host_supervisor.h
 * The host model of the firmware's supervisor (supervisor.c and
 * supervisor_state_machine.c of crazyflie-firmware 2026.08): the same states,
 * conditions and transitions, updated at the firmware's 25 Hz from what the
 * host physics measures. The firmware API it implements is in supervisor.h;
 * this header is what host_stabilizer.c feeds it and the other host modules
 * ask of it.
 */
#ifndef PB_HOST_SUPERVISOR_INTERNAL_H
#define PB_HOST_SUPERVISOR_INTERNAL_H

#include <stdbool.h>
#include <stdint.h>

/** Supervisor states, in the firmware's order (supervisorState_t). */
typedef enum {
  pbSupNotInitialized = 0,
  pbSupPreFlChecksNotPassed,
  pbSupPreFlChecksPassed,
  pbSupArming,
  pbSupReadyToFly,
  pbSupFlying,
  pbSupLanded,
  pbSupReset,
  pbSupWarningLevelOut,
  pbSupExceptFreeFall,
  pbSupLocked,
  pbSupCrashed,
  pbSupNrOfStates
} pbSupervisorState_t;

/** What one supervisor update sees (supervisorUpdate's sensors and setpoint). */
typedef struct {
  float acc[3];            /* body-frame accelerometer, g (1 g up when at rest) */
  bool thrustOverIdle;     /* a motor runs above powerDist.idleThrust */
  uint32_t setpointAgeMs;  /* tick now - timestamp of the setpoint in effect */
  int hlPlannerState;      /* 0 disabled, 1 idle (stopped), 2 flying, 3 landing */
  bool hlTrajectoryFinished;
} pbSupervisorInput_t;

/** Supervisor period (RATE_SUPERVISOR, 25 Hz), ms. */
#define PB_SUPERVISOR_PERIOD_MS 40u

void pbSupervisorUpdate(uint32_t tick, const pbSupervisorInput_t* in);
pbSupervisorState_t pbSupervisorState(void);
/** supervisorAreMotorsAllowedToRun. */
bool pbSupervisorMotorsAllowed(void);
/** WarningLevelOut: x/y dropped, roll/pitch level, yaw rate 0, z kept. */
bool pbSupervisorLevelOut(void);
/** The CRTP emergency stop (supervisor port, localization port): latched. */
void pbSupervisorEmergencyStop(void);
/** CRTP emergency-stop watchdog notification (armed from the first one: 1 s). */
void pbSupervisorEmergencyStopWatchdog(uint32_t tick);
/** supervisorRequestCrashRecovery(doRecovery). */
bool pbSupervisorRequestCrashRecovery(bool doRecovery);
/** Name of the current state, as the firmware's console prints it. */
const char* pbSupervisorStateName(void);

#endif /* PB_HOST_SUPERVISOR_INTERNAL_H */
