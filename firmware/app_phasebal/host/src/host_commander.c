/**
 * @file host_commander.c
 * Host stand-in for the firmware's commander (commander.c) and the part of
 * stabilizer.c that picks the setpoint the controller gets: the highest
 * priority wins and keeps the commander until commanderRelaxPriority drops it
 * to LOWEST; a setpoint at priority > HIGHLEVEL stops the HL planner; while
 * the supervisor lets the drone fly, the HL planner feeds the commander at
 * HIGHLEVEL (a stopped planner feeds "motors off"), and while it does not, the
 * planner is stopped (crtpCommanderBlock) and nothing flies.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "commander.h"
#include "crtp_commander_high_level.h"
#include "host_state.h"
#include "host_supervisor.h"
#include "supervisor.h"

static setpoint_t streamSp;
static int priority = COMMANDER_PRIORITY_DISABLE;
static uint32_t streamTick;

void commanderSetSetpoint(setpoint_t* setpoint, int prio) {
  hostJudgeSetpoint(setpoint); /* test instrumentation: every setpoint received is judged */
  if (setpoint == NULL || prio < priority) {
    return;
  }
  streamSp = *setpoint;
  streamSp.timestamp = hostState.tick;
  streamTick = hostState.tick;
  priority = prio;
  if (prio > COMMANDER_PRIORITY_HIGHLEVEL) {
    (void)crtpCommanderHighLevelStop(); /* streaming stops the HL planner (commander.c) */
  }
}

int commanderGetActivePriority(void) {
  return priority;
}

void commanderRelaxPriority(void) {
  priority = COMMANDER_PRIORITY_LOWEST;
}

uint32_t commanderGetInactivityTime(void) {
  return hostState.tick - streamTick;
}

static void referenceFromSetpoint(const setpoint_t* sp, hostReference_t* r) {
  r->modeXY = sp->mode.x;
  r->modeZ = sp->mode.z;
  r->modeYaw = sp->mode.yaw;
  r->body = sp->velocity_body;
  r->pos[0] = sp->position.x;
  r->pos[1] = sp->position.y;
  r->pos[2] = sp->position.z;
  r->vel[0] = sp->velocity.x;
  r->vel[1] = sp->velocity.y;
  r->vel[2] = sp->velocity.z;
  r->yaw = (double)sp->attitude.yaw * HOST_PI / 180.0;
  r->yawRate = (double)sp->attitudeRate.yaw * HOST_PI / 180.0;
  r->motorsOff = sp->mode.z == modeDisable && sp->thrust <= 0.0f;
  r->thrust = sp->thrust;
  r->tilt = sp->mode.x == modeDisable && sp->mode.roll == modeAbs && sp->mode.pitch == modeAbs;
  r->roll = (double)sp->attitude.roll * HOST_PI / 180.0;
  r->pitch = (double)sp->attitude.pitch * HOST_PI / 180.0;
  if (sp->mode.quat == modeAbs) {
    /* Full state: the attitude quaternion's yaw is the yaw setpoint. */
    const double x = sp->attitudeQuaternion.x, y = sp->attitudeQuaternion.y;
    const double z = sp->attitudeQuaternion.z, w = sp->attitudeQuaternion.w;
    r->modeYaw = modeAbs;
    r->yaw = atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  }
}

/* The setpoint the controller gets this tick (stabilizer.c: HL planner,
 * commander, supervisor override); its age feeds the supervisor. */
static uint32_t setpointTick;

void hostCommanderReference(hostReference_t* r) {
  memset(r, 0, sizeof(*r));
  const bool canFly = supervisorCanFly();
  if (!canFly) {
    (void)crtpCommanderHighLevelStop(); /* crtpCommanderBlock stops the planner */
  }
  if (canFly && priority <= COMMANDER_PRIORITY_HIGHLEVEL) {
    /* The HL planner feeds the commander at 100 Hz; stopped, it feeds "motors off". */
    priority = COMMANDER_PRIORITY_HIGHLEVEL;
    setpointTick = hostState.tick - hostState.tick % 10u;
    if (crtpCommanderHighLevelIsStopped()) {
      r->motorsOff = true;
    } else {
      r->modeXY = modeAbs;
      r->modeZ = modeAbs;
      r->modeYaw = modeAbs;
      if (!hostHlTaskSetpoint(r->pos, r->vel, &r->yaw)) {
        r->motorsOff = true; /* a finished landing stops the planner: motors off */
      }
    }
  } else if (priority > COMMANDER_PRIORITY_HIGHLEVEL) {
    referenceFromSetpoint(&streamSp, r);
    setpointTick = streamTick;
  } else {
    r->motorsOff = true; /* nothing feeds the commander: the null setpoint */
  }
  if (!canFly) {
    r->motorsOff = true; /* flight setpoints are not executed */
  }
  if (pbSupervisorLevelOut()) {
    /* Level out: x/y dropped (roll and pitch level: no horizontal force), yaw rate 0, z kept. */
    r->modeXY = modeDisable;
    r->modeYaw = modeVelocity;
    r->yawRate = 0.0;
  }
  if (!pbSupervisorMotorsAllowed()) {
    r->motorsOff = true;
  }
}

uint32_t hostCommanderSetpointTick(void) {
  return setpointTick;
}
