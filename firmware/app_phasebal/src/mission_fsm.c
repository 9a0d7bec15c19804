/**
 * @file mission_fsm.c
 * Transitions and failsafes of the mission state machine (mission_fsm.h).
 */
#include "mission_fsm.h"

#include <math.h>
#include <string.h>

#include "pb_math.h"

/* Below this height with the trajectory finished, a landing is complete. */
#define LANDED_HEIGHT_M 0.05f
/* A landing that has not finished this long after its planned duration is
 * declared complete anyway (the HL planner stops the motors at its end). */
#define LANDING_GRACE_S 3.0f
/* HL trajectories report "finished" only after this long in the state, so a
 * stale "finished" from the previous trajectory is not taken for the new one. */
#define HL_SETTLE_S 0.1f
#define GOTO_MIN_DURATION_S 1.0f

static void enter(pbFsm_t* fsm, pbFsmState_t state, float nowS) {
  fsm->state = state;
  fsm->enteredS = nowS;
}

static void requestAction(pbFsm_t* fsm, pbFsmAction_t action) {
  fsm->pendingAction = true;
  fsm->action = action;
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
  if (!pbIsFinite(l->height) || l->height < 0.2f || l->height > l->arenaMax[2] || l->height < l->arenaMin[2]) {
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
      !finitePositive(l->gotoSpeed) || !finitePositive(l->landDurationS)) {
    return PB_APP_ERR_LIMITS;
  }
  return PB_APP_OK;
}

int32_t pbFsmConfigure(pbFsm_t* fsm, const pbFsmLimits_t* limits, float nowS) {
  if (fsm == 0 || limits == 0) {
    return PB_FSM_RESULT_WRONG_STATE;
  }
  if (fsm->state != PB_FSM_IDLE && fsm->state != PB_FSM_CONFIGURED) {
    return PB_FSM_RESULT_WRONG_STATE;
  }
  fsm->limits = *limits;
  fsm->configured = true;
  fsm->lastError = PB_APP_OK;
  enter(fsm, PB_FSM_CONFIGURED, nowS);
  return PB_FSM_RESULT_OK;
}

void pbFsmSetError(pbFsm_t* fsm, int32_t error) {
  if (fsm != 0) {
    fsm->lastError = error;
  }
}

