/**
 * @file host_high_level.c
 * Host stand-in for the firmware's high-level commander and its planner
 * (crtp_commander_high_level.c, planner.c): smooth (minimum-jerk) takeoff /
 * go-to / land segments planned from the current state, trajectories and
 * spirals from host_trajectory.c; a finished landing stops the motors. It
 * refuses what the firmware refuses: every call while the supervisor does not
 * let the drone fly (EBUSY, the stabilizer blocks the commander), a take-off
 * unless the planner is idle (1: plan_takeoff), a land while it lands
 * (1: plan_land); go-to and stop are never refused. Durations are not checked
 * (the firmware does not either); the model clamps them to 50 ms.
 */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "crtp_commander_high_level.h"
#include "host_state.h"
#include "host_trajectory.h"
#include "param.h"
#include "supervisor.h"

typedef struct {
  bool active;       /* producing setpoints */
  bool landing;      /* the active segment is a landing */
  double p0[3], p1[3], yaw0, yaw1;
  uint32_t t0;
  double duration;
  bool trajectory;   /* the plan is host_trajectory.c's (start_trajectory, spiral) */
} hlPlan_t;

static hlPlan_t plan;
static uint8_t groupMask;           /* hlCommander.groupmask */
static float defaultTakeoffVelocity = 0.5f; /* hlCommander.vtoff, m/s */
static float defaultLandingVelocity = 0.5f; /* hlCommander.vland, m/s */

static void hlPlanFrom(const double from[3], double fromYaw, const double to[3], double toYaw,
                       double duration, bool landing) {
  memcpy(plan.p0, from, sizeof(plan.p0));
  memcpy(plan.p1, to, sizeof(plan.p1));
  plan.yaw0 = fromYaw;
  plan.yaw1 = fromYaw + hostWrapPi(toYaw - fromYaw);
  plan.t0 = hostState.tick;
  plan.duration = duration > 0.05 ? duration : 0.05; /* NaN and <= 0 too */
  plan.landing = landing;
  plan.active = true;
  plan.trajectory = false;
}

/* The last setpoint a trajectory produced (the firmware's `pos`, `yaw`): a new command starts
 * there, not from a re-evaluation of memory the client may have overwritten since. */
static double trajLastPos[3], trajLastYaw;

/* Minimum-jerk segment: position, velocity, yaw at the current tick. */
static void hlEval(double p[3], double v[3], double* yaw, bool* finished) {
  if (plan.trajectory) {
    const double t = (double)hostState.tick * 0.001;
    const pbTrajEval_t ev = pbTrajEvaluate(t);
    *finished = pbTrajFinished(t);
    if (!ev.valid) {
      /* A non-finite evaluation never reaches the controller: the planner stops. */
      plan.active = false;
      memcpy(p, hostState.est, sizeof(hostState.est));
      memset(v, 0, 3 * sizeof(double));
      *yaw = hostState.estYaw;
      return;
    }
    memcpy(p, ev.pos, sizeof(ev.pos));
    memcpy(v, ev.vel, sizeof(ev.vel));
    *yaw = ev.yaw;
    memcpy(trajLastPos, ev.pos, sizeof(ev.pos));
    trajLastYaw = ev.yaw;
    return;
  }
  double tau = (double)(hostState.tick - plan.t0) * 0.001 / plan.duration;
  *finished = tau >= 1.0;
  if (tau > 1.0) {
    tau = 1.0;
  }
  const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
  const double ds = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / plan.duration;
  for (int i = 0; i < 3; i++) {
    p[i] = plan.p0[i] + (plan.p1[i] - plan.p0[i]) * s;
    v[i] = (plan.p1[i] - plan.p0[i]) * ds;
  }
  *yaw = plan.yaw0 + (plan.yaw1 - plan.yaw0) * s;
}

static void hlCurrent(double p[3], double* yaw) {
  if (plan.active && plan.trajectory) {
    memcpy(p, trajLastPos, sizeof(trajLastPos));
    *yaw = trajLastYaw;
  } else if (plan.active) {
    double v[3];
    bool finished;
    hlEval(p, v, yaw, &finished);
  } else {
    memcpy(p, hostState.est, sizeof(hostState.est));
    *yaw = hostState.estYaw;
  }
}

/* Instrumentation for the tests: high-level calls refused. */
static uint32_t hlRefusals;

uint32_t pbHostHlRefusals(void) { return hlRefusals; }

static int32_t hlRefuse(int32_t code) {
  hlRefusals++;
  return code;
}

bool crtpCommanderHighLevelIsStopped() {
  return !plan.active;
}

