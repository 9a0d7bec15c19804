/**
 * @file host_judge.c
 * Test instrumentation, no firmware module: an independent judge of every
 * setpoint handed to commanderSetSetpoint and every high-level call
 * (take-off, land, go-to), whoever makes it (the app, or a client through
 * host_exports.c). The tests read its two counts, which must stay 0.
 *
 * It judges against the mission the drone was given, as the simulation tells
 * it (pbHostJudgeMission, from the mission it uploads), never against the
 * app's own check, so a bug in that check cannot hide itself. Without a
 * mission it judges finiteness only.
 *
 * A setpoint is bad when a field the firmware's controller may read for the
 * modes set is not finite (controller_pid.c, position_controller_pid.c:
 * velocities and accelerations always; positions for absolute axes; roll,
 * pitch and thrust when x/y or z are disabled; the yaw field its mode reads;
 * roll/pitch rates for rate modes), or when it leaves the mission's envelope:
 * horizontal speed above v sqrt(1 + (u_max x 1 s)^2), yaw rate above 2 u_max
 * (velocity yaw), an absolute position outside the arena box. A high-level
 * call is bad when its target is not finite or outside the arena box (a land
 * may go down to the floor, z = 0), or its duration is not finite or not
 * positive. Both envelopes allow 1e-4 relative for float rounding.
 */
#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include "host_state.h"

/* Relative slack on the speed and yaw-rate bounds: float rounding of v, u and
 * the sine/cosine of a heading, far below any real overshoot. */
#define JUDGE_ROUNDING 1e-4

static struct {
  bool haveMission;
  double speedMax;       /* m/s */
  double yawRateMaxDeg;  /* deg/s */
  double arenaMin[3], arenaMax[3]; /* m */
  uint32_t badSetpoints;
  uint32_t badHlCalls;
} judge;

int32_t pbHostJudgeMission(float speed, float uMax, const float* arenaMin, const float* arenaMax) {
  if (arenaMin == NULL || arenaMax == NULL || !isfinite(speed) || !isfinite(uMax) || speed <= 0.0f ||
      uMax <= 0.0f) {
    return -1;
  }
  for (int i = 0; i < 3; i++) {
    if (!isfinite(arenaMin[i]) || !isfinite(arenaMax[i]) || !(arenaMin[i] < arenaMax[i])) {
      return -1;
    }
  }
  const double uLag = (double)uMax * 1.0; /* the lags are at most 1 s */
  judge.speedMax = (double)speed * sqrt(1.0 + uLag * uLag);
  judge.yawRateMaxDeg = 2.0 * (double)uMax * 180.0 / HOST_PI;
  for (int i = 0; i < 3; i++) {
    judge.arenaMin[i] = (double)arenaMin[i];
    judge.arenaMax[i] = (double)arenaMax[i];
  }
  judge.haveMission = true;
  return 0;
}

uint32_t pbHostBadSetpoints(void) { return judge.badSetpoints; }

uint32_t pbHostBadHlCalls(void) { return judge.badHlCalls; }

static bool inArena(int axis, double v) {
  return !judge.haveMission || (v >= judge.arenaMin[axis] && v <= judge.arenaMax[axis]);
}

static bool setpointGood(const setpoint_t* sp) {
  const bool xAbs = sp->mode.x == modeAbs, yAbs = sp->mode.y == modeAbs;
  bool ok = isfinite(sp->velocity.x) && isfinite(sp->velocity.y) && isfinite(sp->velocity.z) &&
            isfinite(sp->acceleration.x) && isfinite(sp->acceleration.y) && isfinite(sp->acceleration.z);
  if (xAbs || yAbs) {
    ok = ok && isfinite(sp->position.x) && isfinite(sp->position.y) &&
         inArena(0, (double)sp->position.x) && inArena(1, (double)sp->position.y);
  }
  if (sp->mode.x == modeDisable || sp->mode.y == modeDisable || sp->mode.roll == modeAbs ||
      sp->mode.pitch == modeAbs) {
    ok = ok && isfinite(sp->attitude.roll) && isfinite(sp->attitude.pitch);
  }
  if (sp->mode.roll == modeVelocity || sp->mode.pitch == modeVelocity) {
    ok = ok && isfinite(sp->attitudeRate.roll) && isfinite(sp->attitudeRate.pitch);
  }
  if (sp->mode.z == modeAbs) {
    ok = ok && isfinite(sp->position.z) && inArena(2, (double)sp->position.z);
  } else if (sp->mode.z == modeDisable) {
    ok = ok && isfinite(sp->thrust);
  }
  if (sp->mode.yaw == modeVelocity) {
    ok = ok && isfinite(sp->attitudeRate.yaw) &&
         (!judge.haveMission ||
          fabs((double)sp->attitudeRate.yaw) <= judge.yawRateMaxDeg * (1.0 + JUDGE_ROUNDING));
  } else if (sp->mode.yaw == modeAbs) {
    ok = ok && isfinite(sp->attitude.yaw);
  } else if (sp->mode.quat == modeAbs) {
    ok = ok && isfinite(sp->attitudeQuaternion.x) && isfinite(sp->attitudeQuaternion.y) &&
         isfinite(sp->attitudeQuaternion.z) && isfinite(sp->attitudeQuaternion.w);
  }
  if (ok && judge.haveMission && !xAbs && !yAbs) {
    const double vx = (double)sp->velocity.x, vy = (double)sp->velocity.y;
    ok = sqrt(vx * vx + vy * vy) <= judge.speedMax * (1.0 + JUDGE_ROUNDING);
  }
  return ok;
}

void hostJudgeSetpoint(const setpoint_t* sp) {
  if (sp == NULL || !setpointGood(sp)) {
    judge.badSetpoints++;
  }
}

static bool durationGood(float duration) {
  return isfinite(duration) && duration > 0.0f;
}

void hostJudgeTakeoff(float height, float duration, float yaw) {
  if (!(isfinite(height) && isfinite(yaw) && inArena(2, (double)height) && durationGood(duration))) {
    judge.badHlCalls++;
  }
}

void hostJudgeLand(float height, float duration, float yaw) {
  /* The floor is always a target: a box may start above it. */
  const bool floorOrBox = height == 0.0f || inArena(2, (double)height);
  if (!(isfinite(height) && isfinite(yaw) && floorOrBox && durationGood(duration))) {
    judge.badHlCalls++;
  }
}

void hostJudgeGoTo(const double target[3], float yaw, float duration) {
  bool ok = isfinite(yaw) && durationGood(duration);
  for (int i = 0; i < 3; i++) {
    ok = ok && isfinite(target[i]) && inArena(i, target[i]);
  }
  if (!ok) {
    judge.badHlCalls++;
  }
}
