/**
 * @file host_positioning.c
 * Host model of Lighthouse and Loco positioning (host_positioning.h).
 *
 * Figures and where they come from (crazyflie-firmware 2026.08 unless noted;
 * docs/POSITIONING.md states them for users):
 *  - Estimator: a 6-state position/velocity covariance P, propagated every
 *    1 ms with the Kalman filter's process noise as it adds it each 1 ms loop
 *    (kalman_core.c addProcessNoiseDt, procNoiseAcc_xy = 0.5, procNoiseAcc_z
 *    = 1.0: (acc dt)^2 on the velocity variance per step), clamped as
 *    kalmanCoreScalarUpdate clamps it (MAX_COVARIANCE 100, MIN_COVARIANCE
 *    1e-6 on the diagonal). A reset (kalman.resetEstimation) starts from
 *    stdDevInitialPosition_xy = 100 m, _z = 1 m, velocity 0.01 m/s. The
 *    estimate error is drawn from the same process (velocity random walk)
 *    and corrected by each measurement with the Kalman gain: the model's
 *    error is consistent with the kalman.varX/Y/Z it logs. Not modelled: the
 *    attitude states, so the real filter's variance grows faster without
 *    measurements (this is a lower bound).
 *  - Lighthouse V2 (lighthouse.systemType 2): each base station's rotor turns
 *    once per CYCLE_PERIODS[channel] / 24 MHz (pulse_processor_v2.c:
 *    19.98, 19.94, 19.85, 19.77 ms for channels 1-4), one result per turn
 *    (usePulseResult, second sweep); results go to the estimator only for a
 *    base station with calibration and geometry, thinned to at most
 *    lighthouse.lh2maxRate = 50 per second by lighthouse_throttle.c's rule.
 *    Method 1 (sweeps, default): modelled as a position fix with a standard
 *    deviation of lighthouse.sweepStd2 (0.001 rad) times the distance to the
 *    base station per axis; method 0 (crossing beams): one fix per turn of
 *    the first base station while two are received, 0.01 m
 *    (lighthouse_position_est.c). Without stored calibration a base station's
 *    calibration is decoded from the light after LH_OOTX_DECODE_MS.
 *    bsReceive / bsActive / status are swapped in every 200 ms
 *    (SYSTEM_STATUS_UPDATE_INTERVAL), as lighthouse_core.c does.
 *  - Loco TDoA 2: eight 2 ms slots per 16 ms frame, anchor n sends in slot n
 *    (lps-node-firmware uwb_tdoa_anchor2.c); each packet received after its
 *    predecessor's gives one TDoA measurement of tdoa2.stddev = 0.15 m
 *    (TDOA_ENGINE_MEASUREMENT_NOISE_STD), so 500 per second with 8 anchors.
 *    TDoA 3: each anchor sends every 17..22 ms at random (uwb_tdoa_anchor3.c
 *    randomizeDelayToNextTx), each packet a TDoA against the youngest other
 *    anchor heard, tdoa3.stddev = 0.15 m. tdoaEngine.stEst is the rate of
 *    TDoA data to the estimator over 500 ms (tdoaStats.c STATS_INTERVAL).
 *    ranging.state stays 0 in both, as in the firmware (lpsTdoa2Tag.c never
 *    sets its anchorStatusTimeout; lpsTdoa3Tag.c never writes the state).
 *  - Loco TWR: anchors ranged in turn, one ranging every LOCO_TWR_RANGING_MS
 *    (assumed: four UWB frames, not measured), each a distance of stdDev
 *    0.25 m (lpsTwrTag.c); ranging.state keeps an anchor's bit until
 *    rangingFailedThreshold = 6 consecutive failures.
 * Measurements are applied as the estimator's scalar updates (position axes,
 * distances, distance differences) to P and to the estimate error.
 */
#define _GNU_SOURCE
#include "host_positioning.h"

