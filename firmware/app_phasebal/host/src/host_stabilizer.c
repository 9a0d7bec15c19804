/**
 * @file host_stabilizer.c
 * Host stand-in for the firmware's stabilizer loop (stabilizer.c) and what it
 * drives: the PID controller, power distribution, motors and sensors, as a
 * quadrotor response model. Velocity and yaw-rate tracking with first-order
 * lags, acceleration / velocity / yaw-rate limits of a Crazyflie 2.x with the
 * PID controller (pbHostSetModel); body-frame velocity is rotated by the
 * estimated yaw, as the firmware does. Each tick also runs the estimator's
 * prediction, the pm task (100 ms) and the supervisor (host_supervisor.c,
 * 25 Hz), and writes what the firmware logs about the vehicle.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "commander.h"
#include "crtp_commander_high_level.h"
#include "host_state.h"
#include "host_supervisor.h"
#include "log.h"
#include "param.h"
#include "stabilizer_types.h"

#define GRAVITY 9.81

static uint8_t estimatorType = 0;   /* stabilizer.estimator: 0 auto, 1 complementary, 2 Kalman */
static uint8_t controllerType = 0;  /* stabilizer.controller: 0 auto, 1 PID, 2 Mellinger */
/* Position variance the Kalman estimator would report (m^2), per axis: small
 * while poses arrive, growing without them; cflib's reset_estimators waits
 * for it to settle. */
static float kalmanVarLog[3];
static float estLog[16];            /* x y z vx vy vz ax ay az(g) roll pitch yaw(deg) qx qy qz qw */
/* What a Crazyflie 2.1 logs about itself, modelled from the response model:
 * attitude from the specific force (the tilt that produces the model's
 * acceleration, legacy pitch sign) plus the estimate's noise; the thrust
 * command scales posCtlPid.thrustBase by the specific force; the four motors
 * run at the thrust command (no attitude control to split them). */
static float stabLog[4];            /* stabilizer.roll pitch yaw (deg), thrust (0..65535) */
static uint16_t motorLog[4];        /* motor.m1..m4 */
static float accLog[3];             /* acc.x y z: body-frame specific force, g */
static float gyroLog[3];            /* gyro.x y z, deg/s */
static float kalmanStateLog[6];     /* kalman.stateX Y Z, statePX PY PZ (body velocity) */
static float kalmanQLog[4];         /* kalman.q0..q3 (w x y z) */
static uint16_t thrustBase = 36000; /* posCtlPid.thrustBase: hover thrust */
static uint16_t thrustMin = 20000;  /* posCtlPid.thrustMin */
static uint32_t idleThrust;         /* powerDist.idleThrust */
static bool upsideDown;             /* test hook: the accelerometer reads the drone flipped */
static double accWorld[3];          /* last tick's acceleration, m/s^2 */
static uint32_t noiseState;         /* the log noise's xorshift32 state */
static float targetLog[7];          /* ctrltarget.x y z vx vy vz (setpoint in effect), yaw (deg) */
static double flightSeconds;        /* s with the motors on: the battery's sag */

/* Uniform in [-1, 1): xorshift32, deterministic per drone (seeded by the radio id). */
static double noise(void) {
  noiseState ^= noiseState << 13;
  noiseState ^= noiseState >> 17;
  noiseState ^= noiseState << 5;
  return (double)noiseState / 2147483648.0 - 1.0;
}

void hostStabilizerSeedNoise(uint8_t id) {
  noiseState = 0x9E3779B9u ^ ((uint32_t)id * 2654435761u);
}

