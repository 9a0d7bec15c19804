/**
 * @file host_estimator.c
 * Host stand-in for the firmware's estimator (estimator_kalman.c) and
 * location service (crtp_localization_service.c): an IMU-aided prediction
 * (the true velocity and yaw rate) corrected towards each external pose;
 * locSrvZ.tick records the pose's tick. With a Lighthouse or Loco deck the
 * estimate is host_positioning.c's.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "host_positioning.h"
#include "host_state.h"
#include "log.h"
#include "param.h"

static uint8_t resetEstimation;      /* kalman.resetEstimation: 1 restarts the estimate */
static float extPosStdDev = 0.01f;    /* locSrv.extPosStdDev (m) */
static float extQuatStdDev = 4.5e-3f; /* locSrv.extQuatStdDev */
static uint16_t tickOfLastPacket;     /* locSrvZ.tick: ms tick of the last pose (wraps) */
static float initialPos[4];         /* kalman.initialX Y Z, initialYaw (rad) */
static float locSrvLog[7];          /* locSrv.x y z qx qy qz qw: the last external pose */

/* kalman.resetEstimation: the estimate restarts at kalman.initialX/Y/Z/Yaw with
 * a large covariance, so the next external pose is taken whole (as the
 * Kalman filter's first update after a reset does). */
static void resetEstimationCb(void) {
  if (resetEstimation) {
    hostState.est[0] = initialPos[0];
    hostState.est[1] = initialPos[1];
    hostState.est[2] = initialPos[2];
    hostState.estYaw = hostWrapPi(initialPos[3]);
    hostState.poseEver = false;
    hostPosEstimatorReset(hostState.est, hostState.quad.p);
    resetEstimation = 0;
  }
}

void hostEstimatorPredict(double dt) {
  /* Estimator prediction (IMU): integrate the true motion. */
  for (int i = 0; i < 3; i++) {
    hostState.est[i] += hostState.quad.v[i] * dt;
  }
  hostState.estYaw = hostWrapPi(hostState.estYaw + hostState.quad.yawRate * dt);
  /* The positioning model: the covariance always, the estimate when a deck positions. */
  hostPosTick(hostState.tick, hostState.quad.p, hostState.est);
}

void pbHostExtPose(float x, float y, float z, float qx, float qy, float qz, float qw) {
  const double meas[3] = {x, y, z};
  const double w = qw, a = qx, b = qy, c = qz;
  const double yaw = atan2(2.0 * (w * c + a * b), 1.0 - 2.0 * (b * b + c * c));
  const double k = hostState.model[PB_MODEL_EST_GAIN] > 1.0 ? 1.0 : hostState.model[PB_MODEL_EST_GAIN];
  if (!hostState.poseEver) {
    memcpy(hostState.est, meas, sizeof(hostState.est));
    hostState.estYaw = yaw;
  } else {
    for (int i = 0; i < 3; i++) {
      hostState.est[i] += k * (meas[i] - hostState.est[i]);
    }
    hostState.estYaw = hostWrapPi(hostState.estYaw + k * hostWrapPi(yaw - hostState.estYaw));
  }
  hostPosExternalPose((double)extPosStdDev);
  const float pose[7] = {x, y, z, qx, qy, qz, qw};
  memcpy(locSrvLog, pose, sizeof(locSrvLog));
  hostState.poseEver = true;
  hostState.poseTick = hostState.tick;
  tickOfLastPacket = (uint16_t)hostState.tick;
}

/* Names and types as the firmware's (the virtual drone's TOC is the firmware's full list,
 * see sitl/firmware_toc.py). */
PARAM_GROUP_START(kalman)
PARAM_ADD_FULL(PARAM_UINT8 | PARAM_CORE, resetEstimation, &resetEstimation, resetEstimationCb, 0)
PARAM_ADD_CORE(PARAM_FLOAT, initialX, &initialPos[0])
PARAM_ADD_CORE(PARAM_FLOAT, initialY, &initialPos[1])
PARAM_ADD_CORE(PARAM_FLOAT, initialZ, &initialPos[2])
PARAM_ADD_CORE(PARAM_FLOAT, initialYaw, &initialPos[3])
PARAM_GROUP_STOP(kalman)

PARAM_GROUP_START(locSrv)
PARAM_ADD_CORE(PARAM_FLOAT, extPosStdDev, &extPosStdDev)
PARAM_ADD_CORE(PARAM_FLOAT, extQuatStdDev, &extQuatStdDev)
PARAM_GROUP_STOP(locSrv)

LOG_GROUP_START(locSrvZ)
LOG_ADD_CORE(LOG_UINT16, tick, &tickOfLastPacket)
LOG_GROUP_STOP(locSrvZ)

LOG_GROUP_START(locSrv)
LOG_ADD_CORE(LOG_FLOAT, x, &locSrvLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &locSrvLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &locSrvLog[2])
LOG_ADD_CORE(LOG_FLOAT, qx, &locSrvLog[3])
LOG_ADD_CORE(LOG_FLOAT, qy, &locSrvLog[4])
LOG_ADD_CORE(LOG_FLOAT, qz, &locSrvLog[5])
LOG_ADD_CORE(LOG_FLOAT, qw, &locSrvLog[6])
LOG_GROUP_STOP(locSrv)
