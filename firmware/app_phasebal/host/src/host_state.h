/**
 * @file host_state.h
 * Private to the host platform layer: the state its modules share and the
 * calls between them. Each host_*.c file stands for one crazyflie-firmware
 * module (named in its header comment) and keeps that module's own state
 * static; what more than one of them reads is here, in one struct, as the
 * firmware's globals would be (the tick, the vehicle, the estimate).
 *
 * One loaded copy of the library is one Crazyflie, so the state is static and
 * one instance. Nothing here is exported from the shared library (hidden
 * visibility): the simulation's entry points are in host_exports.h.
 *
 * Host-only: double precision and pthreads are fine in host/src. Nothing in it
 * is firmware code; behaviour follows docs/FIRMWARE_FACTS.md.
 */
#ifndef PB_HOST_STATE_H
#define PB_HOST_STATE_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "host_exports.h"

#pragma GCC visibility push(hidden)

#define HOST_PI 3.14159265358979323846

/** The simulated quadrotor (truth), world frame. */
typedef struct {
  double p[3], v[3], yaw, yawRate; /* m, m/s, rad (wrapped to [-pi, pi)), rad/s */
  bool motorsOn;
} hostQuad_t;

/** What the controller tracks this tick, from the setpoint in effect. */
typedef struct {
  bool motorsOff;
  int modeXY, modeZ, modeYaw;  /* stab_mode_t */
  bool body;
  double pos[3], vel[3], yaw, yawRate;  /* m, m/s, rad, rad/s */
  /* Attitude setpoints (x/y disabled, roll/pitch absolute): the tilt's horizontal force. */
  bool tilt;
  double roll, pitch;                   /* rad; pitch in the legacy sign (nose up +) */
  double thrust;                        /* z disabled: 0..65535, hover at thrustBase */
} hostReference_t;

/** The host state more than one module reads (defined in host_exports.c). */
typedef struct {
  uint32_t tick;          /* simulated FreeRTOS tick, ms (xTaskGetTickCount) */
  uint8_t radioId;        /* low byte of the radio address (configblock) */
  hostQuad_t quad;        /* the vehicle model's truth (host_stabilizer.c) */
  double est[3], estYaw;  /* the estimate: m, rad (host_estimator.c) */
  bool poseEver;          /* an external pose arrived since boot or the last reset */
  uint32_t poseTick;      /* tick of the last external pose */
  double model[PB_MODEL_FIELDS]; /* response model, PB_MODEL_* (pbHostSetModel) */
} hostState_t;

extern hostState_t hostState;

/** Angle wrapped to [-pi, pi), rad. */
static inline double hostWrapPi(double a) {
  return a - 2.0 * HOST_PI * floor((a + HOST_PI) / (2.0 * HOST_PI));
}

/* --- host_freertos.c: the app task and the lock-step hand-over ---------------------- */
/** Semaphores for the hand-over between the simulation and the app task. */
void hostTaskInit(void);
/** Start the app task running entry (a thread, blocked until its first turn), as the
 *  firmware's app handler starts appMain; false if it cannot. */
bool hostTaskCreate(void (*entry)(void));
bool hostTaskStarted(void);
bool hostTaskExited(void);
/** Run the app task until it waits again, if its wait is over. */
void hostTaskRunIfDue(void);
/** The app task waits on a queue until ready() or wakeTick (0xffffffff: forever), as a FreeRTOS
 *  queue receive: the queue's owner passes its own test, so the task model knows no queue. */
void hostTaskWaitQueue(uint32_t wakeTick, bool (*ready)(void));
/** Stop the app task at its current wait and join it. */
void hostTaskShutdown(void);

/* --- host_radiolink.c ------------------------------------------------------------------ */
/** Hand the P2P packets due by now to the registered callback (the syslink task). */
void hostRadiolinkDeliverDue(void);

/* --- host_commander.c ------------------------------------------------------------------ */
/** The reference the controller gets this tick (commanderGetSetpoint, the HL task's feed,
 *  the supervisor's override, in stabilizer.c's order). */
void hostCommanderReference(hostReference_t* r);
/** Tick of the setpoint in effect (its age feeds the supervisor). */
uint32_t hostCommanderSetpointTick(void);

/* --- host_high_level.c ----------------------------------------------------------------- */
/** The HL task's setpoint this tick, for a planner that is not stopped: position (m),
 *  velocity (m/s), yaw (rad). False when it feeds "motors off" (a landing just finished). */
bool hostHlTaskSetpoint(double pos[3], double vel[3], double* yaw);
/** The planner's state as the supervisor reads it: 1 idle (stopped), 2 flying, 3 landing. */
int hostHlPlannerState(void);

/* --- host_estimator.c ------------------------------------------------------------------ */
/** The estimator's prediction over dt (s), then the positioning model's tick. */
void hostEstimatorPredict(double dt);

/* --- host_stabilizer.c ----------------------------------------------------------------- */
/** One stabilizer tick of dt (s): reference, response model, estimator, logs, pm, supervisor. */
void hostStabilizerStep(double dt);
/** The firmware's logs from the current state (the placed drone before its first tick). */
void hostStabilizerUpdateLogs(void);
/** Seed the estimate's log noise, deterministic per drone. */
void hostStabilizerSeedNoise(uint8_t radioId);

/* --- host_pm.c ------------------------------------------------------------------------- */
/** The pm task's first run at boot. */
void hostPmStart(void);
/** One tick of the battery model after flightSeconds (s) with the motors on. */
void hostPmStep(double flightSeconds);

/* --- host_judge.c (test instrumentation) ------------------------------------------- */
/** Judge a setpoint handed to commanderSetSetpoint against the mission's envelope. */
void hostJudgeSetpoint(const setpoint_t* sp);
/** Judge a high-level call's arguments (target m, yaw rad, duration s) as the caller gave them. */
void hostJudgeTakeoff(float height, float duration, float yaw);
void hostJudgeLand(float height, float duration, float yaw);
void hostJudgeGoTo(const double target[3], float yaw, float duration);

#pragma GCC visibility pop

#endif /* PB_HOST_STATE_H */
