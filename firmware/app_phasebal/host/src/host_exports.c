/**
 * @file host_exports.c
 * The simulation's entry points (host_exports.h, called through ctypes) that
 * no single firmware module owns: the boot and the 1 ms tick loop (system.c's
 * part: the radio address configblock.c would read, the supervisor's start,
 * the app task), placing the drone and reading its truth, and the requests a
 * CRTP client sends to the commander, the high-level commander and the
 * supervisor. The entry points of one module's own data (params, logs, P2P,
 * app channel, console, battery, external pose, trajectories) are in that
 * module's file.
 */
#include <stddef.h>
#include <string.h>

#include "app.h"
#include "commander.h"
#include "configblock.h"
#include "crtp_commander_high_level.h"
#include "host_positioning.h"
#include "host_state.h"
#include "host_supervisor.h"
#include "supervisor.h"

/* The one host state (host_state.h); the response model's defaults are a Crazyflie 2.x
 * with the PID controller. */
hostState_t hostState = {
    .model = {
        0.20,  /* tau_xy: s */
        0.25,  /* tau_z */
        0.10,  /* tau_yaw */
        3.5,   /* acc_max: m/s^2 (about 20 deg tilt) */
        2.0,   /* vxy_max */
        1.0,   /* vz_max */
        6.98,  /* yaw_rate_max: 400 deg/s */
        2.0,   /* kp_xy */
        2.0,   /* kp_z */
        6.0,   /* kp_yaw */
        0.5,   /* est_gain */
    },
};

uint64_t configblockGetRadioAddress(void) {
  return 0xE7E7E7E700ull | hostState.radioId;
}

int32_t pbHostInit(uint32_t bootTick, uint8_t id) {
  if (hostTaskStarted()) {
    return -1;
  }
  hostState.tick = bootTick;
  hostState.radioId = id;
  hostStabilizerSeedNoise(id);
  hostTaskInit();
  return 0;
}

void pbHostPlace(double x, double y, double z, double yawRad) {
  hostState.quad.p[0] = x;
  hostState.quad.p[1] = y;
  hostState.quad.p[2] = z;
  hostState.quad.yaw = hostWrapPi(yawRad);
  hostState.est[0] = x;
  hostState.est[1] = y;
  hostState.est[2] = z;
  hostState.estYaw = hostState.quad.yaw;
  hostPosPlace();
}

int32_t pbHostStart(void) {
  if (hostTaskStarted()) {
    return -1;
  }
  /* The boot (sensor calibration, self-test, auto-arming) is over before simulated
   * time starts: the supervisor runs at rest until it is ready to fly. */
  const pbSupervisorInput_t atRest = {.acc = {0.0f, 0.0f, 1.0f}, .hlPlannerState = 1,
                                      .hlTrajectoryFinished = true};
  for (int i = 0; i < 8; i++) {
    pbSupervisorUpdate(hostState.tick, &atRest);
  }
  hostPmStart();
  hostStabilizerUpdateLogs(); /* the logs show the placed drone before its first tick */
  if (!hostTaskCreate(appMain)) { /* app_handler.c's APP task */
    return -2;
  }
  return 0;
}

int32_t pbHostAdvance(uint32_t ms) {
  if (!hostTaskStarted() || hostTaskExited()) {
    return -1;
  }
  for (uint32_t i = 0; i < ms; i++) {
    hostState.tick++;
    hostStabilizerStep(0.001);
    hostRadiolinkDeliverDue();
    hostTaskRunIfDue();
  }
  return 0;
}

void pbHostShutdown(void) {
  hostTaskShutdown();
}

uint32_t pbHostTick(void) {
  return hostState.tick;
}

void pbHostGetTruth(double* out) {
  if (out == NULL) {
    return;
  }
  out[PB_TRUTH_X] = hostState.quad.p[0];
  out[PB_TRUTH_Y] = hostState.quad.p[1];
  out[PB_TRUTH_Z] = hostState.quad.p[2];
  out[PB_TRUTH_VX] = hostState.quad.v[0];
  out[PB_TRUTH_VY] = hostState.quad.v[1];
  out[PB_TRUTH_VZ] = hostState.quad.v[2];
  out[PB_TRUTH_YAW] = hostState.quad.yaw;
  out[PB_TRUTH_YAW_RATE] = hostState.quad.yawRate;
  out[PB_TRUTH_MOTORS_ON] = hostState.quad.motorsOn ? 1.0 : 0.0;
  out[PB_TRUTH_CRASHED] = supervisorIsCrashed() ? 1.0 : 0.0;
  /* Locked for good: the free-fall exception always becomes Locked at the next update. */
  out[PB_TRUTH_LOCKED] =
      supervisorIsLocked() || pbSupervisorState() == pbSupExceptFreeFall ? 1.0 : 0.0;
  out[PB_TRUTH_PRIORITY] = commanderGetActivePriority();
}

int32_t pbHostSetpoint(const setpoint_t* sp, int32_t prio) {
  if (sp == NULL || prio < 0 || prio > COMMANDER_PRIORITY_EXTRX) {
    return -1;
  }
  setpoint_t copy = *sp;
  commanderSetSetpoint(&copy, prio);
  return 0;
}

/* cflib send_hover_setpoint: body-frame vx, vy, yaw rate (deg/s), absolute z, at priority CRTP. */
int32_t pbHostHover(float vx, float vy, float yawRateDeg, float z) {
  setpoint_t sp;
  memset(&sp, 0, sizeof(sp));
  sp.mode.x = modeVelocity;
  sp.mode.y = modeVelocity;
  sp.mode.z = modeAbs;
  sp.mode.yaw = modeVelocity;
  sp.velocity.x = vx;
  sp.velocity.y = vy;
  sp.position.z = z;
  sp.attitudeRate.yaw = yawRateDeg;
  sp.velocity_body = true;
  return pbHostSetpoint(&sp, COMMANDER_PRIORITY_CRTP);
}

int32_t pbHostHlTakeoff(float height, float duration) { return crtpCommanderHighLevelTakeoff(height, duration); }
int32_t pbHostHlLand(float height, float duration) { return crtpCommanderHighLevelLand(height, duration); }
int32_t pbHostHlGoTo(float x, float y, float z, float yawRad, float duration, int32_t relative) {
  return crtpCommanderHighLevelGoTo(x, y, z, yawRad, duration, relative != 0);
}
int32_t pbHostHlStop(void) { return crtpCommanderHighLevelStop(); }
int32_t pbHostArm(int32_t arm) { return supervisorRequestArming(arm != 0) ? 0 : -1; }

/* The CRTP emergency stop: the supervisor locks at its next update (<= 40 ms). */
void pbHostEmergencyStop(void) {
  pbSupervisorEmergencyStop();
}

void pbHostEmergencyStopWatchdog(void) {
  pbSupervisorEmergencyStopWatchdog(hostState.tick);
}

int32_t pbHostCrashRecovery(void) {
  return pbSupervisorRequestCrashRecovery(true) ? 0 : -1;
}

int32_t pbHostSupervisorState(void) {
  return (int32_t)pbSupervisorState();
}

int32_t pbHostSizeofSetpoint(void) {
  return (int32_t)sizeof(setpoint_t);
}