#include <math.h>
#include <string.h>

#include "log.h"
#include "param.h"

#define N_STATE 6
#define MAX_COVARIANCE 100.0
#define MIN_COVARIANCE 1e-6
#define PROC_NOISE_ACC_XY 0.5
#define PROC_NOISE_ACC_Z 1.0
#define STD_INITIAL_POSITION_XY 100.0
#define STD_INITIAL_POSITION_Z 1.0
#define STD_INITIAL_VELOCITY 0.01
/* A placed (converged) drone: the covariance a long-running estimator settles at. */
#define STD_PLACED_POSITION 1e-3
#define STD_PLACED_VELOCITY 1e-3
#define LH_STATUS_INTERVAL_MS 200u
#define LH_STATUS_NOT_RECEIVING 0
#define LH_STATUS_MISSING_DATA 1
#define LH_STATUS_TO_ESTIMATOR 2
#define LH_THROTTLE_INTERVAL_MS 100u
#define LH_CROSSING_BEAM_STD 0.01
#define LH_OOTX_DECODE_MS 6000u
#define LOCO_TDOA2_SLOT_MS 2u
#define LOCO_TDOA3_DELAY_MIN_MS 17u
#define LOCO_TDOA3_DELAY_SPAN_MS 6u
#define LOCO_TWR_RANGING_MS 3u
#define LOCO_TWR_STD 0.25
#define LOCO_TWR_FAILED_THRESHOLD 6
#define LOCO_STATS_INTERVAL_MS 500u
#define LOCO_MODE_TWR 1
#define LOCO_MODE_TDOA2 2
#define LOCO_MODE_TDOA3 3

/* LH2 rotor periods in microseconds, channels 1-4 (CYCLE_PERIODS / 24 MHz). */
static const double lhPeriodUs[PB_HOST_LH_MAX_BS] = {
    959000.0 / 2.0 / 24.0, 957000.0 / 2.0 / 24.0, 953000.0 / 2.0 / 24.0, 949000.0 / 2.0 / 24.0};

typedef struct {
  double p[3];
  bool configured, geometry, calibration, blocked;
  double nextUs;        /* next rotor turn, us since the model started */
  uint32_t seenSinceMs; /* visible (received) since this tick, for the OOTX decode */
  bool seen;
} baseStation_t;

typedef struct {
  double p[3];
  bool present, blocked;
  uint32_t nextTxMs;    /* TDoA 3: next transmission */
  bool heard;           /* TDoA 3: a packet of this anchor was received */
  uint32_t heardMs;
  int failed;           /* TWR: consecutive failures */
} anchor_t;

static int32_t deck = PB_HOST_POS_NONE;
static uint64_t rng = 0x9E3779B97F4A7C15ull;
static double P[N_STATE][N_STATE];
static double err[N_STATE];        /* estimate minus truth: x y z (m), vx vy vz (m/s) */
static double reception = 1.0;
static baseStation_t bs[PB_HOST_LH_MAX_BS];
static anchor_t anchors[PB_HOST_LOCO_MAX_ANCHORS];
static int32_t anchorMode = LOCO_MODE_TDOA2;
static uint32_t nowMs;
static bool started;
static double stats[PB_HOST_POS_STATS];
/* Lighthouse working sets (Ws) and the maps swapped in every 200 ms. */
static uint16_t lhReceiveWs, lhActiveWs;
static uint8_t lhStatusWs;
static uint32_t lhNextStatusMs;
static uint32_t lhThrottleCount, lhThrottleSinceMs, lhThrottleNextMs;
static double lhDiscard;
/* Loco: last anchor heard in TDoA 2 (-1: none), TWR turn, counters. */
static int32_t tdoa2Previous = -1;
static uint32_t twrNextMs;
static int32_t twrAnchor;
static uint32_t tdoaCount, tdoaSinceMs;

