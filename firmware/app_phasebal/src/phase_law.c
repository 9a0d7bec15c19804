/**
 * @file phase_law.c
 * The turn-rate law: barrier term, M-harmonic phase coupling, saturation.
 */
#include "phase_law.h"

#include <math.h>
#include <string.h>

#include "pb_math.h"
#include "pb_status.h"

#define RATE_MAX_HZ 1000.0f
#define POSE_LIMIT 1e4f
/* Phases beyond this are not phases; a peer reporting one is left out. */
#define PEER_PHASE_LIMIT 1e3f

/* 1/m for the harmonic weights, m = 0..PB_MAX_HARMONICS. */
static const float INV_HARMONIC[PB_MAX_HARMONICS + 1] = {
  0.0f, 1.0f / 1, 1.0f / 2, 1.0f / 3, 1.0f / 4, 1.0f / 5, 1.0f / 6, 1.0f / 7, 1.0f / 8,
  1.0f / 9, 1.0f / 10, 1.0f / 11, 1.0f / 12, 1.0f / 13, 1.0f / 14, 1.0f / 15, 1.0f / 16,
  1.0f / 17, 1.0f / 18, 1.0f / 19, 1.0f / 20, 1.0f / 21, 1.0f / 22, 1.0f / 23, 1.0f / 24,
  1.0f / 25, 1.0f / 26, 1.0f / 27, 1.0f / 28, 1.0f / 29, 1.0f / 30, 1.0f / 31, 1.0f / 32,
};

static bool positiveFinite(float x) {
  return pbIsFinite(x) && x > 0.0f;
}

float pbLawDefaultUMax(const pbLawConfig_t* config) {
  pbCurve_t scratch;
  if (config == 0 || pbCurveInit(&scratch, &config->curve) != PB_OK ||
      !positiveFinite(config->speed)) {
    return -1.0f;
  }
  return 1.5f * config->speed * scratch.kappaMax;
}

int32_t pbLawInit(pbLaw_t* law, const pbLawConfig_t* config) {
  if (law == 0 || config == 0) {
    return PB_ERR_NULL;
  }
  memset(law, 0, sizeof(*law));
  int32_t status = pbCurveInit(&law->curve, &config->curve);
  if (status != PB_OK) {
    return status;
  }
  if (!positiveFinite(config->kc)) {
    return PB_ERR_KC;
  }
  if (!pbIsFinite(config->k)) {
    return PB_ERR_K;
  }
  if (!positiveFinite(config->delta)) {
    return PB_ERR_DELTA;
  }
  if (!positiveFinite(config->speed)) {
    return PB_ERR_SPEED;
  }
  /* Below v kappa_max the agent cannot follow the curve's tightest bend and
   * the barrier guarantee is lost (MATH.md, saturation). */
  if (!pbIsFinite(config->uMax) || config->uMax < config->speed * law->curve.kappaMax) {
    return PB_ERR_U_MAX;
  }
  if (!positiveFinite(config->rateHz) || config->rateHz > RATE_MAX_HZ) {
    return PB_ERR_RATE;
  }
  if (config->nAgents < 1 || config->nAgents > PB_MAX_AGENTS) {
    return PB_ERR_N_AGENTS;
  }
  if (config->harmonics != PB_HARMONICS_SPLAY &&
      (config->harmonics < 0 || config->harmonics > PB_MAX_HARMONICS)) {
    return PB_ERR_HARMONICS;
  }
  if (!positiveFinite(config->peerTimeoutS)) {
    return PB_ERR_PEER_TIMEOUT;
  }
  if (config->sampledCorrection != 0 && config->sampledCorrection != 1) {
    return PB_ERR_SAMPLED_CORRECTION;
  }
  law->config = *config;
  law->harmonics = (config->harmonics == PB_HARMONICS_SPLAY) ? config->nAgents / 2 : config->harmonics;
  law->omegaNominal = PB_TWO_PI * config->speed / law->curve.perimeter;
  law->period = 1.0f / config->rateHz;
  law->configured = 1;
  return PB_OK;
}

static bool poseValid(const pbPose_t* pose) {
  return pbIsFinite(pose->x) && pbIsFinite(pose->y) && pbIsFinite(pose->theta) &&
         fabsf(pose->x) < POSE_LIMIT && fabsf(pose->y) < POSE_LIMIT && fabsf(pose->theta) < POSE_LIMIT;
}

/* (K/N) sum_j sum_m (1/m) sin(m (psi_j - psi_k)), with the peers' phases
 * predicted forward by (age + lead) at the nominal rate. The m-th harmonic
 * is Im(d^m) with d = e^{i (psi_j - psi_k)}: one sine/cosine per peer, then
 * complex products. */