/* The planner's states (planner.h): IDLE is !plan.active. */
static bool plannerLanding(void) {
  return plan.active && plan.landing;
}

/* The calls below are judged (host_judge.c, test instrumentation) on the arguments their
 * caller gave, once per call: the public entries judge, the static ones plan. */
static int takeoffYaw(const float height, const float duration, const float yaw) {
  if (!supervisorCanFly()) {
    return hlRefuse(EBUSY); /* crtpCommanderBlock(!canFly) */
  }
  if (plan.active) {
    return hlRefuse(1); /* plan_takeoff: only from TRAJECTORY_STATE_IDLE */
  }
  double from[3], fromYaw;  /* an idle planner: from the estimate */
  memcpy(from, hostState.est, sizeof(from));
  fromYaw = hostState.estYaw;
  const double to[3] = {from[0], from[1], (double)height};
  hlPlanFrom(from, fromYaw, to, (double)yaw, (double)duration, false);
  return 0;
}

int crtpCommanderHighLevelTakeoffYaw(const float height, const float duration, const float yaw) {
  hostJudgeTakeoff(height, duration, yaw);
  return takeoffYaw(height, duration, yaw);
}

int crtpCommanderHighLevelTakeoff(const float height, const float duration) {
  /* No yaw given: an idle planner keeps the estimate's, which is then the target's. */
  hostJudgeTakeoff(height, duration, (float)hostState.estYaw);
  return takeoffYaw(height, duration, (float)hostState.estYaw);
}

static int landYaw(const float height, const float duration, const float yaw) {
  if (!supervisorCanFly()) {
    return hlRefuse(EBUSY);
  }
  if (plannerLanding()) {
    return hlRefuse(1); /* plan_land: refused while TRAJECTORY_STATE_LANDING */
  }
  double from[3], fromYaw;
  hlCurrent(from, &fromYaw);
  const double to[3] = {from[0], from[1], (double)height};
  hlPlanFrom(from, fromYaw, to, (double)yaw, (double)duration, true);
  return 0;
}

int crtpCommanderHighLevelLandYaw(const float height, const float duration, const float yaw) {
  hostJudgeLand(height, duration, yaw);
  return landYaw(height, duration, yaw);
}

int crtpCommanderHighLevelLand(const float height, const float duration) {
  hostJudgeLand(height, duration, 0.0f); /* no yaw given: the current one is kept */
  double p[3], yaw;
  hlCurrent(p, &yaw);
  return landYaw(height, duration, (float)yaw);
}

int crtpCommanderHighLevelStop() {
  plan.active = false;
  return 0;
}

/* A go-to's target (m): relative to the planner's current position when relative. */
static void goToTarget(const float x, const float y, const float z, const bool relative,
                       double to[3], double from[3], double* fromYaw) {
  hlCurrent(from, fromYaw);
  to[0] = x;
  to[1] = y;
  to[2] = z;
  if (relative) {
    for (int i = 0; i < 3; i++) {
      to[i] += from[i];
    }
  }
}

static int goTo(const float x, const float y, const float z, const float yaw,
                const float duration, const bool relative) {
  if (!supervisorCanFly()) {
    return hlRefuse(EBUSY); /* go_to: refused only while blocked */
  }
  double from[3], fromYaw, to[3];
  goToTarget(x, y, z, relative, to, from, &fromYaw);
  const double toYaw = relative ? (double)yaw + fromYaw : (double)yaw;
  hlPlanFrom(from, fromYaw, to, toYaw, duration, false);
  return 0;
}

static void judgeGoTo(const float x, const float y, const float z, const float yaw,
                      const float duration, const bool relative) {
  double from[3], fromYaw, to[3];
  goToTarget(x, y, z, relative, to, from, &fromYaw);
  hostJudgeGoTo(to, yaw, duration);
}

int crtpCommanderHighLevelGoTo(const float x, const float y, const float z, const float yaw,
                               const float duration, const bool relative) {
  judgeGoTo(x, y, z, yaw, duration, relative);
  return goTo(x, y, z, yaw, duration, relative);
}

/* The go-to that 2026.08 recommends over crtpCommanderHighLevelGoTo (marked for
 * deprecation). The host plans only the smooth polynomial: a linear go-to is refused. */
int crtpCommanderHighLevelGoTo2(const float x, const float y, const float z, const float yaw,
                                const float duration, const bool relative, const bool linear) {
  judgeGoTo(x, y, z, yaw, duration, relative);
  if (linear) {
    return -1;
  }
  return goTo(x, y, z, yaw, duration, relative);
}

