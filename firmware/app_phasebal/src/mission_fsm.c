/**
 * @file mission_fsm.c
 * Transitions and failsafes of the mission state machine (mission_fsm.h).
 */
#include "mission_fsm.h"

#include <math.h>
#include <string.h>

#include "pb_math.h"
#include "position_source.h"

/* Below this height with the trajectory finished, a landing is complete. */
#define LANDED_HEIGHT_M 0.05f
/* A landing that has not finished this long after its planned duration is
 * declared complete anyway (the HL planner stops the motors at its end). */
#define LANDING_GRACE_S 3.0f
/* HL trajectories report "finished" only after this long in the state, so a
 * stale "finished" from the previous trajectory is not taken for the new one. */
#define HL_SETTLE_S 0.1f
#define GOTO_MIN_DURATION_S 1.0f
/* Lowest flight height the machine accepts (m). */
#define HEIGHT_MIN_M 0.2f

/* Seconds between two ticks; right across the 32-bit wrap (unsigned difference). */
static float secondsSince(uint32_t nowMs, uint32_t thenMs) {
  return (float)(nowMs - thenMs) * 0.001f;
}

static void enter(pbFsm_t* fsm, pbFsmState_t state, uint32_t nowMs) {
  fsm->state = state;
  fsm->enteredMs = nowMs;
}

static void requestAction(pbFsm_t* fsm, pbFsmAction_t action) {
  fsm->pendingAction = true;
  fsm->action = action;
}

static void clearAction(pbFsm_t* fsm) {
  fsm->pendingAction = false;
  fsm->action = PB_FSM_ACT_NONE;
}

static bool finitePositive(float x) {
  return pbIsFinite(x) && x > 0.0f;
}

void pbFsmInit(pbFsm_t* fsm) {
  if (fsm == 0) {
    return;
  }
  memset(fsm, 0, sizeof(*fsm));
  fsm->state = PB_FSM_IDLE;
}

int32_t pbFsmCheckLimits(const pbFsmLimits_t* l) {
  if (l == 0) {
    return PB_APP_ERR_LIMITS;
  }
  for (int32_t i = 0; i < 3; i++) {
    if (!pbIsFinite(l->arenaMin[i]) || !pbIsFinite(l->arenaMax[i]) || !(l->arenaMin[i] < l->arenaMax[i])) {
      return PB_APP_ERR_ARENA;
    }
  }
  if (!pbIsFinite(l->height) || l->height < HEIGHT_MIN_M || l->height > l->arenaMax[2] ||
      l->height < l->arenaMin[2]) {
    return PB_APP_ERR_HEIGHT;
  }
  if (!pbIsFinite(l->startX) || !pbIsFinite(l->startY) || !pbIsFinite(l->startHeading) ||
      l->startX < l->arenaMin[0] || l->startX > l->arenaMax[0] || l->startY < l->arenaMin[1] ||
      l->startY > l->arenaMax[1]) {
    return PB_APP_ERR_START_ARENA;
  }
  if (!finitePositive(l->delta) || !pbIsFinite(l->tubeMargin) || l->tubeMargin < 0.0f ||
      !finitePositive(l->mocapTimeoutS) || !finitePositive(l->heartbeatTimeoutS) ||
      !pbIsFinite(l->batteryMinV) || l->batteryMinV < 0.0f || !finitePositive(l->takeoffDurationS) ||
      !finitePositive(l->gotoSpeed) || !finitePositive(l->landDurationS) ||
      !finitePositive(l->runLimitS) ||
      (l->groundLink != PB_FSM_GROUND_LINK_REQUIRED && l->groundLink != PB_FSM_GROUND_LINK_OPTIONAL) ||
      (l->positionError != PB_APP_ERR_MOCAP && l->positionError != PB_APP_ERR_POSITION)) {
    return PB_APP_ERR_LIMITS;
  }
  return PB_APP_OK;
}

