/**
 * @file phase_law.c
 * The turn-rate law: barrier term, M-harmonic phase coupling, saturation.
 */
#include "phase_law.h"

#include <math.h>
#include <string.h>

#include "pb_math.h"
#include "pb_status.h"

#define POSE_LIMIT 1e4f
/* Tube half-widths below a millimetre are not tubes (and delta^2 would
 * underflow the barrier's floor). */
#define DELTA_MIN 1e-3f
/* Absurd beyond this, whatever the curve: rad/s. */
#define U_MAX_LIMIT 100.0f
#define PEER_TIMEOUT_MAX_S 10.0f
/* zeta is finite and far below this for every admitted configuration and pose. */
#define ZETA_LIMIT 1e30f
/* Headings sampled per quarter turn to bound the curve's slopes, and the
 * margin on the sampled maxima (the functions are smooth; see below). */
#define RHO_SLOPE_SAMPLES 256
#define RHO_SLOPE_MARGIN 1.05f
/* Largest heading-lag term the keep-e rate corrects for (ln rho units). */
#define KEEP_LAG_MAX 0.1f
/* Bisection steps of the tube guard between the keep-e turn rate and the law's. */
#define GUARD_BISECTIONS 4
/* The guard's relative test needs |e| clearly away from 0 (it divides by it). */
#define GUARD_RELATIVE_MIN 0.1f
/* Phases beyond this are not phases; a peer reporting one is left out. */
#define PEER_PHASE_LIMIT 1e3f

#define KERNEL_STEP (PB_PI / (float)PB_KERNEL_INTERVALS)

static bool positiveFinite(float x) {
  return pbIsFinite(x) && x > 0.0f;
}

/* Within (0, limit]; false for NaN and infinities. */
static bool inRange(float x, float lo, float hi) {
  return pbIsFinite(x) && x >= lo && x <= hi;
}

/* How fast an ellipse's geometry changes with the heading, sampled over a
 * quarter turn (the functions have the ellipse's symmetry) at 256 headings,
 * plus 5 %. With rho = 1 / kappa = a^2 b^2 / h^3 and
 * h = sqrt(a^2 sin^2 + b^2 cos^2):
 *   |rho'|       = 3 a^2 b^2 |a^2 - b^2| |sin cos| / h^5
 *   |(ln rho)'|  = 3 |a^2 - b^2| |sin cos| / h^2
 *   |kappa'|     = 3 h |a^2 - b^2| |sin cos| / (a^2 b^2)
 * Each is smooth with its peak at least b/a rad wide (aspect >= 0.1, so
 * >= 16 samples across it): the sampled maximum is within 1 % of the true one. */
typedef struct {
  float rho;     /* m/rad */
  float logRho;  /* 1/rad */
  float kappa;   /* 1/(m rad) */
} curveSlopes_t;

static void curveSlopes(const pbCurveParams_t* params, curveSlopes_t* out) {
  memset(out, 0, sizeof(*out));
  if (params->kind == PB_CURVE_CIRCLE) {
    return;
  }
  const float a2 = params->a * params->a;
  const float b2 = params->b * params->b;
  const float spread = fabsf(a2 - b2);
  for (int32_t i = 0; i <= RHO_SLOPE_SAMPLES; i++) {
    float s, c;
    pbSinCos(PB_HALF_PI * (float)i / (float)RHO_SLOPE_SAMPLES, &s, &c);
    const float h2 = a2 * s * s + b2 * c * c;
    const float h = sqrtf(h2);
    const float core = 3.0f * spread * s * c; /* s, c >= 0 on the quarter */
    out->rho = fmaxf(out->rho, core * a2 * b2 / (h2 * h2 * h));
    out->logRho = fmaxf(out->logRho, core / h2);
    out->kappa = fmaxf(out->kappa, core * h / (a2 * b2));
  }
  out->rho *= RHO_SLOPE_MARGIN;
  out->logRho *= RHO_SLOPE_MARGIN;
  out->kappa *= RHO_SLOPE_MARGIN;
}

