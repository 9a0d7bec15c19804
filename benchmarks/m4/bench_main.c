/**
 * @file bench_main.c
 * On-target cost of the control core, counted in instructions by TIM2 under
 * QEMU's -icount shift=0 (one virtual nanosecond per instruction; the
 * timer's input clock is 1 GHz there, prescaler 0). Prints one
 * "COUNT <key> <n>" or "FLOAT <key> <bits>" line per figure.
 *
 * Step counts are worst cases over POSES poses spread around the curve,
 * with every peer fresh (all enter the coupling sum): the costliest case.
 * Two pose sets: the common case (|e| well inside the tube, below
 * 0.8 delta, where the tube guard has nothing to do) and the worst case
 * (|e| = 0.97 delta along the normal, turning hard: the guard refuses the
 * law's turn rate and bisects, the longest path through the step).
 */
#include <stdint.h>
#include <math.h>
#include <string.h>

#include "baseline_step.h"
#include "bench_io.h"
#include "carlson_phase.h"
#include "pb_math.h"
#include "phase_law.h"

#define RCC_APB1ENR (*(volatile uint32_t*)0x40023840u)
#define RCC_APB1ENR_TIM2EN 0x1u
#define TIM2_BASE 0x40000000u
#define TIM2_CR1 (*(volatile uint32_t*)(TIM2_BASE + 0x00u))
#define TIM2_EGR (*(volatile uint32_t*)(TIM2_BASE + 0x14u))
#define TIM2_CNT (*(volatile uint32_t*)(TIM2_BASE + 0x24u))
#define TIM2_PSC (*(volatile uint32_t*)(TIM2_BASE + 0x28u))
#define TIM2_ARR (*(volatile uint32_t*)(TIM2_BASE + 0x2Cu))
#define SYST_CSR (*(volatile uint32_t*)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t*)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t*)0xE000E018u)
#define DEMCR (*(volatile uint32_t*)0xE000EDFCu)
#define DWT_CTRL (*(volatile uint32_t*)0xE0001000u)
#define DWT_CYCCNT (*(volatile uint32_t*)0xE0001004u)

#define POSES 16
#define BARRIER() __asm volatile("" ::: "memory")

static uint32_t readOverhead;

static void report(const char* key, uint32_t value) {
  benchWrite("COUNT ");
  benchWrite(key);
  benchWrite(" ");
  benchWriteU32(value);
  benchWrite("\n");
}

static void reportFloat(const char* key, float value) {
  benchWrite("FLOAT ");
  benchWrite(key);
  benchWrite(" ");
  benchWriteFloatBits(value);
  benchWrite("\n");
}

static void timerStart(void) {
  RCC_APB1ENR |= RCC_APB1ENR_TIM2EN;
  TIM2_CR1 = 0u;
  TIM2_PSC = 0u;
  TIM2_ARR = 0xFFFFFFFFu;
  TIM2_EGR = 1u; /* UG: load the prescaler, zero the counter */
  TIM2_CR1 = 1u; /* CEN, up-counting */
}

/* TIM2 ticks across `loops` iterations of a 2-instruction loop (subs, bne),
 * all in one asm block so that nothing else runs between the two reads. */
static uint32_t timedIntegerLoop(uint32_t loops) {
  uint32_t t0, t1;
  __asm volatile(
      "ldr %[t0], [%[cnt]]\n\t"
      "cbz %[n], 2f\n"
      "1:\n\t"
      "subs %[n], %[n], #1\n\t"
      "bne 1b\n"
      "2:\n\t"
      "ldr %[t1], [%[cnt]]\n\t"
      : [t0] "=&r"(t0), [t1] "=&r"(t1), [n] "+r"(loops)
      : [cnt] "r"(&TIM2_CNT)
      : "cc", "memory");
  return t1 - t0;
}

