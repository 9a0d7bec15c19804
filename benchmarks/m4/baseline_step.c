/**
 * @file baseline_step.c
 * Same arithmetic, checks and order as pbLawStep (phase_law.c), built from
 * the core's public geometry and math functions; only the phase differs.
 */
#include "baseline_step.h"

#include <math.h>
#include <string.h>

#include "pb_math.h"
#include "pb_status.h"

#define POSE_LIMIT 1e4f
#define PEER_PHASE_LIMIT 1e3f

static const float INV_HARMONIC[PB_MAX_HARMONICS + 1] = {
  0.0f, 1.0f / 1, 1.0f / 2, 1.0f / 3, 1.0f / 4, 1.0f / 5, 1.0f / 6, 1.0f / 7, 1.0f / 8,
  1.0f / 9, 1.0f / 10, 1.0f / 11, 1.0f / 12, 1.0f / 13, 1.0f / 14, 1.0f / 15, 1.0f / 16,
  1.0f / 17, 1.0f / 18, 1.0f / 19, 1.0f / 20, 1.0f / 21, 1.0f / 22, 1.0f / 23, 1.0f / 24,
  1.0f / 25, 1.0f / 26, 1.0f / 27, 1.0f / 28, 1.0f / 29, 1.0f / 30, 1.0f / 31, 1.0f / 32,
};

/* pbCurveEvalLocal for an ellipse, phase by the elliptic integral. */
static void evalLocal(const pbCurve_t* curve, const carlsonCurve_t* cc, float thetal,
                      pbCurveLocal_t* out) {
  float s, c;
  pbSinCos(thetal, &s, &c);
  out->sinTheta = s;
  out->cosTheta = c;
  const float a = curve->params.a;
  const float b = curve->params.b;
  const float a2 = a * a;
  const float b2 = b * b;
  const float h = sqrtf(a2 * s * s + b2 * c * c);
  out->contactX = a2 * s / h;
  out->contactY = -b2 * c / h;
  out->kappa = h * h * h / (a2 * b2);
  out->phase = carlsonPhase(cc, pbAtan2(-b * c, a * s));
}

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

int32_t baselineLawStep(const pbLaw_t* law, const carlsonCurve_t* cc, const pbPose_t* pose,
                        float uApplied, const pbPeer_t* peers, int32_t nPeers, pbLawOutput_t* out) {
  if (out == 0) {
    return PB_ERR_NULL;
  }
  memset(out, 0, sizeof(*out));
  if (law == 0 || pose == 0 || cc == 0) {
    return PB_ERR_NULL;
  }
  if (!law->configured) {
    return PB_ERR_NOT_CONFIGURED;
  }
  if (!(pbIsFinite(pose->x) && pbIsFinite(pose->y) && pbIsFinite(pose->theta) &&
        fabsf(pose->x) < POSE_LIMIT && fabsf(pose->y) < POSE_LIMIT &&
        fabsf(pose->theta) < POSE_LIMIT)) {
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

  float xl, yl, thetal;
  pbCurveToLocal(curve, pose->x, pose->y, pose->theta, &xl, &yl, &thetal);
  pbCurveLocal_t geo;
  evalLocal(curve, cc, thetal, &geo);
  float ex = xl - geo.contactX;
  float ey = yl - geo.contactY;
  out->phase = geo.phase;
  out->eNorm = sqrtf(ex * ex + ey * ey);
  pbCurveFromLocal(curve, geo.contactX, geo.contactY, &out->contactX, &out->contactY);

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
    evalLocal(curve, cc, thetal, &geo);
    ex = xl - geo.contactX;
    ey = yl - geo.contactY;
  }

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
