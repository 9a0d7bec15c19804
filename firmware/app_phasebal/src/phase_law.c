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

#define KERNEL_STEP (PB_PI / (float)PB_KERNEL_INTERVALS)

static bool positiveFinite(float x) {
  return pbIsFinite(x) && x > 0.0f;
}

float pbLawDefaultUMax(const pbLawConfig_t* config) {
  if (config == 0 || pbCurveCheck(&config->curve) != PB_OK || !positiveFinite(config->speed)) {
    return -1.0f;
  }
  return 1.5f * config->speed * pbCurveKappaMax(&config->curve);
}

/* f_M and f_M' at every node: e^{i m x} by repeated complex products. */
static void buildKernel(pbLaw_t* law) {
  for (int32_t i = 0; i <= PB_KERNEL_INTERVALS; i++) {
    float s1, c1;
    pbSinCos((float)i * KERNEL_STEP, &s1, &c1);
    float sm = s1;
    float cm = c1;
    float value = 0.0f;
    float slope = 0.0f;
    for (int32_t m = 1; m <= law->harmonics; m++) {
      value += sm / (float)m;
      slope += cm;
      const float next = cm * c1 - sm * s1;
      sm = sm * c1 + cm * s1;
      cm = next;
    }
    law->kernel[i] = value;
    law->kernelSlope[i] = slope * KERNEL_STEP;
  }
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
   * the barrier guarantee is lost (docs/FORMULAS.md, saturation). */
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
  buildKernel(law);
  law->omegaNominal = PB_TWO_PI * config->speed / law->curve.perimeter;
  law->period = 1.0f / config->rateHz;
  law->configured = 1;
  return PB_OK;
}

/* Comparisons written so that NaN fails them, and infinities exceed the limit. */
static bool poseValid(const pbPose_t* pose) {
  return fabsf(pose->x) < POSE_LIMIT && fabsf(pose->y) < POSE_LIMIT && fabsf(pose->theta) < POSE_LIMIT;
}

/* f_M(x) from the table: odd and 2 pi periodic. Phase differences of
 * reported-and-predicted phases lie within a turn or two of 0, so two
 * conditional steps usually replace the general wrap. */
static float kernelAt(const pbLaw_t* law, float x) {
  float w = x;
  if (w < 0.0f) {
    w += PB_TWO_PI;
  }
  if (w >= PB_TWO_PI) {
    w -= PB_TWO_PI;
  }
  if (!(w >= 0.0f && w < PB_TWO_PI)) {
    w = pbWrapTwoPi(w);
  }
  float sign = 1.0f;
  if (w > PB_PI) {
    w = PB_TWO_PI - w;
    sign = -1.0f;
  }
  const float pos = w * (1.0f / KERNEL_STEP);
  int32_t i = (int32_t)pos;
  if (i > PB_KERNEL_INTERVALS - 1) {
    i = PB_KERNEL_INTERVALS - 1;
  }
  /* Cubic Hermite in Horner form; slopes are stored pre-scaled by the step. */
  const float s = pos - (float)i;
  const float y0 = law->kernel[i];
  const float d0 = law->kernelSlope[i];
  const float d1 = law->kernelSlope[i + 1];
  const float rise = law->kernel[i + 1] - y0;
  return sign * (y0 + s * (d0 + s * ((3.0f * rise - 2.0f * d0 - d1) + s * (d0 + d1 - 2.0f * rise))));
}

/* (K/N) sum_j f_M(psi_j - psi_k), with the peers' phases predicted forward
 * by (age + lead) at the nominal rate. */
static float phaseCoupling(const pbLaw_t* law, float ownPhase, float lead, const pbPeer_t* peers,
                           int32_t nPeers, int32_t* used) {
  const float timeout = law->config.peerTimeoutS;
  float sum = 0.0f;
  int32_t count = 0;
  for (int32_t j = 0; j < nPeers; j++) {
    const pbPeer_t* peer = &peers[j];
    /* Written so that NaN fails: a NaN or infinite age or phase is left out. */
    if (!(peer->ageS >= 0.0f && peer->ageS <= timeout && fabsf(peer->phase) <= PEER_PHASE_LIMIT)) {
      continue;
    }
    count++;
    const float predicted = peer->phase + law->omegaNominal * (peer->ageS + lead);
    sum += kernelAt(law, predicted - ownPhase);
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
  return pbLawStepWith(law, pbCurveEvalLocal, pose, uApplied, peers, nPeers, out);
}

int32_t pbLawStepWith(const pbLaw_t* law, pbCurveEvalFn_t evalLocal, const pbPose_t* pose,
                      float uApplied, const pbPeer_t* peers, int32_t nPeers, pbLawOutput_t* out) {
  if (out == 0) {
    return PB_ERR_NULL;
  }
  memset(out, 0, sizeof(*out));
  if (law == 0 || pose == 0 || evalLocal == 0) {
    return PB_ERR_NULL;
  }
  if (!law->configured) {
    return PB_ERR_NOT_CONFIGURED;
  }
  if (!poseValid(pose)) {
    return PB_ERR_POSE;
  }
  if (!(fabsf(uApplied) < POSE_LIMIT)) {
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
  evalLocal(curve, thetal, &geo);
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
    /* sin(h)/h by its series while |h| < 0.1 rad (error < 3e-10); at 50 Hz
     * |h| = |u| T / 4 stays below that up to u = 20 rad/s. */
    float sinc;
    if (fabsf(half) < 0.1f) {
      const float h2 = half * half;
      sinc = 1.0f - h2 * (1.0f / 6.0f) * (1.0f - h2 * (1.0f / 20.0f));
    } else {
      float sh, ch;
      pbSinCos(half, &sh, &ch);
      sinc = sh / half;
    }
    float sm, cm;
    pbSinCos(thetal + half, &sm, &cm);
    const float chord = cfg->speed * lead * sinc;
    xl += chord * cm;
    yl += chord * sm;
    thetal += turn;
    evalLocal(curve, thetal, &geo);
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