int32_t pbFsmConfigure(pbFsm_t* fsm, const pbFsmLimits_t* limits, uint32_t nowMs) {
  if (fsm == 0 || limits == 0) {
    return PB_FSM_RESULT_WRONG_STATE;
  }
  if (fsm->state != PB_FSM_IDLE && fsm->state != PB_FSM_CONFIGURED) {
    return PB_FSM_RESULT_WRONG_STATE;
  }
  fsm->limits = *limits;
  fsm->configured = true;
  fsm->lastError = PB_APP_OK;
  clearAction(fsm);
  enter(fsm, PB_FSM_CONFIGURED, nowMs);
  return PB_FSM_RESULT_OK;
}

void pbFsmSetError(pbFsm_t* fsm, int32_t error) {
  if (fsm != 0) {
    fsm->lastError = error;
  }
}

bool pbFsmIsAirborne(const pbFsm_t* fsm) {
  if (fsm == 0) {
    return false;
  }
  switch (fsm->state) {
    case PB_FSM_TAKEOFF:
    case PB_FSM_HOVER:
    case PB_FSM_GOTO_START:
    case PB_FSM_HOLD:
    case PB_FSM_RUN:
    case PB_FSM_LANDING:
    case PB_FSM_ABORT:
      return true;
    default:
      return false;
  }
}

bool pbFsmIsFailsafe(int32_t error) {
  switch (error) {
    case PB_APP_ERR_MOCAP:
    case PB_APP_ERR_HEARTBEAT:
    case PB_APP_ERR_TUBE:
    case PB_APP_ERR_ARENA_EXIT:
    case PB_APP_ERR_BATTERY:
    case PB_APP_ERR_ABORT:
    case PB_APP_ERR_TUMBLED:
    case PB_APP_ERR_LAW_STEP:
    case PB_APP_ERR_HL:
    case PB_APP_ERR_RUN_TIME:
    case PB_APP_ERR_SETPOINT:
    case PB_APP_ERR_CANNOT_FLY:
    case PB_APP_ERR_POSITION:
    case PB_APP_ERR_ALONE:
      return true;
    default:
      return false;
  }
}

static bool flyingUnderMission(const pbFsm_t* fsm) {
  return pbFsmIsAirborne(fsm) && fsm->state != PB_FSM_LANDING && fsm->state != PB_FSM_ABORT;
}

void pbFsmFailsafe(pbFsm_t* fsm, int32_t reason, const pbFsmInput_t* in) {
  if (fsm == 0 || in == 0) {
    return;
  }
  if (flyingUnderMission(fsm)) {
    fsm->lastError = reason;
    enter(fsm, PB_FSM_ABORT, in->nowMs);
    if (in->canFly) {
      requestAction(fsm, PB_FSM_ACT_LAND);
    } else {
      clearAction(fsm); /* the supervisor stopped the motors; a land call would be refused */
    }
  } else if (fsm->state == PB_FSM_LANDING) {
    /* The planner is landing already: record why, no second land call. */
    fsm->lastError = reason;
    enter(fsm, PB_FSM_ABORT, in->nowMs);
  } else if (fsm->state == PB_FSM_ABORT) {
    /* Keep the first reason: it is why the drone is coming down. */
  } else {
    /* On the ground a failsafe (an abort) just drops the mission. */
    fsm->lastError = reason;
    fsm->configured = false;
    clearAction(fsm);
    enter(fsm, PB_FSM_IDLE, in->nowMs);
  }
}

void pbFsmActionRefused(pbFsm_t* fsm, pbFsmAction_t action, const pbFsmInput_t* in) {
  if (fsm == 0 || in == 0) {
    return;
  }
  const bool haveReason = pbFsmIsFailsafe(fsm->lastError);
  switch (action) {
    case PB_FSM_ACT_TAKEOFF:
      /* Still on the ground: nothing to land. */
      fsm->lastError = PB_APP_ERR_HL;
      fsm->configured = false;
      clearAction(fsm);
      enter(fsm, PB_FSM_IDLE, in->nowMs);
      break;
    case PB_FSM_ACT_GOTO_START:
      pbFsmFailsafe(fsm, PB_APP_ERR_HL, in);
      break;
    case PB_FSM_ACT_LAND:
      if (!haveReason) {
        fsm->lastError = PB_APP_ERR_HL;
      }
      break;
    default:
      break;
  }
}