/* Attitude, thrust, motors, IMU and Kalman state as the firmware logs them. */
void hostStabilizerUpdateLogs(void) {
  /* Specific force (m/s^2): what thrust must provide; the body z axis points along it. */
  const double f[3] = {accWorld[0], accWorld[1], accWorld[2] + GRAVITY};
  const double c = cos(hostState.estYaw), sn = sin(hostState.estYaw);
  const double fFwd = c * f[0] + sn * f[1], fLeft = -sn * f[0] + c * f[1];
  const bool thrusting = hostState.quad.motorsOn && hostState.quad.p[2] > 0.0;
  /* On the ground the drone sits level whatever the model's vertical contact force. */
  const double pitch = thrusting ? atan2(fFwd, f[2]) : 0.0;  /* nose down positive */
  const double roll = thrusting ? atan2(-fLeft, hypot(fFwd, f[2])) : 0.0;
  /* Estimator noise of a Crazyflie at rest: a few hundredths of a degree. */
  const double rollDeg = roll * 180.0 / HOST_PI + 0.03 * noise();
  const double pitchDeg = pitch * 180.0 / HOST_PI + 0.03 * noise();
  const double yawDeg = hostState.estYaw * 180.0 / HOST_PI;
  const double fNorm = upsideDown ? -GRAVITY : (hostState.quad.p[2] > 0.0 || hostState.quad.motorsOn ? sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) : GRAVITY);
  const double thrust = hostState.quad.motorsOn ? fmin(fmax(thrustBase * fNorm / GRAVITY, thrustMin), 65535.0) : 0.0;

  estLog[0] = (float)hostState.est[0];
  estLog[1] = (float)hostState.est[1];
  estLog[2] = (float)hostState.est[2];
  estLog[3] = (float)hostState.quad.v[0];
  estLog[4] = (float)hostState.quad.v[1];
  estLog[5] = (float)hostState.quad.v[2];
  for (int i = 0; i < 3; i++) {
    estLog[6 + i] = (float)(accWorld[i] / GRAVITY);
  }
  estLog[9] = (float)rollDeg;
  estLog[10] = (float)-pitchDeg; /* legacy CF2 sign: nose up positive */
  estLog[11] = (float)yawDeg;
  /* Quaternion of yaw, pitch, roll (ZYX), not in the legacy convention. */
  const double cy = cos(0.5 * hostState.estYaw), sy = sin(0.5 * hostState.estYaw);
  const double cp = cos(0.5 * pitch), sp = sin(0.5 * pitch);
  const double cr = cos(0.5 * roll), sr = sin(0.5 * roll);
  const double qw = cr * cp * cy + sr * sp * sy, qx = sr * cp * cy - cr * sp * sy;
  const double qy = cr * sp * cy + sr * cp * sy, qz = cr * cp * sy - sr * sp * cy;
  estLog[12] = (float)qx;
  estLog[13] = (float)qy;
  estLog[14] = (float)qz;
  estLog[15] = (float)qw;
  kalmanQLog[0] = (float)qw;
  kalmanQLog[1] = (float)qx;
  kalmanQLog[2] = (float)qy;
  kalmanQLog[3] = (float)qz;

  stabLog[0] = estLog[9];
  stabLog[1] = estLog[10];
  stabLog[2] = estLog[11];
  stabLog[3] = (float)thrust;
  for (int i = 0; i < 4; i++) {
    motorLog[i] = (uint16_t)thrust;
  }
  /* Accelerometer: the specific force along the body z axis, in g. */
  accLog[0] = 0.0f;
  accLog[1] = 0.0f;
  accLog[2] = (float)(fNorm / GRAVITY);
  gyroLog[0] = 0.0f;
  gyroLog[1] = 0.0f;
  gyroLog[2] = (float)(hostState.quad.yawRate * 180.0 / HOST_PI);
  kalmanStateLog[0] = (float)hostState.est[0];
  kalmanStateLog[1] = (float)hostState.est[1];
  kalmanStateLog[2] = (float)hostState.est[2];
  kalmanStateLog[3] = (float)(c * hostState.quad.v[0] + sn * hostState.quad.v[1]);
  kalmanStateLog[4] = (float)(-sn * hostState.quad.v[0] + c * hostState.quad.v[1]);
  kalmanStateLog[5] = (float)hostState.quad.v[2];
}

static double clampAbs(double x, double limit) {
  return x > limit ? limit : (x < -limit ? -limit : x);
}