bool pbFsmIsAirborne(const pbFsm_t* fsm) {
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

static bool flyingUnderMission(const pbFsm_t* fsm) {
  return pbFsmIsAirborne(fsm) && fsm->state != PB_FSM_LANDING && fsm->state != PB_FSM_ABORT;
}

void pbFsmFailsafe(pbFsm_t* fsm, int32_t reason, float nowS) {
  if (fsm == 0) {
    return;
  }
  fsm->lastError = reason;
  if (flyingUnderMission(fsm)) {
    enter(fsm, PB_FSM_ABORT, nowS);
    requestAction(fsm, PB_FSM_ACT_LAND);
  } else if (!pbFsmIsAirborne(fsm)) {
    /* On the ground an abort just drops the mission. */
    fsm->configured = false;
    enter(fsm, PB_FSM_IDLE, nowS);
  }
}

/* Safety conditions that keep a drone on the ground (checked before takeoff). */
static int32_t groundSafety(const pbFsm_t* fsm, const pbFsmInput_t* in) {
  const pbFsmLimits_t* l = &fsm->limits;
  if (in->batteryLow || in->vbat < l->batteryMinV) {
    return PB_APP_ERR_BATTERY;
  }
  if (in->mocapAgeS < 0.0f || in->mocapAgeS > l->mocapTimeoutS) {
    return PB_APP_ERR_MOCAP;
  }
  if (in->x < l->arenaMin[0] || in->x > l->arenaMax[0] || in->y < l->arenaMin[1] || in->y > l->arenaMax[1]) {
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
      pbFsmFailsafe(fsm, PB_APP_ERR_ABORT, in->nowS);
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
      enter(fsm, PB_FSM_TAKEOFF, in->nowS);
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
      enter(fsm, PB_FSM_GOTO_START, in->nowS);
      requestAction(fsm, PB_FSM_ACT_GOTO_START);
      return PB_FSM_RESULT_OK;
    case PB_FSM_CMD_START:
      if (!fsm->configured) {
        return PB_FSM_RESULT_NOT_CONFIGURED;
      }
      if (fsm->state != PB_FSM_HOLD) {
        return PB_FSM_RESULT_WRONG_STATE;
      }
      enter(fsm, PB_FSM_RUN, in->nowS);
      return PB_FSM_RESULT_OK;
    case PB_FSM_CMD_LAND:
      if (!flyingUnderMission(fsm)) {
        return PB_FSM_RESULT_WRONG_STATE;
      }
      enter(fsm, PB_FSM_LANDING, in->nowS);
      requestAction(fsm, PB_FSM_ACT_LAND);
      return PB_FSM_RESULT_OK;
    default:
      return PB_FSM_RESULT_WRONG_STATE;
  }
}

/* First failsafe that applies in the air, or PB_APP_OK. */
static int32_t airborneFailsafe(const pbFsm_t* fsm, const pbFsmInput_t* in) {
  const pbFsmLimits_t* l = &fsm->limits;
  if (in->tumbled) {
    return PB_APP_ERR_TUMBLED;
  }
  if (in->batteryLow || in->vbat < l->batteryMinV) {
    return PB_APP_ERR_BATTERY;
  }
  if (!(in->heartbeatAgeS <= l->heartbeatTimeoutS)) {
    return PB_APP_ERR_HEARTBEAT;
  }
  if (!(in->x >= l->arenaMin[0] && in->x <= l->arenaMax[0] && in->y >= l->arenaMin[1] &&
        in->y <= l->arenaMax[1] && in->z <= l->arenaMax[2])) {
    return PB_APP_ERR_ARENA_EXIT;
  }
  if (in->mocapAgeS < 0.0f || !(in->mocapAgeS <= 2.0f * l->mocapTimeoutS)) {
    return PB_APP_ERR_MOCAP;
  }
  if (fsm->state == PB_FSM_RUN && !(in->eNorm < l->delta * (1.0f + l->tubeMargin))) {
    return PB_APP_ERR_TUBE;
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
  fsm->lastNowS = in->nowS;
  const float inState = in->nowS - fsm->enteredS;

  if (flyingUnderMission(fsm)) {
    const int32_t reason = airborneFailsafe(fsm, in);
    if (reason != PB_APP_OK) {
      pbFsmFailsafe(fsm, reason, in->nowS);
    }
  }

  switch (fsm->state) {
    case PB_FSM_TAKEOFF:
      if (!fsm->pendingAction && inState > HL_SETTLE_S && in->trajectoryFinished) {
        enter(fsm, PB_FSM_HOVER, in->nowS);
      }
      break;
    case PB_FSM_GOTO_START:
      if (!fsm->pendingAction && inState > HL_SETTLE_S && in->trajectoryFinished) {
        enter(fsm, PB_FSM_HOLD, in->nowS);
      }
      break;
    case PB_FSM_RUN:
      out->stream = (in->mocapAgeS > fsm->limits.mocapTimeoutS) ? PB_FSM_STREAM_HOVER : PB_FSM_STREAM_LAW;
      break;
    case PB_FSM_LANDING:
    case PB_FSM_ABORT: {
      const bool down = in->trajectoryFinished && (!in->flying || in->z < LANDED_HEIGHT_M);
      if (!fsm->pendingAction && inState > HL_SETTLE_S &&
          (down || inState > fsm->limits.landDurationS + LANDING_GRACE_S)) {
        fsm->configured = false;
        enter(fsm, PB_FSM_IDLE, in->nowS);
      }
      break;
    }
    default:
      break;
  }

  if (fsm->pendingAction) {
    out->action = fsm->action;
    fsm->pendingAction = false;
    if (out->action == PB_FSM_ACT_GOTO_START) {
      const float dx = fsm->limits.startX - in->x;
      const float dy = fsm->limits.startY - in->y;
      const float dz = fsm->limits.height - in->z;
      const float d = sqrtf(dx * dx + dy * dy + dz * dz);
      float duration = d / fsm->limits.gotoSpeed;
      out->gotoDurationS = duration < GOTO_MIN_DURATION_S ? GOTO_MIN_DURATION_S : duration;
    }
  }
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