/* Same with a 14-cycle VDIV in the loop: 3 instructions per iteration. */
static uint32_t timedDivideLoop(uint32_t loops) {
  uint32_t t0, t1;
  float x = 3.0f;
  const float y = 1.0001f;
  __asm volatile(
      "ldr %[t0], [%[cnt]]\n\t"
      "cbz %[n], 2f\n"
      "1:\n\t"
      "vdiv.f32 %[x], %[x], %[y]\n\t"
      "subs %[n], %[n], #1\n\t"
      "bne 1b\n"
      "2:\n\t"
      "ldr %[t1], [%[cnt]]\n\t"
      : [t0] "=&r"(t0), [t1] "=&r"(t1), [n] "+r"(loops), [x] "+t"(x)
      : [cnt] "r"(&TIM2_CNT), [y] "t"(y)
      : "cc", "memory");
  return t1 - t0;
}

/* SysTick (processor clock source) decrements across the same loop. */
static uint32_t systickIntegerLoop(uint32_t loops) {
  SYST_RVR = 0x00FFFFFFu;
  SYST_CVR = 0u;
  SYST_CSR = 0x5u; /* CLKSOURCE = processor clock, ENABLE, no interrupt */
  const uint32_t s0 = SYST_CVR;
  (void)timedIntegerLoop(loops);
  const uint32_t s1 = SYST_CVR;
  SYST_CSR = 0u;
  return (s0 - s1) & 0x00FFFFFFu;
}

static uint32_t dwtIntegerLoop(uint32_t loops) {
  DEMCR |= (1u << 24); /* TRCENA */
  DWT_CTRL |= 1u;      /* CYCCNTENA */
  const uint32_t c0 = DWT_CYCCNT;
  (void)timedIntegerLoop(loops);
  return DWT_CYCCNT - c0;
}

static void calibrate(void) {
  const uint32_t empty = timedIntegerLoop(0);
  report("calib/empty", empty);
  report("calib/int_loop_1000", timedIntegerLoop(1000) - empty);
  report("calib/int_loop_100000", timedIntegerLoop(100000) - empty);
  report("calib/div_loop_1000", timedDivideLoop(1000) - empty);
  report("calib/systick_int_loop_100000", systickIntegerLoop(100000));
  report("calib/dwt_int_loop_100000", dwtIntegerLoop(100000));
  /* Two back-to-back counter reads from C: subtracted from every C figure. */
  uint32_t t0 = TIM2_CNT;
  BARRIER();
  uint32_t t1 = TIM2_CNT;
  readOverhead = t1 - t0;
  report("calib/c_read_overhead", readOverhead);
}

/* Storage for one case; static so that nothing lives on a small stack. */
static pbLaw_t law;
static carlsonCurve_t carlson;
static pbPeer_t peers[PB_MAX_AGENTS];
static pbPose_t poses[POSES];
static float uApplied[POSES];
static pbLawMemory_t memory;
/* Hz, control rate of the cases (the guard's latency window spans
 * PB_LATENCY_MAX_S of it: 2 held turn rates at 50 Hz, 25 at 1 kHz). */
static float benchRateHz = 50.0f;
static pbLawOutput_t out;
static pbLawOutput_t outBaseline;

static void configure(pbLawConfig_t* cfg, int32_t kind, int32_t n, int32_t harmonics) {
  memset(cfg, 0, sizeof(*cfg));
  cfg->curve.kind = kind;
  cfg->curve.direction = PB_DIRECTION_CCW;
  cfg->curve.a = (kind == PB_CURVE_ELLIPSE) ? 1.25f : 1.0f;
  cfg->curve.b = 1.0f;
  cfg->curve.centerX = 0.3f;
  cfg->curve.centerY = -0.2f;
  cfg->curve.rotation = 0.4f;
  cfg->kc = 1.0f;
  cfg->k = 0.5f;
  cfg->delta = 0.5f;
  cfg->speed = 0.5f;
  cfg->rateHz = benchRateHz;
  cfg->nAgents = n;
  cfg->harmonics = harmonics;
  cfg->peerTimeoutS = 0.5f;
  cfg->sampledCorrection = 1;
  cfg->uMax = pbLawDefaultUMax(cfg);
}