void hostStabilizerStep(double dt) {
  hostReference_t r;
  hostCommanderReference(&r);
  const double v0[3] = {hostState.quad.v[0], hostState.quad.v[1], hostState.quad.v[2]};
  for (int i = 0; i < 3; i++) {
    targetLog[i] = (float)r.pos[i];
    targetLog[3 + i] = (float)r.vel[i];
  }
  targetLog[6] = (float)(r.yaw * 180.0 / HOST_PI);
  hostState.quad.motorsOn = !r.motorsOff;
  if (r.motorsOff) {
    if (hostState.quad.p[2] > 0.0) {
      hostState.quad.v[2] -= GRAVITY * dt;
      hostState.quad.v[0] *= 0.999;
      hostState.quad.v[1] *= 0.999;
      for (int i = 0; i < 3; i++) {
        hostState.quad.p[i] += hostState.quad.v[i] * dt;
      }
      if (hostState.quad.p[2] <= 0.0) {
        hostState.quad.p[2] = 0.0; /* a touchdown: the supervisor judges tumbles, not speed */
        memset(hostState.quad.v, 0, sizeof(hostState.quad.v));
      }
    } else {
      memset(hostState.quad.v, 0, sizeof(hostState.quad.v));
    }
    hostState.quad.yawRate = 0.0;
  } else {
    double vRef[3] = {0.0, 0.0, 0.0};
    if (r.modeXY == modeAbs) {
      vRef[0] = r.vel[0] + hostState.model[PB_MODEL_KP_XY] * (r.pos[0] - hostState.est[0]);
      vRef[1] = r.vel[1] + hostState.model[PB_MODEL_KP_XY] * (r.pos[1] - hostState.est[1]);
    } else if (r.modeXY == modeDisable) {
      vRef[0] = hostState.quad.v[0] * 0.999; /* level: coast */
      vRef[1] = hostState.quad.v[1] * 0.999;
      if (r.tilt) {
        /* The tilt's horizontal force: forward for nose down (legacy pitch < 0), right for
         * roll > 0, in the estimated heading; as a velocity reference one lag ahead. */
        const double aFwd = -GRAVITY * tan(clampAbs(r.pitch, 1.0));
        const double aLeft = -GRAVITY * tan(clampAbs(r.roll, 1.0));
        const double c = cos(hostState.estYaw), sn = sin(hostState.estYaw);
        vRef[0] = hostState.quad.v[0] + (c * aFwd - sn * aLeft) * hostState.model[PB_MODEL_TAU_XY];
        vRef[1] = hostState.quad.v[1] + (sn * aFwd + c * aLeft) * hostState.model[PB_MODEL_TAU_XY];
      }
    } else if (r.modeXY == modeVelocity) {
      if (r.body) {
        const double c = cos(hostState.estYaw), s = sin(hostState.estYaw);
        vRef[0] = c * r.vel[0] - s * r.vel[1];
        vRef[1] = s * r.vel[0] + c * r.vel[1];
      } else {
        vRef[0] = r.vel[0];
        vRef[1] = r.vel[1];
      }
    }
    const double vxy = hypot(vRef[0], vRef[1]);
    if (vxy > hostState.model[PB_MODEL_VXY_MAX]) {
      vRef[0] *= hostState.model[PB_MODEL_VXY_MAX] / vxy;
      vRef[1] *= hostState.model[PB_MODEL_VXY_MAX] / vxy;
    }
    if (r.modeZ == modeAbs) {
      vRef[2] = r.vel[2] + hostState.model[PB_MODEL_KP_Z] * (r.pos[2] - hostState.est[2]);
    } else if (r.modeZ == modeVelocity) {
      vRef[2] = r.vel[2];
    } else {
      /* Thrust: vertical force against gravity, hovering at posCtlPid.thrustBase. */
      const double az = GRAVITY * (r.thrust / (double)thrustBase - 1.0);
      vRef[2] = hostState.quad.v[2] + az * hostState.model[PB_MODEL_TAU_Z];
    }
    vRef[2] = clampAbs(vRef[2], hostState.model[PB_MODEL_VZ_MAX]);
    double yawRateRef = 0.0;
    if (r.modeYaw == modeAbs) {
      yawRateRef = hostState.model[PB_MODEL_KP_YAW] * hostWrapPi(r.yaw - hostState.estYaw);
    } else if (r.modeYaw == modeVelocity) {
      yawRateRef = r.yawRate;
    }
    yawRateRef = clampAbs(yawRateRef, hostState.model[PB_MODEL_YAW_RATE_MAX]);

    double ax = (vRef[0] - hostState.quad.v[0]) / hostState.model[PB_MODEL_TAU_XY];
    double ay = (vRef[1] - hostState.quad.v[1]) / hostState.model[PB_MODEL_TAU_XY];
    const double a = hypot(ax, ay);
    if (a > hostState.model[PB_MODEL_ACC_MAX]) {
      ax *= hostState.model[PB_MODEL_ACC_MAX] / a;
      ay *= hostState.model[PB_MODEL_ACC_MAX] / a;
    }
    hostState.quad.v[0] += ax * dt;
    hostState.quad.v[1] += ay * dt;
    hostState.quad.v[2] += (vRef[2] - hostState.quad.v[2]) / hostState.model[PB_MODEL_TAU_Z] * dt;
    hostState.quad.yawRate += (yawRateRef - hostState.quad.yawRate) / hostState.model[PB_MODEL_TAU_YAW] * dt;
    for (int i = 0; i < 3; i++) {
      hostState.quad.p[i] += hostState.quad.v[i] * dt;
    }
    hostState.quad.yaw = hostWrapPi(hostState.quad.yaw + hostState.quad.yawRate * dt);
    if (hostState.quad.p[2] < 0.0) {
      hostState.quad.p[2] = 0.0;
      if (hostState.quad.v[2] < 0.0) {
        hostState.quad.v[2] = 0.0;
      }
    }
    flightSeconds += dt;
  }
  hostEstimatorPredict(dt);

  const double sincePoseS = hostState.poseEver ? (double)(hostState.tick - hostState.poseTick) * 0.001 : 1e3;
  const double variance = fmin(1e-4 + 1e-2 * sincePoseS, 100.0);
  for (int i = 0; i < 3; i++) {
    kalmanVarLog[i] = (float)variance;
  }
  for (int i = 0; i < 3; i++) {
    accWorld[i] = (hostState.quad.v[i] - v0[i]) / dt;
  }
  hostStabilizerUpdateLogs();
  hostPmStep(flightSeconds);
  if (hostState.tick % PB_SUPERVISOR_PERIOD_MS == 0u) {
    pbSupervisorInput_t in;
    memcpy(in.acc, accLog, sizeof(in.acc));
    in.thrustOverIdle = hostState.quad.motorsOn && (uint32_t)stabLog[3] > idleThrust;
    in.setpointAgeMs = hostState.tick - hostCommanderSetpointTick();
    in.hlPlannerState = hostHlPlannerState();
    in.hlTrajectoryFinished = crtpCommanderHighLevelIsTrajectoryFinished();
    pbSupervisorUpdate(hostState.tick, &in);
  }
}