int32_t pbLawLimits(const pbLawConfig_t* config, pbLawLimits_t* out) {
  if (config == 0 || out == 0) {
    return PB_ERR_NULL;
  }
  memset(out, 0, sizeof(*out));
  const int32_t status = pbCurveCheck(&config->curve);
  if (status != PB_OK) {
    return status;
  }
  if (!positiveFinite(config->delta)) {
    return PB_ERR_DELTA;
  }
  if (!positiveFinite(config->speed)) {
    return PB_ERR_SPEED;
  }
  curveSlopes_t slopes;
  curveSlopes(&config->curve, &slopes);
  const float big = fmaxf(config->curve.a, config->curve.b);
  const float small = fminf(config->curve.a, config->curve.b);
  const float kappaMax = big / (small * small);
  const float kappaMin = small / (big * big);
  /* Ellipse: what a hold at the keep-e rate leaves, per (v T)^2 (1/m). */
  const float sampling = (kappaMax - kappaMin) / 6.0f + slopes.kappa / 8.0f;
  const float v = config->speed;
  const float allowed = PB_SAMPLING_MARGIN_MAX * config->delta;
  out->rateMinHz = (sampling > 0.0f) ? v * sqrtf(sampling / allowed) : 0.0f;
  const float period = (config->rateHz > 0.0f) ? 1.0f / config->rateHz : 0.0f;
  out->margin = (v * period) * (v * period) * sampling;
  /* Latency: how far the heading can lag, times how fast the curvature's log changes. */
  out->latencyDrift = v * PB_LATENCY_MAX_S * logf(kappaMax / kappaMin);

  const float logRatio = logf(kappaMax / kappaMin);
  out->speedMax = PB_SPEED_MAX;
  if (logRatio > 0.0f) {
    out->speedMax = fminf(PB_SPEED_MAX, PB_LATENCY_DRIFT_MAX * config->delta /
                                            (PB_LATENCY_MAX_S * logRatio));
  }
  out->logRhoSlope = slopes.logRho;
  out->rhoSlope = slopes.rho;
  return PB_OK;
}

void pbLawMemoryReset(pbLawMemory_t* memory) {
  if (memory != 0) {
    memset(memory, 0, sizeof(*memory));
  }
}

float pbLawMemoryNewest(const pbLawMemory_t* memory) {
  return (memory != 0 && memory->count > 0) ? memory->u[memory->newest] : 0.0f;
}

/* The ring's bookkeeping; the turn rates themselves are checked where the
 * step reads them (latencyWindow: the newest PB_LATENCY_MAX_S of them, the
 * only ones it uses). */
static bool memoryValid(const pbLawMemory_t* memory) {
  return memory->count >= 0 && memory->count <= PB_LAW_HISTORY && memory->newest >= 0 &&
         memory->newest < PB_LAW_HISTORY;
}