/* Common case: poses near the curve all the way round, inside and outside
 * the tube's centre line (|e| <= 0.28 delta), turning at the nominal rate.
 * Worst case: |e| = 0.97 delta along the normal, turning at +-u_max.
 * N fresh peers spread round. */
static void makeInputs(int32_t n, int32_t worst) {
  for (int32_t j = 0; j < POSES; j++) {
    const float theta = PB_TWO_PI * ((float)j + 0.37f) / (float)POSES - PB_PI;
    pbCurvePoint_t point;
    pbCurveEval(&law.curve, theta, &point);
    float s, c;
    pbSinCos(theta, &s, &c);
    if (worst) {
      /* On the normal, outside or inside, turning hard one way or the other. */
      const float r = ((j & 1) ? 0.97f : -0.97f) * law.config.delta;
      poses[j].x = point.contactX + r * s;
      poses[j].y = point.contactY - r * c;
      poses[j].theta = theta;
      uApplied[j] = (j & 2) ? law.config.uMax : -law.config.uMax;
      continue;
    }
    const float off = (j & 1) ? 0.12f : -0.07f;
    poses[j].x = point.contactX + off * s + 0.03f * c;
    poses[j].y = point.contactY - off * c + 0.03f * s;
    poses[j].theta = theta + ((j & 2) ? 0.05f : -0.04f);
    uApplied[j] = law.config.speed * point.kappa;
  }
  for (int32_t k = 0; k < n; k++) {
    peers[k].phase = pbWrapTwoPi(PB_TWO_PI * (float)k / (float)n + 0.03f * (float)(k % 7));
    peers[k].ageS = 0.01f * (float)(k % 4);
  }
}

typedef struct {
  uint32_t max, min, sum;
} stats_t;

static void statsAdd(stats_t* st, uint32_t v) {
  if (v > st->max) {
    st->max = v;
  }
  if (v < st->min) {
    st->min = v;
  }
  st->sum += v;
}

static void reportStats(const char* prefix, const char* what, const stats_t* st) {
  char key[64];
  const size_t lp = strlen(prefix);
  memcpy(key, prefix, lp);
  key[lp] = '/';
  const size_t lw = strlen(what);
  memcpy(&key[lp + 1], what, lw);
  char* tail = &key[lp + 1 + lw];
  memcpy(tail, ":max", 5);
  report(key, st->max);
  memcpy(tail, ":min", 5);
  report(key, st->min);
  memcpy(tail, ":mean", 6);
  report(key, st->sum / POSES);
}

static uint32_t __attribute__((noinline)) timeLawInit(pbLaw_t* l, const pbLawConfig_t* cfg,
                                                       int32_t* status) {
  const uint32_t t0 = TIM2_CNT;
  BARRIER();
  *status = pbLawInit(l, cfg);
  BARRIER();
  const uint32_t t1 = TIM2_CNT;
  return t1 - t0 - readOverhead;
}

/* The memory of an agent that has flown uApplied[j] for a while (the
 * latency window spans PB_LATENCY_MAX_S of it). */
static void fillMemory(int32_t j) {
  pbLawMemoryReset(&memory);
  for (int32_t i = 0; i < PB_LAW_HISTORY; i++) {
    memory.u[i] = uApplied[j];
  }
  memory.count = PB_LAW_HISTORY;
}

static uint32_t __attribute__((noinline)) timeStep(int32_t j, int32_t nPeers, int32_t* status) {
  const pbPose_t* pose = &poses[j];
  fillMemory(j);
  const uint32_t t0 = TIM2_CNT;
  BARRIER();
  *status = pbLawStep(&law, &memory, pose, peers, nPeers, &out);
  BARRIER();
  const uint32_t t1 = TIM2_CNT;
  return t1 - t0 - readOverhead;
}

static uint32_t __attribute__((noinline)) timeBaselineStep(int32_t j, int32_t nPeers,
                                                            int32_t* status) {
  const pbPose_t* pose = &poses[j];
  fillMemory(j);
  const uint32_t t0 = TIM2_CNT;
  BARRIER();
  *status = baselineLawStep(&law, &carlson, &memory, pose, peers, nPeers, &outBaseline);
  BARRIER();
  const uint32_t t1 = TIM2_CNT;
  return t1 - t0 - readOverhead;
}