int32_t pbHostSetModel(const double* params, int32_t n) {
  if (params == NULL || n != PB_MODEL_FIELDS) {
    return -1;
  }
  for (int i = 0; i < n; i++) {
    if (!(params[i] > 0.0) || !isfinite(params[i])) {
      return -(i + 2);
    }
  }
  memcpy(hostState.model, params, sizeof(hostState.model));
  return 0;
}

void pbHostSetUpsideDown(int32_t flipped) {
  upsideDown = flipped != 0;
}

/* Names and types as the firmware's (the virtual drone's TOC is the firmware's full list,
 * see sitl/firmware_toc.py). */
PARAM_GROUP_START(stabilizer)
PARAM_ADD_CORE(PARAM_UINT8, estimator, &estimatorType)
PARAM_ADD_CORE(PARAM_UINT8, controller, &controllerType)
PARAM_GROUP_STOP(stabilizer)

PARAM_GROUP_START(posCtlPid)
PARAM_ADD(PARAM_UINT16 | PARAM_PERSISTENT, thrustBase, &thrustBase)
PARAM_ADD(PARAM_UINT16 | PARAM_PERSISTENT, thrustMin, &thrustMin)
PARAM_GROUP_STOP(posCtlPid)

PARAM_GROUP_START(powerDist)
PARAM_ADD_CORE(PARAM_UINT32 | PARAM_PERSISTENT, idleThrust, &idleThrust)
PARAM_GROUP_STOP(powerDist)

