/**
 * @file position_source.c
 * The position-source verdict (position_source.h).
 */
#include "position_source.h"

#include <math.h>
#include <string.h>

#include "pb_math.h"

uint8_t pbPosBitCount(uint16_t map) {
  uint8_t n = 0;
  for (uint32_t i = 0; i < 16u; i++) {
    n = (uint8_t)(n + ((map >> i) & 1u));
  }
  return n;
}

int32_t pbPosCheckLimits(const pbPosLimits_t* l) {
  if (l == 0) {
    return PB_POS_LIMITS_SYSTEM;
  }
  if (l->system != PB_POS_SYSTEM_MOCAP && l->system != PB_POS_SYSTEM_LIGHTHOUSE &&
      l->system != PB_POS_SYSTEM_LOCO) {
    return PB_POS_LIMITS_SYSTEM;
  }
  if (l->timeoutMs == 0u || l->timeoutMs > PB_POS_TIMEOUT_LIMIT_MS) {
    return PB_POS_LIMITS_TIMEOUT;
  }
  if (l->system != PB_POS_SYSTEM_MOCAP &&
      !(pbIsFinite(l->stdMaxM) && l->stdMaxM > 0.0f && l->stdMaxM <= PB_POS_STD_MAX_LIMIT_M)) {
    return PB_POS_LIMITS_STD;
  }
  if (l->system == PB_POS_SYSTEM_LIGHTHOUSE &&
      (l->minBaseStations < 1u || l->minBaseStations > PB_LH_MAX_BASE_STATIONS)) {
    return PB_POS_LIMITS_BASE_STATIONS;
  }
  return PB_POS_LIMITS_OK;
}

void pbPosInit(pbPos_t* pos) {
  if (pos == 0) {
    return;
  }
  memset(pos, 0, sizeof(*pos));
  pos->verdict = PB_POS_LOST;
  pos->why = PB_POS_WHY_NEVER;
  pos->stdM = NAN;
}

int32_t pbPosConfigure(pbPos_t* pos, const pbPosLimits_t* limits) {
  if (pos == 0) {
    return PB_POS_LIMITS_SYSTEM;
  }
  const int32_t status = pbPosCheckLimits(limits);
  if (status != PB_POS_LIMITS_OK) {
    return status;
  }
  pbPosInit(pos);
  pos->limits = *limits;
  pos->configured = true;
  return PB_POS_LIMITS_OK;
}

static int32_t mocapStep(pbPos_t* pos, const pbPosInput_t* in) {
  const float timeoutS = (float)pos->limits.timeoutMs * 0.001f;
  const float age = in->mocapAgeS;
  if (!pbIsFinite(age) || age < 0.0f) {
    pos->why = PB_POS_WHY_NEVER;
    return PB_POS_LOST;
  }
  if (!(age <= timeoutS)) {
    pos->why = PB_POS_WHY_AGE;
    return age <= 2.0f * timeoutS ? PB_POS_HOLD : PB_POS_LOST;
  }
  return PB_POS_OK;
}

/* The system's own health now (position_source.h); also counts the sources. */
static bool healthyNow(pbPos_t* pos, const pbPosInput_t* in) {
  if (pos->limits.system == PB_POS_SYSTEM_LIGHTHOUSE) {
    pos->sources = pbPosBitCount(in->bsActive);
    return in->lhStatus == PB_LH_STATUS_TO_ESTIMATOR && pos->sources >= pos->limits.minBaseStations;
  }
  if (in->locoMode == PB_LOCO_MODE_TWR) {
    pos->sources = pbPosBitCount(in->rangingState);
    return pos->sources >= PB_LOCO_TWR_MIN_ANCHORS;
  }
  pos->sources = 0;
  return in->locoMode == PB_LOCO_MODE_TDOA2 || in->locoMode == PB_LOCO_MODE_TDOA3;
}

static int32_t onboardStep(pbPos_t* pos, const pbPosInput_t* in) {
  int32_t verdict = PB_POS_OK;
  const bool healthy = healthyNow(pos, in);
  if (healthy) {
    pos->unhealthy = false;
  } else {
    if (!pos->unhealthy) {
      pos->unhealthy = true;
      pos->unhealthySinceMs = in->nowMs;
    }
    pos->why |= PB_POS_WHY_UNHEALTHY;
    const uint32_t badMs = in->nowMs - pos->unhealthySinceMs;
    if (badMs > pos->limits.timeoutMs) {
      pos->why |= PB_POS_WHY_HEALTH;
      verdict = badMs > 2u * pos->limits.timeoutMs ? PB_POS_LOST : PB_POS_HOLD;
    }
  }
  float var = in->varX;
  var = in->varY > var ? in->varY : var;
  var = in->varZ > var ? in->varZ : var;
  if (!pbIsFinite(in->varX) || !pbIsFinite(in->varY) || !pbIsFinite(in->varZ) ||
      in->varX < 0.0f || in->varY < 0.0f || in->varZ < 0.0f) {
    pos->why |= PB_POS_WHY_NOT_FINITE;
    pos->stdM = NAN;
    return PB_POS_LOST;
  }
  pos->stdM = sqrtf(var);
  const float limit = pos->limits.stdMaxM;
  if (pos->stdM > limit) {
    pos->why |= PB_POS_WHY_STD;
    const int32_t byStd = pos->stdM > 2.0f * limit ? PB_POS_LOST : PB_POS_HOLD;
    verdict = byStd > verdict ? byStd : verdict;
  }
  return verdict;
}

int32_t pbPosStep(pbPos_t* pos, const pbPosInput_t* in) {
  if (pos == 0) {
    return PB_POS_LOST;
  }
  pos->why = 0;
  if (in == 0 || !pos->configured) {
    pos->verdict = PB_POS_LOST;
    pos->why = PB_POS_WHY_NEVER;
    return PB_POS_LOST;
  }
  const int32_t verdict =
      pos->limits.system == PB_POS_SYSTEM_MOCAP ? mocapStep(pos, in) : onboardStep(pos, in);
  pos->verdict = (uint8_t)verdict;
  return verdict;
}

bool pbPosTakeoffOk(const pbPos_t* pos) {
  if (pos == 0 || !pos->configured || pos->verdict != PB_POS_OK) {
    return false;
  }
  if (pos->limits.system == PB_POS_SYSTEM_MOCAP) {
    return true;
  }
  return !pos->unhealthy && pos->stdM <= 0.5f * pos->limits.stdMaxM;
}