static volatile float sink;

/* Cost of single functions (worst case over the pose headings). */
static void timeFunctions(const char* prefix) {
  stats_t phase = {0, 0xFFFFFFFFu, 0};
  stats_t sincos = {0, 0xFFFFFFFFu, 0};
  stats_t atan2 = {0, 0xFFFFFFFFu, 0};
  stats_t wrap = {0, 0xFFFFFFFFu, 0};
  stats_t carl = {0, 0xFFFFFFFFu, 0};
  for (int32_t j = 0; j < POSES; j++) {
    const float th = poses[j].theta;
    uint32_t t0 = TIM2_CNT;
    BARRIER();
    float p = pbCurvePhase(&law.curve, th);
    BARRIER();
    uint32_t t1 = TIM2_CNT;
    sink = p;
    statsAdd(&phase, t1 - t0 - readOverhead);
    float s, c;
    t0 = TIM2_CNT;
    BARRIER();
    pbSinCos(th, &s, &c);
    BARRIER();
    t1 = TIM2_CNT;
    sink = s + c;
    statsAdd(&sincos, t1 - t0 - readOverhead);
    t0 = TIM2_CNT;
    BARRIER();
    p = pbAtan2(s, c);
    BARRIER();
    t1 = TIM2_CNT;
    sink = p;
    statsAdd(&atan2, t1 - t0 - readOverhead);
    t0 = TIM2_CNT;
    BARRIER();
    p = pbWrapTwoPi(th);
    BARRIER();
    t1 = TIM2_CNT;
    sink = p;
    statsAdd(&wrap, t1 - t0 - readOverhead);
    if (law.config.curve.kind == PB_CURVE_ELLIPSE) {
      t0 = TIM2_CNT;
      BARRIER();
      p = carlsonPhase(&carlson, th + PB_PI);
      BARRIER();
      t1 = TIM2_CNT;
      sink = p;
      statsAdd(&carl, t1 - t0 - readOverhead);
    }
  }
  reportStats(prefix, "pbCurvePhase", &phase);
  reportStats(prefix, "pbSinCos", &sincos);
  reportStats(prefix, "pbAtan2", &atan2);
  reportStats(prefix, "pbWrapTwoPi", &wrap);
  if (law.config.curve.kind == PB_CURVE_ELLIPSE) {
    reportStats(prefix, "carlsonPhase", &carl);
  }
}

/* "<curve>/N=<n>/M=<m>" */
static void caseKey(char* key, const char* curve, int32_t n, int32_t m) {
  char num[12];
  size_t len = strlen(curve);
  memcpy(key, curve, len);
  key[len] = '\0';
  const int32_t parts[2] = {n, m};
  const char* labels[2] = {"/N=", "/M="};
  for (int32_t p = 0; p < 2; p++) {
    strcat(key, labels[p]);
    int32_t v = parts[p];
    int32_t i = 11;
    num[i] = '\0';
    do {
      num[--i] = (char)('0' + v % 10);
      v /= 10;
    } while (v != 0);
    strcat(key, &num[i]);
  }
}