/* Battery filter and hold (mission_fsm.h): true once the filtered voltage has
 * been below the limit for PB_FSM_BATTERY_HOLD_S in the air (on the ground the
 * filter runs but the hold does not: time on the ground with an old battery
 * must not count against the fresh one). Non-finite samples are not filtered
 * in (they would poison the filter); they do not reset the hold. */
static bool batteryExhausted(pbFsm_t* fsm, const pbFsmInput_t* in, bool airborne) {
  if (pbIsFinite(in->vbat)) {
    if (!fsm->vbatSeen) {
      fsm->vbatSeen = true;
      fsm->vbatFiltered = in->vbat;
    } else {
      const float dt = secondsSince(in->nowMs, fsm->vbatLastMs);
      if (dt > 0.0f) {
        const float k = dt / (PB_FSM_BATTERY_TAU_S + dt);
        fsm->vbatFiltered += k * (in->vbat - fsm->vbatFiltered);
      }
    }
    fsm->vbatLastMs = in->nowMs;
  }
  const bool low = !fsm->vbatSeen || !(fsm->vbatFiltered >= fsm->limits.batteryMinV);
  if (!low || !airborne) {
    fsm->vbatLowTiming = false;
    return false;
  }
  if (!fsm->vbatLowTiming) {
    fsm->vbatLowTiming = true;
    fsm->vbatLowSinceMs = in->nowMs;
  }
  return secondsSince(in->nowMs, fsm->vbatLowSinceMs) >= PB_FSM_BATTERY_HOLD_S;
}

/* Safety conditions that keep a drone on the ground (checked before takeoff). */
static int32_t groundSafety(const pbFsm_t* fsm, const pbFsmInput_t* in) {
  const pbFsmLimits_t* l = &fsm->limits;
  if (!in->canFly) {
    return PB_APP_ERR_CANNOT_FLY;
  }
  /* On the ground there is no thrust to sag under: the sample itself counts
   * (the filter would lag a battery just changed by a few tenths of a second,
   * well inside the airborne hold). */
  if (in->batteryLow || !pbIsFinite(in->vbat) || !(in->vbat >= l->batteryMinV)) {
    return PB_APP_ERR_BATTERY;
  }
  if (!in->positionReady) {
    return l->positionError;
  }
  if (!(in->x >= l->arenaMin[0] && in->x <= l->arenaMax[0] && in->y >= l->arenaMin[1] &&
        in->y <= l->arenaMax[1])) {
    return PB_APP_ERR_ARENA_EXIT;
  }
  return PB_APP_OK;
}