bool crtpCommanderHighLevelIsTrajectoryFinished() {
  if (!plan.active) {
    return true;
  }
  if (plan.trajectory) {
    return pbTrajFinished((double)hostState.tick * 0.001);
  }
  return (double)(hostState.tick - plan.t0) * 0.001 >= plan.duration;
}

/* Trajectories and spirals (host_trajectory.c); errno results as the firmware's CRTP answers. */
int crtpCommanderHighLevelDefineTrajectory(const uint8_t trajectoryId, const uint8_t type,
                                           const uint32_t offset, const uint8_t nPieces) {
  return pbTrajDefine(trajectoryId, PB_TRAJ_LOCATION_MEM, type, offset, nPieces);
}

int crtpCommanderHighLevelStartTrajectory(const uint8_t trajectoryId, const float timeScale,
                                          const bool relativePosition, const bool relativeYaw,
                                          const bool reversed) {
  if (!supervisorCanFly()) {
    return 16; /* EBUSY: blocked by the supervisor */
  }
  double from[3], fromYaw;
  hlCurrent(from, &fromYaw);
  bool started;
  const int rc = pbTrajStart(trajectoryId, timeScale, relativePosition, relativeYaw, reversed, from,
                             fromYaw, (double)hostState.tick * 0.001, &started);
  if (rc == 0 && started) {
    plan.active = true;
    plan.landing = false;
    plan.trajectory = true;
  }
  return rc;
}

int pbHostHlSpiral(int32_t sideways, int32_t clockwise, float phi, float r0, float rF, float dz,
                   float duration) {
  if (!supervisorCanFly()) {
    return 16; /* EBUSY */
  }
  double from[3], fromYaw, vel[3] = {0.0, 0.0, 0.0};
  hlCurrent(from, &fromYaw);
  const int rc = pbTrajSpiral(sideways != 0, clockwise != 0, phi, r0, rF, dz, duration, from, vel,
                              fromYaw, (double)hostState.tick * 0.001);
  if (rc == 0) {
    plan.active = true;
    plan.landing = false;
    plan.trajectory = true;
  }
  return rc;
}

/* COMMAND_TAKEOFF_WITH_VELOCITY / LAND_WITH_VELOCITY: the duration from the height to go at
 * the velocity (hlCommander.vtoff / vland when it is not positive). */
int pbHostHlTakeoffWithVelocity(float height, int32_t relative, float yawRad, int32_t useCurrentYaw,
                                float velocity) {
  double from[3], fromYaw;
  hlCurrent(from, &fromYaw);
  const float target = relative ? height + (float)from[2] : height;
  const float v = velocity > 0.0f ? velocity : defaultTakeoffVelocity;
  const float duration = fabsf(target - (float)from[2]) / v;
  return useCurrentYaw ? crtpCommanderHighLevelTakeoff(target, duration)
                       : crtpCommanderHighLevelTakeoffYaw(target, duration, yawRad);
}

int pbHostHlLandWithVelocity(float height, int32_t relative, float yawRad, int32_t useCurrentYaw,
                             float velocity) {
  double from[3], fromYaw;
  hlCurrent(from, &fromYaw);
  const float target = relative ? (float)from[2] - height : height;
  const float v = velocity > 0.0f ? velocity : defaultLandingVelocity;
  const float duration = fabsf(target - (float)from[2]) / v;
  return useCurrentYaw ? crtpCommanderHighLevelLand(target, duration)
                       : crtpCommanderHighLevelLandYaw(target, duration, yawRad);
}

int32_t pbHostTrajMemWrite(uint32_t offset, const uint8_t* data, uint32_t length) {
  return pbTrajMemWrite(offset, data, length) ? 0 : -1;
}

int32_t pbHostTrajMemRead(uint32_t offset, uint8_t* out, uint32_t length) {
  return pbTrajMemRead(offset, out, length) ? 0 : -1;
}

bool hostHlTaskSetpoint(double pos[3], double vel[3], double* yaw) {
  bool finished;
  hlEval(pos, vel, yaw, &finished);
  if (finished && plan.landing) {
    plan.active = false; /* a finished landing stops the planner */
    return false;
  }
  return true;
}

int hostHlPlannerState(void) {
  return plan.active ? (plan.landing ? 3 : 2) : 1;
}

/* Names and types as the firmware's (the virtual drone's TOC is the firmware's full list,
 * see sitl/firmware_toc.py). */
PARAM_GROUP_START(hlCommander)
PARAM_ADD_CORE(PARAM_FLOAT, vtoff, &defaultTakeoffVelocity)
PARAM_ADD_CORE(PARAM_FLOAT, vland, &defaultLandingVelocity)
PARAM_ADD_CORE(PARAM_UINT8, groupmask, &groupMask)
PARAM_GROUP_STOP(hlCommander)