static int runCase(int32_t kind, int32_t n, int32_t harmonics, int32_t sampled, int32_t nPeers,
                   int32_t worst, const char* suffix) {
  pbLawConfig_t cfg;
  configure(&cfg, kind, n, harmonics);
  cfg.sampledCorrection = sampled;
  int32_t status;
  const uint32_t initCount = timeLawInit(&law, &cfg, &status);
  if (status != 0) {
    benchWrite("ERROR pbLawInit\n");
    return 1;
  }
  const char* curveName = (kind == PB_CURVE_ELLIPSE) ? "ellipse" : "circle";
  char key[64];
  caseKey(key, curveName, n, law.harmonics);
  strcat(key, suffix);
  makeInputs(n, worst);
  if (kind == PB_CURVE_ELLIPSE) {
    carlsonCurveInit(&carlson, cfg.curve.a, cfg.curve.b);
  }
  stats_t step = {0, 0xFFFFFFFFu, 0};
  stats_t base = {0, 0xFFFFFFFFu, 0};
  float maxDu = 0.0f;
  float maxDphase = 0.0f;
  uint32_t guarded = 0;
  for (int32_t j = 0; j < POSES; j++) {
    statsAdd(&step, timeStep(j, nPeers, &status));
    if (status != 0 || out.peersUsed != nPeers) {
      benchWrite("ERROR pbLawStep\n");
      return 1;
    }
    guarded += (uint32_t)out.guarded;
    if (kind == PB_CURVE_ELLIPSE) {
      statsAdd(&base, timeBaselineStep(j, nPeers, &status));
      if (status != 0) {
        benchWrite("ERROR baselineLawStep\n");
        return 1;
      }
      const float du = fabsf(out.u - outBaseline.u);
      const float dp = fabsf(pbWrapPi(out.phase - outBaseline.phase));
      maxDu = du > maxDu ? du : maxDu;
      maxDphase = dp > maxDphase ? dp : maxDphase;
    }
  }
  reportStats(key, "step", &step);
  report(strcat(key, "/init"), initCount);
  key[strlen(key) - 5] = '\0';
  report(strcat(key, "/guarded"), guarded);
  key[strlen(key) - 8] = '\0';
  if (kind == PB_CURVE_ELLIPSE) {
    reportStats(key, "baseline_step", &base);
    strcat(key, "/baseline_max_abs_du");
    reportFloat(key, maxDu);
    key[strlen(key) - 20] = '\0';
    strcat(key, "/baseline_max_abs_dphase");
    reportFloat(key, maxDphase);
  }
  return 0;
}

int benchMain(void) {
  timerStart();
  benchWrite("BEGIN phasebal-m4-bench\n");
  calibrate();
  report("sizeof/pbLaw_t", (uint32_t)sizeof(pbLaw_t));
  report("sizeof/pbCurve_t", (uint32_t)sizeof(pbCurve_t));
  static const int32_t kinds[2] = {PB_CURVE_CIRCLE, PB_CURVE_ELLIPSE};
  static const int32_t sizes[3] = {3, 10, 50};
  for (int32_t c = 0; c < 2; c++) {
    for (int32_t s = 0; s < 3; s++) {
      if (runCase(kinds[c], sizes[s], PB_HARMONICS_SPLAY, 1, sizes[s], 0, "") != 0 ||
          runCase(kinds[c], sizes[s], 1, 1, sizes[s], 0, "") != 0 ||
          runCase(kinds[c], sizes[s], PB_HARMONICS_SPLAY, 1, sizes[s], 1, "/worst") != 0) {
        return 1;
      }
    }
  }
  /* Breakdown of the budget case: no peers (geometry, barrier, prediction
   * only) and no sampled correction (one curve evaluation instead of two). */
  if (runCase(PB_CURVE_ELLIPSE, 10, PB_HARMONICS_SPLAY, 1, 0, 0, "/no_peers") != 0 ||
      runCase(PB_CURVE_ELLIPSE, 10, PB_HARMONICS_SPLAY, 0, 10, 0, "/no_correction") != 0) {
    return 1;
  }
  /* The longest latency window: the worst case at the highest rate. */
  benchRateHz = 1000.0f;
  if (runCase(PB_CURVE_ELLIPSE, 10, PB_HARMONICS_SPLAY, 1, 10, 1, "/worst/1000hz") != 0 ||
      runCase(PB_CURVE_ELLIPSE, 10, PB_HARMONICS_SPLAY, 1, 10, 0, "/1000hz") != 0) {
    return 1;
  }
  benchRateHz = 50.0f;
  timeFunctions("ellipse/functions");
  /* Same case again: counts must repeat exactly within a run. */
  if (runCase(PB_CURVE_CIRCLE, 10, PB_HARMONICS_SPLAY, 1, 10, 0, "/repeat") != 0) {
    return 1;
  }
  timeFunctions("circle/functions");
  benchWrite("END\n");
  return 0;
}