LOG_GROUP_START(stateEstimate)
LOG_ADD_CORE(LOG_FLOAT, x, &estLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &estLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &estLog[2])
LOG_ADD_CORE(LOG_FLOAT, vx, &estLog[3])
LOG_ADD_CORE(LOG_FLOAT, vy, &estLog[4])
LOG_ADD_CORE(LOG_FLOAT, vz, &estLog[5])
LOG_ADD_CORE(LOG_FLOAT, ax, &estLog[6])
LOG_ADD_CORE(LOG_FLOAT, ay, &estLog[7])
LOG_ADD_CORE(LOG_FLOAT, az, &estLog[8])
LOG_ADD_CORE(LOG_FLOAT, roll, &estLog[9])
LOG_ADD_CORE(LOG_FLOAT, pitch, &estLog[10])
LOG_ADD_CORE(LOG_FLOAT, yaw, &estLog[11])
LOG_ADD_CORE(LOG_FLOAT, qx, &estLog[12])
LOG_ADD_CORE(LOG_FLOAT, qy, &estLog[13])
LOG_ADD_CORE(LOG_FLOAT, qz, &estLog[14])
LOG_ADD_CORE(LOG_FLOAT, qw, &estLog[15])
LOG_GROUP_STOP(stateEstimate)

LOG_GROUP_START(stabilizer)
LOG_ADD(LOG_FLOAT, roll, &stabLog[0])
LOG_ADD(LOG_FLOAT, pitch, &stabLog[1])
LOG_ADD(LOG_FLOAT, yaw, &stabLog[2])
LOG_ADD(LOG_FLOAT, thrust, &stabLog[3])
LOG_GROUP_STOP(stabilizer)

LOG_GROUP_START(motor)
LOG_ADD_CORE(LOG_UINT16, m1, &motorLog[0])
LOG_ADD_CORE(LOG_UINT16, m2, &motorLog[1])
LOG_ADD_CORE(LOG_UINT16, m3, &motorLog[2])
LOG_ADD_CORE(LOG_UINT16, m4, &motorLog[3])
LOG_GROUP_STOP(motor)

LOG_GROUP_START(acc)
LOG_ADD_CORE(LOG_FLOAT, x, &accLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &accLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &accLog[2])
LOG_GROUP_STOP(acc)

LOG_GROUP_START(gyro)
LOG_ADD_CORE(LOG_FLOAT, x, &gyroLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &gyroLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &gyroLog[2])
LOG_GROUP_STOP(gyro)

LOG_GROUP_START(kalman)
LOG_ADD(LOG_FLOAT, stateX, &kalmanStateLog[0])
LOG_ADD(LOG_FLOAT, stateY, &kalmanStateLog[1])
LOG_ADD(LOG_FLOAT, stateZ, &kalmanStateLog[2])
LOG_ADD(LOG_FLOAT, statePX, &kalmanStateLog[3])
LOG_ADD(LOG_FLOAT, statePY, &kalmanStateLog[4])
LOG_ADD(LOG_FLOAT, statePZ, &kalmanStateLog[5])
LOG_ADD(LOG_FLOAT, varPX, &kalmanVarLog[0])
LOG_ADD(LOG_FLOAT, varPY, &kalmanVarLog[1])
LOG_ADD(LOG_FLOAT, varPZ, &kalmanVarLog[2])
LOG_ADD(LOG_FLOAT, q0, &kalmanQLog[0])
LOG_ADD(LOG_FLOAT, q1, &kalmanQLog[1])
LOG_ADD(LOG_FLOAT, q2, &kalmanQLog[2])
LOG_ADD(LOG_FLOAT, q3, &kalmanQLog[3])
LOG_GROUP_STOP(kalman)

LOG_GROUP_START(ctrltarget)
LOG_ADD_CORE(LOG_FLOAT, x, &targetLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &targetLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &targetLog[2])
LOG_ADD_CORE(LOG_FLOAT, vx, &targetLog[3])
LOG_ADD_CORE(LOG_FLOAT, vy, &targetLog[4])
LOG_ADD_CORE(LOG_FLOAT, vz, &targetLog[5])
LOG_ADD_CORE(LOG_FLOAT, yaw, &targetLog[6])
LOG_GROUP_STOP(ctrltarget)