/* --- the firmware's params and logs ------------------------------------------------------ */
static uint8_t bcLighthouse4, bcLoco;
static uint8_t lhMethod = 1, lhSystemType = 2, lhFwdToEstimator = 1, lhCalibReset;
static uint16_t lhMaxRate = 50;
static float lhSweepStd = 0.0004f, lhSweepStd2 = 0.001f;
static uint8_t locoRequestedMode, locoFwdToEstimator = 1;
static float tdoa2Std = 0.15f, tdoa3Std = 0.15f;
static float kalmanVar[3];
static uint16_t lhAvailable = 0x0F, lhReceive, lhActive, lhCalUd, lhCalCon, lhGeoVal, lhCalVal;
static uint8_t lhStatus;
static uint16_t rangingState;
static uint8_t locoMode;
static float tdoaToEstimatorRate;

/* --- noise ------------------------------------------------------------------------------- */
static uint64_t nextRandom(void) {
  /* splitmix64: deterministic per drone (seeded by pbHostPosSetSystem). */
  uint64_t z = (rng += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static double uniform(void) {
  return ((double)(nextRandom() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

static double gaussian(void) {
  return sqrt(-2.0 * log(uniform())) * cos(2.0 * M_PI * uniform());
}

static bool received(void) {
  return reception >= 1.0 || uniform() < reception;
}

/* --- the estimator's covariance ---------------------------------------------------------- */
static void clampCovariance(void) {
  for (int i = 0; i < N_STATE; i++) {
    for (int j = i; j < N_STATE; j++) {
      double p = 0.5 * (P[i][j] + P[j][i]);
      if (isnan(p) || p > MAX_COVARIANCE) {
        p = MAX_COVARIANCE;
      } else if (i == j && p < MIN_COVARIANCE) {
        p = MIN_COVARIANCE;
      }
      P[i][j] = P[j][i] = p;
    }
  }
}

static void setDiagonal(double position, double positionZ, double velocity) {
  memset(P, 0, sizeof(P));
  P[0][0] = P[1][1] = position * position;
  P[2][2] = positionZ * positionZ;
  P[3][3] = P[4][4] = P[5][5] = velocity * velocity;
}

/* One millisecond of prediction: x += v dt, plus the process noise on v (and its draw). */
static void predict(double dt) {
  for (int a = 0; a < 3; a++) {
    const int p = a, v = a + 3;
    /* P = F P F^T with F = [[1, dt], [0, 1]] per axis, cross terms of the other axes too. */
    for (int j = 0; j < N_STATE; j++) {
      P[p][j] += dt * P[v][j];
    }
    for (int i = 0; i < N_STATE; i++) {
      P[i][p] += dt * P[i][v];
    }
    const double acc = (a < 2 ? PROC_NOISE_ACC_XY : PROC_NOISE_ACC_Z) * dt;
    P[v][v] += acc * acc;
    P[p][p] += (acc * dt) * (acc * dt);
    err[v] += acc * gaussian();
    err[p] += err[v] * dt;
  }
  clampCovariance();
}

/* Scalar update: innovation y (measured minus predicted), H over the position states, noise R. */
static void scalarUpdate(const double h[3], double y, double stdDev) {
  double ph[N_STATE];
  double hph = 0.0;
  for (int i = 0; i < N_STATE; i++) {
    ph[i] = P[i][0] * h[0] + P[i][1] * h[1] + P[i][2] * h[2];
  }
  for (int k = 0; k < 3; k++) {
    hph += h[k] * ph[k];
  }
  const double s = hph + stdDev * stdDev;
  if (!(s > 0.0) || !isfinite(y)) {
    return;
  }
  for (int i = 0; i < N_STATE; i++) {
    err[i] += ph[i] / s * y;
  }
  for (int i = 0; i < N_STATE; i++) {
    for (int j = 0; j < N_STATE; j++) {
      P[i][j] -= ph[i] * ph[j] / s;
    }
  }
  clampCovariance();
  stats[PB_HOST_POS_STAT_MEASUREMENTS] += 1.0;
}

/* A position fix of noise stdDev per axis: three scalar updates. */
static void positionFix(double stdDev) {
  for (int a = 0; a < 3; a++) {
    const double h[3] = {a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0};
    /* measured = truth + noise, predicted = truth + err: y = noise - err. */
    scalarUpdate(h, stdDev * gaussian() - err[a], stdDev);
  }
}

static double distance(const double a[3], const double b[3]) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
              (a[2] - b[2]) * (a[2] - b[2]));
}

/* Distance to anchor a (TWR), or distance difference anchor a minus anchor b (TDoA). */
static void rangeUpdate(const double truth[3], int32_t a, int32_t b, double stdDev) {
  double est[3];
  for (int k = 0; k < 3; k++) {
    est[k] = truth[k] + err[k];
  }
  const double da = distance(est, anchors[a].p);
  if (!(da > 1e-3)) {
    return;
  }
  double h[3];
  double measured = distance(truth, anchors[a].p);
  double predicted = da;
  for (int k = 0; k < 3; k++) {
    h[k] = (est[k] - anchors[a].p[k]) / da;
  }
  if (b >= 0) {
    const double db = distance(est, anchors[b].p);
    if (!(db > 1e-3)) {
      return;
    }
    measured -= distance(truth, anchors[b].p);
    predicted -= db;
    for (int k = 0; k < 3; k++) {
      h[k] -= (est[k] - anchors[b].p[k]) / db;
    }
  }
  scalarUpdate(h, measured + stdDev * gaussian() - predicted, stdDev);
}

/* --- Lighthouse ------------------------------------------------------------------------- */
static bool lhThrottle(void) {
  /* lighthouse_throttle.c: re-evaluated every 100 ms from the rate of samples offered. */
  lhThrottleCount++;
  if (nowMs > lhThrottleNextMs) {
    const double spanMs = (double)(nowMs - lhThrottleSinceMs);
    const double rate = spanMs > 0.0 ? 1000.0 * lhThrottleCount / spanMs : 0.0;
    lhDiscard = rate < (double)lhMaxRate ? 0.0 : 1.0 - (double)lhMaxRate / rate;
    lhThrottleSinceMs = nowMs;
    lhThrottleCount = 0;
    lhThrottleNextMs = nowMs + LH_THROTTLE_INTERVAL_MS;
  }
  return uniform() >= lhDiscard;
}

static void lighthouseTick(const double truth[3]) {
  const double nowUs = (double)nowMs * 1000.0;
  int received2 = 0;
  for (int i = 0; i < PB_HOST_LH_MAX_BS; i++) {
    received2 += bs[i].configured && !bs[i].blocked ? 1 : 0;
  }
  for (int i = 0; i < PB_HOST_LH_MAX_BS; i++) {
    baseStation_t* b = &bs[i];
    const bool visible = b->configured && !b->blocked;
    if (!visible) {
      b->seen = false;
      continue;
    }
    if (!b->seen) {
      b->seen = true;
      b->seenSinceMs = nowMs;
    }
    if (!b->calibration && nowMs - b->seenSinceMs >= LH_OOTX_DECODE_MS) {
      b->calibration = true; /* decoded over the air (OOTX) */
      lhCalCon |= (uint16_t)(1u << i);
    }
    if (nowUs < b->nextUs) {
      continue;
    }
    b->nextUs += lhPeriodUs[i];
    if (b->nextUs < nowUs) {
      b->nextUs = nowUs + lhPeriodUs[i];
    }
    if (!received()) {
      continue;
    }
    lhReceiveWs |= (uint16_t)(1u << i);
    if (b->calibration) {
      /* Angles are only sent on with calibration; to the estimator only with geometry too. */
      if (b->geometry) {
        lhActiveWs |= (uint16_t)(1u << i);
        if (lhThrottle()) {
          if (lhFwdToEstimator) {
            if (lhMethod == 0) {
              if (received2 >= 2 && i == 0) {
                positionFix(LH_CROSSING_BEAM_STD);
              }
            } else {
              positionFix((double)lhSweepStd2 * distance(truth, b->p));
            }
          }
        } else {
          stats[PB_HOST_POS_STAT_THROTTLED] += 1.0;
        }
      }
    }
    /* usePulseResult: every result received sets the status, data to the estimator or not. */
    lhStatusWs = lhActiveWs != 0 ? LH_STATUS_TO_ESTIMATOR : LH_STATUS_MISSING_DATA;
  }
  if (nowMs > lhNextStatusMs) {
    lhReceive = lhReceiveWs;
    lhActive = lhActiveWs;
    lhStatus = lhStatusWs;
    lhReceiveWs = lhActiveWs = 0;
    lhStatusWs = LH_STATUS_NOT_RECEIVING;
    if (lhCalibReset) {
      lhCalibReset = 0;
      lhCalUd = 0;
    }
    lhNextStatusMs = nowMs + LH_STATUS_INTERVAL_MS;
  }
  lhGeoVal = lhCalVal = 0;
  for (int i = 0; i < PB_HOST_LH_MAX_BS; i++) {
    lhGeoVal |= (uint16_t)(bs[i].configured && bs[i].geometry ? 1u << i : 0u);
    lhCalVal |= (uint16_t)(bs[i].configured && bs[i].calibration ? 1u << i : 0u);
  }
}

/* --- Loco ------------------------------------------------------------------------------- */
static bool anchorHeard(int32_t i) {
  return anchors[i].present && !anchors[i].blocked && received();
}

static void tdoaMeasurement(const double truth[3], int32_t a, int32_t b, double stdDev) {
  tdoaCount++;
  if (locoFwdToEstimator) {
    rangeUpdate(truth, a, b, stdDev);
  }
}

static void locoTick(const double truth[3]) {
  locoMode = (uint8_t)(locoRequestedMode != 0 ? locoRequestedMode : (uint8_t)anchorMode);
  const bool modeMatches = locoMode == (uint8_t)anchorMode;
  if (locoMode == LOCO_MODE_TDOA2) {
    rangingState = 0; /* never set in TDoA 2 on 2026.08 (lpsTdoa2Tag.c) */
    if (modeMatches && nowMs % LOCO_TDOA2_SLOT_MS == 0) {
      const int32_t slot = (int32_t)((nowMs / LOCO_TDOA2_SLOT_MS) % PB_HOST_LOCO_MAX_ANCHORS);
      if (anchorHeard(slot)) {
        const int32_t previous = (slot + PB_HOST_LOCO_MAX_ANCHORS - 1) % PB_HOST_LOCO_MAX_ANCHORS;
        if (tdoa2Previous == previous) {
          tdoaMeasurement(truth, slot, previous, (double)tdoa2Std);
        }
        tdoa2Previous = slot;
      } else if (tdoa2Previous == (slot + PB_HOST_LOCO_MAX_ANCHORS - 1) % PB_HOST_LOCO_MAX_ANCHORS) {
        tdoa2Previous = -1;
      }
    }
  } else if (locoMode == LOCO_MODE_TDOA3) {
    rangingState = 0;
    for (int32_t i = 0; modeMatches && i < PB_HOST_LOCO_MAX_ANCHORS; i++) {
      anchor_t* a = &anchors[i];
      if (!a->present || (int32_t)(nowMs - a->nextTxMs) < 0) {
        continue;
      }
      a->nextTxMs = nowMs + LOCO_TDOA3_DELAY_MIN_MS +
                    (uint32_t)(nextRandom() % LOCO_TDOA3_DELAY_SPAN_MS);
      if (!anchorHeard(i)) {
        continue;
      }
      /* Against the youngest other anchor heard in the last 30 ms. */
      int32_t other = -1;
      for (int32_t j = 0; j < PB_HOST_LOCO_MAX_ANCHORS; j++) {
        if (j != i && anchors[j].heard && nowMs - anchors[j].heardMs <= 30u &&
            (other < 0 || anchors[j].heardMs > anchors[other].heardMs)) {
          other = j;
        }
      }
      if (other >= 0) {
        tdoaMeasurement(truth, i, other, (double)tdoa3Std);
      }
      a->heard = true;
      a->heardMs = nowMs;
    }
  } else if (locoMode == LOCO_MODE_TWR) {
    if (modeMatches && (int32_t)(nowMs - twrNextMs) >= 0) {
      twrNextMs = nowMs + LOCO_TWR_RANGING_MS;
      const int32_t i = twrAnchor;
      twrAnchor = (twrAnchor + 1) % PB_HOST_LOCO_MAX_ANCHORS;
      anchor_t* a = &anchors[i];
      if (anchorHeard(i)) {
        a->failed = 0;
        rangingState |= (uint16_t)(1u << i);
        if (locoFwdToEstimator) {
          rangeUpdate(truth, i, -1, LOCO_TWR_STD);
        }
      } else {
        rangingState &= (uint16_t)~(1u << i);
        if (a->failed < LOCO_TWR_FAILED_THRESHOLD) {
          a->failed++;
          rangingState |= (uint16_t)(1u << i);
        }
      }
    }
    if (!modeMatches) {
      rangingState = 0;
    }
  }
  if (nowMs - tdoaSinceMs > LOCO_STATS_INTERVAL_MS) {
    tdoaToEstimatorRate = (float)(1000.0 * tdoaCount / (double)(nowMs - tdoaSinceMs));
    tdoaCount = 0;
    tdoaSinceMs = nowMs;
  }
}

/* --- hooks --------------------------------------------------------------------------------- */
bool hostPosActive(void) {
  return deck != PB_HOST_POS_NONE;
}

static void logVariance(void) {
  for (int a = 0; a < 3; a++) {
    kalmanVar[a] = (float)P[a][a];
  }
}

void hostPosPlace(void) {
  memset(err, 0, sizeof(err));
  setDiagonal(STD_PLACED_POSITION, STD_PLACED_POSITION, STD_PLACED_VELOCITY);
  logVariance();
}

void hostPosEstimatorReset(const double initial[3], const double truth[3]) {
  memset(err, 0, sizeof(err));
  for (int a = 0; a < 3; a++) {
    err[a] = initial[a] - truth[a];
  }
  setDiagonal(STD_INITIAL_POSITION_XY, STD_INITIAL_POSITION_Z, STD_INITIAL_VELOCITY);
  logVariance();
}

void hostPosExternalPose(double stdDev) {
  if (deck != PB_HOST_POS_NONE || !(stdDev > 0.0)) {
    return; /* with a deck the model's estimate ignores MoCap (none is streamed) */
  }
  for (int a = 0; a < 3; a++) {
    const double h[3] = {a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0};
    scalarUpdate(h, 0.0, stdDev); /* covariance only: host_estimator.c corrects the estimate */
  }
  logVariance();
}

void hostPosTick(uint32_t tick, const double truth[3], double est[3]) {
  nowMs = tick;
  if (!started) {
    started = true;
    lhNextStatusMs = nowMs + LH_STATUS_INTERVAL_MS;
    lhThrottleSinceMs = nowMs;
    tdoaSinceMs = nowMs;
    for (int i = 0; i < PB_HOST_LH_MAX_BS; i++) {
      bs[i].nextUs = (double)nowMs * 1000.0 + lhPeriodUs[i] * uniform();
    }
  }
  predict(0.001);
  if (deck == PB_HOST_POS_LIGHTHOUSE) {
    lighthouseTick(truth);
  } else if (deck == PB_HOST_POS_LOCO) {
    locoTick(truth);
  }
  logVariance();
  if (deck != PB_HOST_POS_NONE) {
    for (int a = 0; a < 3; a++) {
      est[a] = truth[a] + err[a];
    }
  } else {
    memset(err, 0, sizeof(err)); /* MoCap: host_estimator.c's estimate; covariance only here */
  }
  for (int a = 0; a < 3; a++) {
    stats[PB_HOST_POS_STAT_ERR_X + a] = err[a];
  }
}

/* --- exports ----------------------------------------------------------------------------- */
int32_t pbHostPosSetSystem(int32_t system, uint32_t seed) {
  if (system != PB_HOST_POS_NONE && system != PB_HOST_POS_LIGHTHOUSE && system != PB_HOST_POS_LOCO) {
    return -1;
  }
  deck = system;
  bcLighthouse4 = system == PB_HOST_POS_LIGHTHOUSE ? 1 : 0;
  bcLoco = system == PB_HOST_POS_LOCO ? 1 : 0;
  rng = 0x9E3779B97F4A7C15ull ^ ((uint64_t)seed << 17) ^ seed;
  return 0;
}

int32_t pbHostPosSetBaseStation(int32_t i, double x, double y, double z, int32_t geometry,
                                int32_t calibration) {
  if (i < 0 || i >= PB_HOST_LH_MAX_BS || !isfinite(x) || !isfinite(y) || !isfinite(z)) {
    return -1;
  }
  baseStation_t* b = &bs[i];
  b->p[0] = x;
  b->p[1] = y;
  b->p[2] = z;
  b->configured = true;
  b->geometry = geometry != 0;
  b->calibration = calibration != 0;
  return 0;
}

int32_t pbHostPosSetAnchor(int32_t i, double x, double y, double z, int32_t present) {
  if (i < 0 || i >= PB_HOST_LOCO_MAX_ANCHORS || !isfinite(x) || !isfinite(y) || !isfinite(z)) {
    return -1;
  }
  anchors[i].p[0] = x;
  anchors[i].p[1] = y;
  anchors[i].p[2] = z;
  anchors[i].present = present != 0;
  return 0;
}

int32_t pbHostPosSetLocoMode(int32_t mode) {
  if (mode != LOCO_MODE_TWR && mode != LOCO_MODE_TDOA2 && mode != LOCO_MODE_TDOA3) {
    return -1;
  }
  anchorMode = mode;
  return 0;
}

int32_t pbHostPosBlock(int32_t i, int32_t blocked) {
  const int32_t n = deck == PB_HOST_POS_LIGHTHOUSE ? PB_HOST_LH_MAX_BS : PB_HOST_LOCO_MAX_ANCHORS;
  if (deck == PB_HOST_POS_NONE || i < 0 || i >= n) {
    return -1;
  }
  if (deck == PB_HOST_POS_LIGHTHOUSE) {
    bs[i].blocked = blocked != 0;
  } else {
    anchors[i].blocked = blocked != 0;
  }
  return 0;
}

int32_t pbHostPosSetReception(double probability) {
  if (!(probability >= 0.0 && probability <= 1.0)) {
    return -1;
  }
  reception = probability;
  return 0;
}

void pbHostPosStats(double* out) {
  if (out != NULL) {
    memcpy(out, stats, sizeof(stats));
  }
}

/* Names, types and meanings as in crazyflie-firmware 2026.08 (the files named). */
PARAM_GROUP_START(deck)
/* deck/drivers/src/lighthouse.c, locodeck.c: nonzero if the deck is attached */
PARAM_ADD_CORE(PARAM_UINT8 | PARAM_RONLY, bcLighthouse4, &bcLighthouse4)
PARAM_ADD_CORE(PARAM_UINT8 | PARAM_RONLY, bcDWM1000, &bcLoco)
PARAM_ADD_CORE(PARAM_UINT8 | PARAM_RONLY, bcLoco, &bcLoco)
PARAM_GROUP_STOP(deck)

PARAM_GROUP_START(lighthouse)
/* lighthouse_core.c, lighthouse_position_est.c, lighthouse_throttle.c */
PARAM_ADD_CORE(PARAM_UINT8, method, &lhMethod)
PARAM_ADD_CORE(PARAM_UINT8, bsCalibReset, &lhCalibReset)
PARAM_ADD_CORE(PARAM_UINT8, systemType, &lhSystemType)
PARAM_ADD_CORE(PARAM_UINT16 | PARAM_RONLY, bsAvailable, &lhAvailable)
PARAM_ADD_CORE(PARAM_FLOAT, sweepStd, &lhSweepStd)
PARAM_ADD_CORE(PARAM_FLOAT, sweepStd2, &lhSweepStd2)
PARAM_ADD_CORE(PARAM_UINT8, fwdToEstimator, &lhFwdToEstimator)
PARAM_ADD(PARAM_UINT16, lh2maxRate, &lhMaxRate)
PARAM_GROUP_STOP(lighthouse)

PARAM_GROUP_START(loco)
/* locodeck.c: 0 auto, 1 TWR, 2 TDoA 2, 3 TDoA 3 */
PARAM_ADD_CORE(PARAM_UINT8, mode, &locoRequestedMode)
PARAM_ADD_CORE(PARAM_UINT8, fwdToEstimator, &locoFwdToEstimator)
PARAM_GROUP_STOP(loco)

PARAM_GROUP_START(tdoa2)
PARAM_ADD(PARAM_FLOAT, stddev, &tdoa2Std)
PARAM_GROUP_STOP(tdoa2)

PARAM_GROUP_START(tdoa3)
PARAM_ADD(PARAM_FLOAT, stddev, &tdoa3Std)
PARAM_GROUP_STOP(tdoa3)

LOG_GROUP_START(kalman)
/* estimator_kalman.c: covariance of the position (varPX/PY/PZ are the velocity's) */
LOG_ADD(LOG_FLOAT, varX, &kalmanVar[0])
LOG_ADD(LOG_FLOAT, varY, &kalmanVar[1])
LOG_ADD(LOG_FLOAT, varZ, &kalmanVar[2])
LOG_GROUP_STOP(kalman)

LOG_GROUP_START(lighthouse)
/* lighthouse_core.c, lighthouse_position_est.c: bit i = base station channel i + 1 */
LOG_ADD_CORE(LOG_UINT16, bsGeoVal, &lhGeoVal)
LOG_ADD_CORE(LOG_UINT16, bsCalVal, &lhCalVal)
LOG_ADD_CORE(LOG_UINT16, bsAvailable, &lhAvailable)
LOG_ADD_CORE(LOG_UINT16, bsReceive, &lhReceive)
LOG_ADD_CORE(LOG_UINT16, bsActive, &lhActive)
LOG_ADD_CORE(LOG_UINT16, bsCalUd, &lhCalUd)
LOG_ADD_CORE(LOG_UINT16, bsCalCon, &lhCalCon)
LOG_ADD_CORE(LOG_UINT8, status, &lhStatus)
LOG_GROUP_STOP(lighthouse)

LOG_GROUP_START(ranging)
LOG_ADD(LOG_UINT16, state, &rangingState)
LOG_GROUP_STOP(ranging)

LOG_GROUP_START(loco)
LOG_ADD_CORE(LOG_UINT8, mode, &locoMode)
LOG_GROUP_STOP(loco)

LOG_GROUP_START(tdoaEngine)
/* tdoaEngineInstance.c: a log-by-function rate in the firmware (1/s); a plain float here */
LOG_ADD(LOG_FLOAT, stEst, &tdoaToEstimatorRate)
LOG_GROUP_STOP(tdoaEngine)