static void memoryPush(pbLawMemory_t* memory, float u) {
  memory->newest = (memory->newest + 1 < PB_LAW_HISTORY) ? memory->newest + 1 : 0;
  memory->u[memory->newest] = u;
  if (memory->count < PB_LAW_HISTORY) {
    memory->count++;
  }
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
  /* Upper limits too: an absurd gain overflows float (Kc = K = 3e38 once
   * gave a NaN turn rate), an absurd speed is not a Crazyflie's. */
  if (!inRange(config->delta, DELTA_MIN, PB_DELTA_MAX)) {
    return PB_ERR_DELTA;
  }
  if (!positiveFinite(config->kc) || config->kc > PB_KC_MAX_PER_DELTA * config->delta) {
    return PB_ERR_KC;
  }
  if (!inRange(config->k, -PB_K_MAX, PB_K_MAX)) {
    return PB_ERR_K;
  }
  if (!positiveFinite(config->speed) || config->speed > PB_SPEED_MAX) {
    return PB_ERR_SPEED;
  }
  /* Below v kappa_max the agent cannot follow the curve's tightest bend and
   * the barrier guarantee is lost (docs/FORMULAS.md, saturation); the guard's
   * keep-e turn rate v kappa must also be available. */
  if (!pbIsFinite(config->uMax) || config->uMax < config->speed * law->curve.kappaMax ||
      config->uMax > U_MAX_LIMIT) {
    return PB_ERR_U_MAX;
  }
  if (!inRange(config->rateHz, PB_RATE_MIN_HZ, PB_RATE_MAX_HZ)) {
    return PB_ERR_RATE;
  }
  /* The ellipse's two assumptions of the tube guard (docs/FORMULAS.md). */
  pbLawLimits_t limits;
  (void)pbLawLimits(config, &limits);
  if (config->rateHz < limits.rateMinHz) {
    return PB_ERR_RATE_LOW;
  }
  if (limits.latencyDrift > PB_LATENCY_DRIFT_MAX * config->delta) {
    return PB_ERR_SPEED_LATENCY;
  }
  if (config->nAgents < 1 || config->nAgents > PB_MAX_AGENTS) {
    return PB_ERR_N_AGENTS;
  }
  if (config->harmonics != PB_HARMONICS_SPLAY &&
      (config->harmonics < 0 || config->harmonics > PB_MAX_HARMONICS)) {
    return PB_ERR_HARMONICS;
  }
  if (!positiveFinite(config->peerTimeoutS) || config->peerTimeoutS > PEER_TIMEOUT_MAX_S) {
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
  law->rhoMin = 1.0f / law->curve.kappaMax;
  law->rhoMax = 1.0f / law->curve.kappaMin;
  law->guardLevel = PB_GUARD_LEVEL * config->delta;
  /* PB_LATENCY_MAX_S as whole control periods plus a tail (s). The rounding
   * guard keeps an exact multiple from adding a zero-length tail. */
  law->windowPeriods = (int32_t)(PB_LATENCY_MAX_S * config->rateHz * (1.0f + 1e-6f));
  law->windowTail = PB_LATENCY_MAX_S - (float)law->windowPeriods * law->period;
  if (law->windowTail < 1e-6f * law->period) {
    law->windowTail = 0.0f;
  }
  law->rhoSlopeMax = limits.rhoSlope;
  law->logRhoSlopeMax = limits.logRhoSlope;
  law->samplingMargin = limits.margin;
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
    if (!(w >= 0.0f)) {
      return w; /* NaN in, NaN out: no table index from NaN */
    }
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

/* sin(h) / h, by its series while |h| < 0.1 rad (error < 3e-10). */
static inline float sinc(float half) {
  if (fabsf(half) < 0.1f) {
    const float h2 = half * half;
    return 1.0f - h2 * (1.0f / 6.0f) * (1.0f - h2 * (1.0f / 20.0f));
  }
  float sh, ch;
  pbSinCos(half, &sh, &ch);
  return sh / half;
}


/* What the guard knows at a step, in the curve's local frame (CCW). */
typedef struct {
  float x, y, theta;  /* m, m, rad: the measured pose */
  float cosT, sinT;   /* its heading's unit vector */
  float cx, cy;       /* m, contact point of theta */
  float ex, ey, e;    /* m, e and |e| at the measured pose */
  float rho;          /* m, 1 / kappa(theta) */
  float moved;        /* m, bound on how far e has moved since the pose was measured */
  float turned;       /* rad, bound on how far the heading has turned since */
} guardState_t;

/* The unit vector (c, s) turned by angle: by the series while |angle| < 0.1
 * rad (error < 2e-9), which is every hold at the usual rates; else exactly. */
static void turnBy(float theta, float c, float s, float angle, float* c1, float* s1) {
  if (fabsf(angle) < 0.1f) {
    const float a2 = angle * angle;
    const float ca = 1.0f - a2 * (0.5f - a2 * (1.0f / 24.0f));
    const float sa = angle * (1.0f - a2 * ((1.0f / 6.0f) - a2 * (1.0f / 120.0f)));
    *c1 = c * ca - s * sa;
    *s1 = s * ca + c * sa;
    return;
  }
  pbSinCos(theta + angle, s1, c1);
}

/* Bound on |de/dt| = |u rho(theta') - v| for headings theta' within `spread`
 * rad of the one whose radius of curvature is rho (u local, m/s):
 * |u rho' - v| <= |u rho - v| + |u| rho'_max spread. */
static float speedOfE(const pbLaw_t* law, float u, float rho, float spread) {
  return fabsf(u * rho - law->config.speed) + fabsf(u) * law->rhoSlopeMax * spread;
}

/* How far the agent can have moved since its pose was measured: the pose is
 * up to PB_LATENCY_MAX_S old, and over that time it flew the turn rates in
 * memory (newest first, one period each; before them it was at rest). The
 * heading turned by at most the integral of |u| ("turned"), so rho stayed
 * within rho'_max turned of its measured value, and e moved at most the
 * integral of |u rho - v| + |u| rho'_max turned ("moved").
 * @return false if a turn rate it reads is not finite. */
static bool latencyWindow(const pbLaw_t* law, const pbLawMemory_t* memory, guardState_t* st) {
  const float dir = (float)law->curve.params.direction;
  const float v = law->config.speed;
  const float rho = st->rho;
  /* Whole periods first, then the part of one more period the window reaches. */
  const int32_t whole = (memory->count < law->windowPeriods) ? memory->count : law->windowPeriods;
  float turned = 0.0f;
  float moved = 0.0f;
  int32_t index = memory->newest;
  for (int32_t j = 0; j < whole; j++) {
    const float u = dir * memory->u[index];
    /* Written so that NaN fails. */
    if (!(fabsf(u) < POSE_LIMIT)) {
      return false;
    }
    turned += fabsf(u);
    moved += fabsf(u * rho - v);
    index = (index > 0) ? index - 1 : PB_LAW_HISTORY - 1;
  }
  turned *= law->period;
  moved *= law->period;
  if (memory->count > whole && law->windowTail > 0.0f) {
    const float u = dir * memory->u[index];
    if (!(fabsf(u) < POSE_LIMIT)) {
      return false;
    }
    turned += law->windowTail * fabsf(u);
    moved += law->windowTail * fabsf(u * rho - v);
  }
  st->moved = moved + law->rhoSlopeMax * turned * turned;
  st->turned = turned;
  return true;
}

/* Largest of (1 - s) p + s q + s (1 - s) A over s in [0, 1]: a bound on |e|
 * along a hold that starts at |e| <= p, ends at |e| <= q and bends away from
 * its chord by at most s (1 - s) A (A = T^2 max|e''| / 2). */
static float holdPeak(float p, float q, float a) {
  const float m = q - p + a;
  if (m <= 0.0f) {
    return p;
  }
  if (m <= 2.0f * a) {
    return p + m * m / (4.0f * a);
  }
  return q;
}

/* True if holding the local turn rate u for one period keeps |e| at most
 * max(|e| at the sample instant, guard level) over the whole hold, for every
 * pose consistent with the measurement (moved, turned). The hold is
 * predicted on the exact arc, with the contact point evaluated exactly at
 * its end; docs/FORMULAS.md derives each bound. */
static bool holdAdmissible(const pbLaw_t* law, const guardState_t* st, float u) {
  const pbCurve_t* curve = &law->curve;
  const float v = law->config.speed;
  const float period = law->period;
  const float phi = u * period;
  const float half = 0.5f * phi;
  float sm, cm, s1, c1;
  turnBy(st->theta, st->cosT, st->sinT, half, &cm, &sm);
  turnBy(st->theta, st->cosT, st->sinT, phi, &c1, &s1);
  const float chord = v * period * sinc(half);
  pbCurveShape_t end;
  pbCurveShapeAt(curve, s1, c1, &end);
  /* e moves by dx, dy over the hold. */
  const float dx = chord * cm - (end.contactX - st->cx);
  const float dy = chord * sm - (end.contactY - st->cy);
  const float ex1 = st->ex + dx;
  const float ey1 = st->ey + dy;
  const float q = sqrtf(ex1 * ex1 + ey1 * ey1);
  const float shift = sqrtf(dx * dx + dy * dy);
  /* |de/dt| over the headings the hold can sweep, measurement uncertainty included. */
  const float w = speedOfE(law, u, st->rho, fabsf(phi) + st->turned);
  const float au = fabsf(u);
  const float bend = 0.5f * period * period * (u * u * law->rhoSlopeMax + au * w);
  /* The hold's displacement moves by at most this per radian of heading error. */
  const float headingError = st->turned * period * (au * law->rhoSlopeMax + w);
  /* Relative: |e| at the end below its true start by the bend, so that the
   * whole hold stays below the start. */
  const float away = st->e - st->moved - shift;
  if (away > GUARD_RELATIVE_MIN * law->config.delta) {
    const float margin = bend + headingError + 2.0f * st->moved * shift / away;
    if (q - st->e + margin <= 0.0f) {
      return true;
    }
  }
  /* Absolute: the whole hold below the guard level. */
  const float p0 = st->e + st->moved;
  const float q0 = q + st->moved + headingError;
  return p0 <= law->guardLevel && holdPeak(p0, q0, bend) <= law->guardLevel;
}

/* The local turn rate that keeps e where it is: zeta = 0 at the middle of
 * the hold, u = v kappa(theta + u T / 2) (two fixed-point steps; on a
 * circle exactly v / r, which leaves e unchanged whatever the pose). On an
 * ellipse the measured heading may lag the true one by up to `turned`, which
 * makes the true zeta of that rate as large as r = rho' turned / rho; the
 * rate is moved towards the inside by zeta = r / (1 - r), so that whatever
 * the lag, e does not move outward along the heading. */
static float keepTurnRate(const pbLaw_t* law, const guardState_t* st) {
  const float v = law->config.speed;
  const pbCurve_t* curve = &law->curve;
  if (curve->params.kind == PB_CURVE_CIRCLE) {
    return v / curve->params.a;
  }
  float kappa = 1.0f / st->rho;
  for (int32_t i = 0; i < 2; i++) {
    float cm, sm;
    turnBy(st->theta, st->cosT, st->sinT, 0.5f * v * kappa * law->period, &cm, &sm);
    pbCurveShape_t mid;
    pbCurveShapeAt(curve, sm, cm, &mid);
    kappa = mid.kappa;
  }
  /* |ln rho(true) - ln rho(measured)| <= x, so the true zeta is within
   * e^x - 1 <= x / (1 - x); twice that moves e inward by a margin. */
  float x = law->logRhoSlopeMax * st->turned;
  x = (x < KEEP_LAG_MAX) ? x : KEEP_LAG_MAX;
  const float bias = 2.0f * x / (1.0f - x);
  const float outward = st->ex * st->cosT + st->ey * st->sinT; /* <e, e^{i theta}> */
  return v * kappa * ((outward >= 0.0f) ? 1.0f + bias : 1.0f - bias);
}

/* The tube guard: the law's turn rate uLaw (local) if its hold is
 * admissible, else the admissible rate closest to it found by bisection
 * between the keep-e rate and uLaw. */
static float guardTurnRate(const pbLaw_t* law, const guardState_t* st, float uLaw,
                           int32_t* guarded) {
  *guarded = 0;
  /* Far from the edge nothing can reach the guard level within one hold. */
  const float reach = speedOfE(law, uLaw, st->rho, fabsf(uLaw) * law->period + st->turned);
  if (st->e + st->moved + law->period * reach <= law->guardLevel) {
    return uLaw;
  }
  if (holdAdmissible(law, st, uLaw)) {
    return uLaw;
  }
  *guarded = 1;
  const float keep = keepTurnRate(law, st);
  float admitted = 0.0f;
  float refused = 1.0f;
  for (int32_t i = 0; i < GUARD_BISECTIONS; i++) {
    const float mid = 0.5f * (admitted + refused);
    if (holdAdmissible(law, st, keep + mid * (uLaw - keep))) {
      admitted = mid;
    } else {
      refused = mid;
    }
  }
  return keep + admitted * (uLaw - keep);
}

int32_t pbLawStep(const pbLaw_t* law, pbLawMemory_t* memory, const pbPose_t* pose,
                  const pbPeer_t* peers, int32_t nPeers, pbLawOutput_t* out) {
  return pbLawStepWith(law, pbCurveEvalLocal, memory, pose, peers, nPeers, out);
}

/* A refused step: zero output (every field, so no stale u survives). */
static int32_t refuse(pbLawOutput_t* out, int32_t status) {
  memset(out, 0, sizeof(*out));
  return status;
}

int32_t pbLawStepWith(const pbLaw_t* law, pbCurveEvalFn_t evalLocal, pbLawMemory_t* memory,
                      const pbPose_t* pose, const pbPeer_t* peers, int32_t nPeers,
                      pbLawOutput_t* out) {
  if (out == 0) {
    return PB_ERR_NULL;
  }
  if (law == 0 || pose == 0 || evalLocal == 0 || memory == 0) {
    return refuse(out, PB_ERR_NULL);
  }
  if (!law->configured) {
    return refuse(out, PB_ERR_NOT_CONFIGURED);
  }
  if (!poseValid(pose)) {
    return refuse(out, PB_ERR_POSE);
  }
  if (!memoryValid(memory)) {
    return refuse(out, PB_ERR_MEMORY);
  }
  if (nPeers < 0 || nPeers > PB_MAX_AGENTS || (nPeers > 0 && peers == 0)) {
    return refuse(out, PB_ERR_PEER_COUNT);
  }
  const pbLawConfig_t* cfg = &law->config;
  const pbCurve_t* curve = &law->curve;
  const float dir = (float)curve->params.direction;

  /* Measured pose: what the beacon reports and the tube test sees. */
  guardState_t st;
  pbCurveToLocal(curve, pose->x, pose->y, pose->theta, &st.x, &st.y, &st.theta);
  pbCurveLocal_t geo;
  evalLocal(curve, st.theta, &geo);
  st.cx = geo.contactX;
  st.cy = geo.contactY;
  st.cosT = geo.cosTheta;
  st.sinT = geo.sinTheta;
  st.ex = st.x - st.cx;
  st.ey = st.y - st.cy;
  st.e = sqrtf(st.ex * st.ex + st.ey * st.ey);
  st.rho = 1.0f / geo.kappa;
  if (!latencyWindow(law, memory, &st)) {
    return refuse(out, PB_ERR_MEMORY);
  }
  /* Checked by latencyWindow: the newest entry is its first piece. */
  const float uApplied = (memory->count > 0) ? memory->u[memory->newest] : 0.0f;
  out->phase = geo.phase;
  out->eNorm = st.e;
  pbCurveFromLocal(curve, geo.contactX, geo.contactY, &out->contactX, &out->contactY);

  /* Sampled-data correction: move along the arc being flown to the middle
   * of the coming hold interval (in the local frame the turn rate's sign
   * flips with the mirror). */
  float xl = st.x;
  float yl = st.y;
  float thetal = st.theta;
  float ex = st.ex;
  float ey = st.ey;
  float lead = 0.0f;
  if (cfg->sampledCorrection) {
    lead = 0.5f * law->period;
    const float turn = dir * uApplied * lead;
    const float half = 0.5f * turn;
    float sm, cm;
    pbSinCos(thetal + half, &sm, &cm);
    const float chord = cfg->speed * lead * sinc(half);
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

  float u = dir * cfg->speed * geo.kappa * (1.0f + out->zeta);
  out->saturated = 0;
  if (u > cfg->uMax) {
    u = cfg->uMax;
    out->saturated = 1;
  } else if (u < -cfg->uMax) {
    u = -cfg->uMax;
    out->saturated = 1;
  }
  out->uLaw = u;

  /* Tube guard, in the local frame. */
  int32_t guarded = 0;
  float uLocal = guardTurnRate(law, &st, dir * u, &guarded);
  /* The keep-e rate v kappa is within u_max up to float rounding at the tightest bend. */
  if (uLocal > cfg->uMax) {
    uLocal = cfg->uMax;
  } else if (uLocal < -cfg->uMax) {
    uLocal = -cfg->uMax;
  }
  out->guarded = guarded;
  out->u = dir * uLocal;

  /* Bounded inputs keep every value finite; this is the last line of defence
   * (comparisons written so that NaN fails them). */
  if (!(fabsf(out->u) <= cfg->uMax && out->phase >= 0.0f && out->phase <= PB_TWO_PI &&
        fabsf(out->zeta) < ZETA_LIMIT)) {
    return refuse(out, PB_ERR_NON_FINITE);
  }
  memoryPush(memory, out->u);
  return PB_OK;
}