int32_t pbFsmCommand(pbFsm_t* fsm, int32_t command, const pbFsmInput_t* in, int32_t* detail) {
  int32_t scratch = 0;
  if (detail == 0) {
    detail = &scratch;
  }
  *detail = 0;
  if (fsm == 0 || in == 0) {
    return PB_FSM_RESULT_WRONG_STATE;
  }
  switch (command) {
    case PB_FSM_CMD_HEARTBEAT:
      return PB_FSM_RESULT_OK;
    case PB_FSM_CMD_ABORT:
      pbFsmFailsafe(fsm, PB_APP_ERR_ABORT, in);
      return PB_FSM_RESULT_OK;
    case PB_FSM_CMD_TAKEOFF: {
      if (!fsm->configured) {
        return PB_FSM_RESULT_NOT_CONFIGURED;
      }
      if (fsm->state != PB_FSM_CONFIGURED) {
        return PB_FSM_RESULT_WRONG_STATE;
      }
      const int32_t unsafe = groundSafety(fsm, in);
      if (unsafe != PB_APP_OK) {
        *detail = unsafe;
        fsm->lastError = unsafe;
        return PB_FSM_RESULT_UNSAFE;
      }
      fsm->lastError = PB_APP_OK;
      enter(fsm, PB_FSM_TAKEOFF, in->nowMs);
      requestAction(fsm, PB_FSM_ACT_TAKEOFF);
      return PB_FSM_RESULT_OK;
    }
    case PB_FSM_CMD_GO_TO_START:
      if (!fsm->configured) {
        return PB_FSM_RESULT_NOT_CONFIGURED;
      }
      if (fsm->state != PB_FSM_HOVER && fsm->state != PB_FSM_HOLD) {
        return PB_FSM_RESULT_WRONG_STATE;
      }
      enter(fsm, PB_FSM_GOTO_START, in->nowMs);
      requestAction(fsm, PB_FSM_ACT_GOTO_START);
      return PB_FSM_RESULT_OK;
    case PB_FSM_CMD_START:
      if (!fsm->configured) {
        return PB_FSM_RESULT_NOT_CONFIGURED;
      }
      if (fsm->state != PB_FSM_HOLD) {
        return PB_FSM_RESULT_WRONG_STATE;
      }
      enter(fsm, PB_FSM_RUN, in->nowMs);
      return PB_FSM_RESULT_OK;
    case PB_FSM_CMD_LAND:
      if (!flyingUnderMission(fsm)) {
        return PB_FSM_RESULT_WRONG_STATE;
      }
      enter(fsm, PB_FSM_LANDING, in->nowMs);
      requestAction(fsm, in->canFly ? PB_FSM_ACT_LAND : PB_FSM_ACT_NONE);
      return PB_FSM_RESULT_OK;
    default:
      return PB_FSM_RESULT_WRONG_STATE;
  }
}

/* First failsafe that applies in the air, or PB_APP_OK. Comparisons are
 * written so that NaN fails them (a NaN input is a failsafe, never a pass). */
static int32_t airborneFailsafe(pbFsm_t* fsm, const pbFsmInput_t* in) {
  const pbFsmLimits_t* l = &fsm->limits;
  const bool exhausted = batteryExhausted(fsm, in, true);
  if (in->tumbled) {
    return PB_APP_ERR_TUMBLED;
  }
  if (!in->canFly) {
    return PB_APP_ERR_CANNOT_FLY;
  }
  if (in->batteryLow || exhausted) {
    return PB_APP_ERR_BATTERY;
  }
  if (!(in->heartbeatAgeS <= l->heartbeatTimeoutS)) {
    /* Optional ground link: a swarm in RUN finishes without the ground while it
     * is whole (every peer heard); anywhere else the ground is needed. */
    if (l->groundLink != PB_FSM_GROUND_LINK_OPTIONAL || fsm->state != PB_FSM_RUN) {
      return PB_APP_ERR_HEARTBEAT;
    }
    if (in->peerSilent) {
      return PB_APP_ERR_ALONE;
    }
    if (fsm->lastError == PB_APP_OK || fsm->lastError == PB_APP_ERR_PEER_SILENT) {
      fsm->lastError = PB_APP_ERR_GROUND_LOST;
    }
  }
  if (!(in->x >= l->arenaMin[0] && in->x <= l->arenaMax[0] && in->y >= l->arenaMin[1] &&
        in->y <= l->arenaMax[1] && in->z <= l->arenaMax[2])) {
    return PB_APP_ERR_ARENA_EXIT;
  }
  if (in->position != PB_POS_OK && in->position != PB_POS_HOLD) {
    return l->positionError; /* LOST, or any value that is not a verdict */
  }
  if (fsm->state == PB_FSM_RUN) {
    if (!(in->eNorm < l->delta + l->tubeMargin)) {
      return PB_APP_ERR_TUBE;
    }
    if (!(secondsSince(in->nowMs, fsm->enteredMs) <= l->runLimitS)) {
      return PB_APP_ERR_RUN_TIME;
    }
  }
  return PB_APP_OK;
}

