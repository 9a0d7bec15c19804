/**
 * @file host_exports.h
 * What the host platform exports to the swarm simulation (Python, ctypes),
 * besides the firmware API subset it implements for the app (host/include/;
 * one host_*.c per firmware module, their shared state in host_state.h). One loaded copy
 * of the library is one Crazyflie: firmware-style static state, its own app
 * task (a thread), its own quadrotor response model and estimator.
 *
 * Time is simulated and lock-stepped: pbHostAdvance moves the 1 ms tick;
 * at each tick the physics steps, due P2P packets reach the registered
 * callback, and the app thread runs if its vTaskDelayUntil / vTaskDelay /
 * appchannelReceiveDataPacket wait is over. Exactly one thread runs at a
 * time (strict semaphore hand-over), so a run is deterministic.
 */
#ifndef PB_HOST_EXPORTS_H
#define PB_HOST_EXPORTS_H

#include <stdbool.h>
#include <stdint.h>

#include "stabilizer_types.h"

/** Truth fields of pbHostGetTruth, in order. */
enum {
  PB_TRUTH_X = 0, PB_TRUTH_Y, PB_TRUTH_Z,      /* m */
  PB_TRUTH_VX, PB_TRUTH_VY, PB_TRUTH_VZ,       /* m/s */
  PB_TRUTH_YAW, PB_TRUTH_YAW_RATE,             /* rad, rad/s */
  PB_TRUTH_MOTORS_ON, PB_TRUTH_CRASHED, PB_TRUTH_LOCKED,
  PB_TRUTH_PRIORITY,                           /* commander priority in effect */
  PB_TRUTH_FIELDS
};

/** Response-model parameters of pbHostSetModel, in order. */
enum {
  PB_MODEL_TAU_XY = 0,    /* s, horizontal velocity tracking lag */
  PB_MODEL_TAU_Z,         /* s, vertical velocity lag */
  PB_MODEL_TAU_YAW,       /* s, yaw-rate lag */
  PB_MODEL_ACC_MAX,       /* m/s^2, horizontal acceleration limit (tilt limit) */
  PB_MODEL_VXY_MAX,       /* m/s */
  PB_MODEL_VZ_MAX,        /* m/s */
  PB_MODEL_YAW_RATE_MAX,  /* rad/s */
  PB_MODEL_KP_XY,         /* 1/s, position loop gain */
  PB_MODEL_KP_Z,          /* 1/s */
  PB_MODEL_KP_YAW,        /* 1/s */
  PB_MODEL_EST_GAIN,      /* estimator correction gain per pose, 0..1 */
  PB_MODEL_FIELDS
};

int32_t pbHostInit(uint32_t bootTick, uint8_t radioId);
int32_t pbHostSetModel(const double* params, int32_t n);
void pbHostPlace(double x, double y, double z, double yawRad);
int32_t pbHostStart(void);
int32_t pbHostAdvance(uint32_t ms);
void pbHostShutdown(void);
uint32_t pbHostTick(void);
void pbHostGetTruth(double* out);

void pbHostExtPose(float x, float y, float z, float qx, float qy, float qz, float qw);
void pbHostSetBattery(float volts);

int32_t pbHostP2PPop(uint8_t* raw, uint32_t* tick);
int32_t pbHostP2POutCount(void);
int32_t pbHostP2PDeliver(const uint8_t* raw, int32_t len, uint8_t rssi, uint32_t atTick);
int32_t pbHostAppPush(const uint8_t* data, int32_t len);
int32_t pbHostAppPop(uint8_t* data);
int32_t pbHostConsoleRead(char* buf, int32_t cap);

int32_t pbHostSetpoint(const setpoint_t* sp, int32_t priority);
int32_t pbHostHover(float vx, float vy, float yawRateDeg, float z);
int32_t pbHostHlTakeoff(float height, float duration);
int32_t pbHostHlLand(float height, float duration);
int32_t pbHostHlGoTo(float x, float y, float z, float yawRad, float duration, int32_t relative);
int32_t pbHostHlStop(void);
int32_t pbHostArm(int32_t arm);
void pbHostEmergencyStop(void);
void pbHostEmergencyStopWatchdog(void);
int32_t pbHostCrashRecovery(void);
int32_t pbHostSupervisorState(void);
/** Test hook: the accelerometer reads the drone upside down (a tumble). */
void pbHostSetUpsideDown(int32_t flipped);
int pbHostHlSpiral(int32_t sideways, int32_t clockwise, float phi, float r0, float rF, float dz,
                   float duration);
int pbHostHlTakeoffWithVelocity(float height, int32_t relative, float yawRad, int32_t useCurrentYaw,
                                float velocity);
int pbHostHlLandWithVelocity(float height, int32_t relative, float yawRad, int32_t useCurrentYaw,
                             float velocity);
int32_t pbHostTrajMemWrite(uint32_t offset, const uint8_t* data, uint32_t length);
int32_t pbHostTrajMemRead(uint32_t offset, uint8_t* out, uint32_t length);

int32_t pbHostParamCount(void);
int32_t pbHostParamInfo(int32_t index, const char** group, const char** name, int32_t* type);
int32_t pbHostParamRead(int32_t index, uint8_t* out);
int32_t pbHostParamWrite(int32_t index, const uint8_t* data, int32_t len);
/** Next param the firmware side set itself (paramSetInt/Float: the client is told), or -1. */
int32_t pbHostParamUpdatedPop(void);
int32_t pbHostLogCount(void);
int32_t pbHostLogInfo(int32_t index, const char** group, const char** name, int32_t* type);
int32_t pbHostLogRead(int32_t index, uint8_t* out);
int32_t pbHostSizeofSetpoint(void);
/** Test instrumentation (host_judge.c): the mission the drone was given, as the simulation
 *  uploads it (law speed m/s, effective u_max rad/s, arena box m); -1 if not finite or empty. */
int32_t pbHostJudgeMission(float speed, float uMax, const float* arenaMin, const float* arenaMax);
/** Setpoints handed to commanderSetSetpoint with a non-finite field the controller reads, or
 *  outside the mission's speed, yaw-rate or arena envelope. */
uint32_t pbHostBadSetpoints(void);
/** High-level take-off, land and go-to calls with a non-finite or out-of-arena target, or a
 *  duration not finite or not positive. */
uint32_t pbHostBadHlCalls(void);
/** Test instrumentation: high-level calls refused. */
uint32_t pbHostHlRefusals(void);

#endif /* PB_HOST_EXPORTS_H */