static float phaseCoupling(const pbLaw_t* law, float ownPhase, float lead, const pbPeer_t* peers,
                           int32_t nPeers, int32_t* used) {
  const int32_t harmonics = law->harmonics;
  float sum = 0.0f;
  int32_t count = 0;
  for (int32_t j = 0; j < nPeers; j++) {
    const pbPeer_t* peer = &peers[j];
    if (!pbIsFinite(peer->phase) || !pbIsFinite(peer->ageS) || peer->ageS < 0.0f ||
        peer->ageS > law->config.peerTimeoutS || fabsf(peer->phase) > PEER_PHASE_LIMIT) {
      continue;
    }
    count++;
    const float predicted = peer->phase + law->omegaNominal * (peer->ageS + lead);
    float dIm, dRe;
    pbSinCos(pbWrapPi(predicted - ownPhase), &dIm, &dRe);
    float pRe = dRe;
    float pIm = dIm;
    float term = 0.0f;
    for (int32_t m = 1; m <= harmonics; m++) {
      term += INV_HARMONIC[m] * pIm;
      const float nextRe = pRe * dRe - pIm * dIm;
      pIm = pRe * dIm + pIm * dRe;
      pRe = nextRe;
    }
    sum += term;
  }
  *used = count;
  return law->config.k * sum / (float)law->config.nAgents;
}

float pbLawTubeError(const pbLaw_t* law, const pbPose_t* pose) {
  float xl, yl, thetal;
  pbCurveToLocal(&law->curve, pose->x, pose->y, pose->theta, &xl, &yl, &thetal);
  pbCurveLocal_t geo;
  pbCurveEvalLocal(&law->curve, thetal, &geo);
  const float ex = xl - geo.contactX;
  const float ey = yl - geo.contactY;
  return sqrtf(ex * ex + ey * ey);
}

int32_t pbLawStep(const pbLaw_t* law, const pbPose_t* pose, float uApplied,
                  const pbPeer_t* peers, int32_t nPeers, pbLawOutput_t* out) {
  if (out == 0) {
    return PB_ERR_NULL;
  }
  memset(out, 0, sizeof(*out));
  if (law == 0 || pose == 0) {
    return PB_ERR_NULL;
  }
  if (!law->configured) {
    return PB_ERR_NOT_CONFIGURED;
  }
  if (!poseValid(pose)) {
    return PB_ERR_POSE;
  }
  if (!pbIsFinite(uApplied) || fabsf(uApplied) > POSE_LIMIT) {
    return PB_ERR_U_APPLIED;
  }
  if (nPeers < 0 || nPeers > PB_MAX_AGENTS || (nPeers > 0 && peers == 0)) {
    return PB_ERR_PEER_COUNT;
  }
  const pbLawConfig_t* cfg = &law->config;
  const pbCurve_t* curve = &law->curve;

  /* Measured pose: what the beacon reports and the tube test sees. */
  float xl, yl, thetal;
  pbCurveToLocal(curve, pose->x, pose->y, pose->theta, &xl, &yl, &thetal);
  pbCurveLocal_t geo;
  pbCurveEvalLocal(curve, thetal, &geo);
  float ex = xl - geo.contactX;
  float ey = yl - geo.contactY;
  out->phase = geo.phase;
  out->eNorm = sqrtf(ex * ex + ey * ey);
  pbCurveFromLocal(curve, geo.contactX, geo.contactY, &out->contactX, &out->contactY);

  /* Sampled-data correction: move along the arc being flown to the middle
   * of the coming hold interval (in the local frame the turn rate's sign
   * flips with the mirror). */
  float lead = 0.0f;
  if (cfg->sampledCorrection) {
    lead = 0.5f * law->period;
    const float turn = (float)curve->params.direction * uApplied * lead;
    const float half = 0.5f * turn;
    float sh, ch;
    pbSinCos(half, &sh, &ch);
    const float sinc = (fabsf(half) < 1e-4f) ? 1.0f - half * half * (1.0f / 6.0f) : sh / half;
    float sm, cm;
    pbSinCos(thetal + half, &sm, &cm);
    const float chord = cfg->speed * lead * sinc;
    xl += chord * cm;
    yl += chord * sm;
    thetal += turn;
    pbCurveEvalLocal(curve, thetal, &geo);
    ex = xl - geo.contactX;
    ey = yl - geo.contactY;
  }

  /* Barrier term, with the denominator floored so that a pose measured past
   * the boundary still steers back instead of flipping sign. */
  float room = cfg->delta * cfg->delta - (ex * ex + ey * ey);
  const float floorRoom = PB_BARRIER_FLOOR * cfg->delta * cfg->delta;
  if (room < floorRoom) {
    room = floorRoom;
  }
  out->barrier = (ex * geo.cosTheta + ey * geo.sinTheta) / room;

  int32_t used = 0;
  const float coupling = phaseCoupling(law, geo.phase, lead, peers, nPeers, &used);
  out->peersUsed = used;
  out->zeta = cfg->kc * out->barrier - coupling;
  out->kappa = geo.kappa;

  float u = (float)curve->params.direction * cfg->speed * geo.kappa * (1.0f + out->zeta);
  if (u > cfg->uMax) {
    u = cfg->uMax;
    out->saturated = 1;
  } else if (u < -cfg->uMax) {
    u = -cfg->uMax;
    out->saturated = 1;
  }
  out->u = u;
  return PB_OK;
}