void pbFsmStep(pbFsm_t* fsm, const pbFsmInput_t* in, pbFsmOutput_t* out) {
  if (out == 0) {
    return;
  }
  memset(out, 0, sizeof(*out));
  if (fsm == 0 || in == 0) {
    return;
  }
  fsm->lastNowMs = in->nowMs;

  if (pbFsmIsAirborne(fsm)) {
    const int32_t reason = airborneFailsafe(fsm, in);
    if (reason != PB_APP_OK) {
      pbFsmFailsafe(fsm, reason, in);
    }
  } else {
    (void)batteryExhausted(fsm, in, false); /* keep the filter running on the ground */
  }
  const float inState = secondsSince(in->nowMs, fsm->enteredMs);

  switch (fsm->state) {
    case PB_FSM_TAKEOFF:
      if (!fsm->pendingAction && inState > HL_SETTLE_S && in->trajectoryFinished) {
        enter(fsm, PB_FSM_HOVER, in->nowMs);
      }
      break;
    case PB_FSM_GOTO_START:
      if (!fsm->pendingAction && inState > HL_SETTLE_S && in->trajectoryFinished) {
        enter(fsm, PB_FSM_HOLD, in->nowMs);
      }
      break;
    case PB_FSM_RUN:
      out->stream = (in->position == PB_POS_OK) ? PB_FSM_STREAM_LAW : PB_FSM_STREAM_HOVER;
      break;
    case PB_FSM_LANDING:
    case PB_FSM_ABORT: {
      const bool down = in->trajectoryFinished && (!in->flying || in->z < LANDED_HEIGHT_M);
      const bool motorsStopped = !in->canFly && !in->flying;
      if (!fsm->pendingAction && inState > HL_SETTLE_S &&
          (down || motorsStopped || inState > fsm->limits.landDurationS + LANDING_GRACE_S)) {
        fsm->configured = false;
        enter(fsm, PB_FSM_IDLE, in->nowMs);
      }
      break;
    }
    default:
      break;
  }

  if (fsm->pendingAction) {
    out->action = fsm->action;
    clearAction(fsm);
    if (out->action == PB_FSM_ACT_GOTO_START) {
      const float dx = fsm->limits.startX - in->x;
      const float dy = fsm->limits.startY - in->y;
      const float dz = fsm->limits.height - in->z;
      const float d = sqrtf(dx * dx + dy * dy + dz * dz);
      const float duration = d / fsm->limits.gotoSpeed;
      /* Written so that NaN takes the minimum: a go-to duration is never NaN. */
      out->gotoDurationS = (duration >= GOTO_MIN_DURATION_S) ? duration : GOTO_MIN_DURATION_S;
    }
  }
}

pbFsmAction_t pbFsmTakeAction(pbFsm_t* fsm) {
  if (fsm == 0 || !fsm->pendingAction) {
    return PB_FSM_ACT_NONE;
  }
  const pbFsmAction_t action = fsm->action;
  clearAction(fsm);
  return action;
}

const char* pbFsmStateName(int32_t state) {
  switch (state) {
    case PB_FSM_IDLE: return "IDLE";
    case PB_FSM_CONFIGURED: return "CONFIGURED";
    case PB_FSM_TAKEOFF: return "TAKEOFF";
    case PB_FSM_HOVER: return "HOVER";
    case PB_FSM_GOTO_START: return "GOTO_START";
    case PB_FSM_HOLD: return "HOLD";
    case PB_FSM_RUN: return "RUN";
    case PB_FSM_LANDING: return "LANDING";
    case PB_FSM_ABORT: return "ABORT";
    default: return "UNKNOWN";
  }
}

int32_t pbFsmSizeof(int32_t which) {
  switch (which) {
    case 0: return (int32_t)sizeof(pbFsm_t);
    case 1: return (int32_t)sizeof(pbFsmLimits_t);
    case 2: return (int32_t)sizeof(pbFsmInput_t);
    case 3: return (int32_t)sizeof(pbFsmOutput_t);
    default: return -1;
  }
}
