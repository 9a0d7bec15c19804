/**
 * @file phase_law.h
 * The barrier-Lyapunov curve-phase balancing turn-rate law (docs/FORMULAS.md):
 *
 *   e_k    = r_k - c(theta_k)
 *   g_k    = <e_k, e^{i theta_k}> / max(delta^2 - |e_k|^2, PB_BARRIER_FLOOR delta^2)
 *   zeta_k = Kc g_k - (K/N) sum_j sum_{m=1..M} (1/m) sin(m (psi_j - psi_k))
 *   u_k    = dir v kappa(theta_k) (1 + zeta_k),  saturated at +-u_max
 *
 * Pure C over a configured law: no RTOS call, no heap, float only. The same
 * step runs on the Crazyflie (app_phasebal.c) and on the host (simulator,
 * tests) through ctypes.
 *
 * Peers. Each peer is given as the phase it last reported and the age of that
 * report. The rule for a stale peer: its phase is predicted forward at the
 * nominal phase rate 2 pi v / perimeter (on the curve this is the exact rate,
 * so prediction is exact in steady state); a peer older than peerTimeoutS,
 * or never heard (negative or non-finite age), or with a non-finite phase,
 * is left out of the coupling sum, whose normalisation K/N stays that of the
 * configured swarm size. The remaining agents keep flying the curve and
 * keep their mutual spacing term; the tube guarantee does not depend on peers.
 *
 * Coupling kernel. The M-harmonic coupling of one peer at phase difference x
 * is f_M(x) = sum_{m=1..M} sin(m x) / m. It is tabulated once in pbLawInit
 * (odd and 2 pi periodic, so [0, pi] suffices; cubic Hermite with exact
 * slopes, error below 2e-8 for M <= 5 and 2e-5 at M = 32), so that a peer
 * costs one table lookup whatever M is: no sine or cosine per peer.
 *
 * Sampled data. The law is evaluated once per control period T and held. With
 * sampledCorrection = 1 it is evaluated at the state predicted half a period
 * ahead along the arc being flown (with the turn rate being applied), which
 * removes most of the zero-order-hold residual on an ellipse (docs/FORMULAS.md).
 *
 * Tube guard. Near the edge of the tube the barrier's gain grows like
 * 1 / (delta - |e|), and a sampled loop at any fixed rate is unstable there:
 * the law's own turn rate can pump |e| outward one hold at a time. So every
 * step predicts the coming hold on the exact unicycle arc (with the pose up
 * to PB_LATENCY_MAX_S old, from the turn rates this law commanded, kept in
 * pbLawMemory_t) and applies the law's turn rate only if, for every latency
 * in that range, |e| stays at most max(|e| now, PB_GUARD_LEVEL delta) over
 * the whole hold. Otherwise it moves the turn rate towards the one that keeps
 * e where it is (zeta = 0 at mid-sample; on a circle exactly
 * u = v / r, which leaves e unchanged whatever the pose), as far as the check
 * allows. docs/FORMULAS.md gives the argument and its assumptions.
 */
#ifndef PHASE_LAW_H
#define PHASE_LAW_H

#include <stdint.h>

#include "curve.h"

/** Largest swarm the peer table and the coupling sum are compiled for. */
#define PB_MAX_AGENTS 64
/** Largest number of coupling harmonics (floor(PB_MAX_AGENTS / 2)). */
#define PB_MAX_HARMONICS (PB_MAX_AGENTS / 2)
/** harmonics = PB_HARMONICS_SPLAY selects M = floor(N/2): equal spacing for any N. */
#define PB_HARMONICS_SPLAY (-1)
/** The barrier denominator is floored at this fraction of delta^2. */
#define PB_BARRIER_FLOOR 1e-3f
/** Intervals of the coupling-kernel table over [0, pi] (257 nodes x 2 floats = 2056 bytes). */
#define PB_KERNEL_INTERVALS 256

/* Documented limits of a configuration (pbLawInit refuses values beyond them). */
/** Largest barrier gain Kc, as a multiple of delta (a stiffer barrier pins e and stalls balancing). */
#define PB_KC_MAX_PER_DELTA 4.0f
/** Largest coupling gain |K| (beyond it the coupling saturates u and three agents stop balancing). */
#define PB_K_MAX 4.0f
/** Largest forward speed, m/s (a Crazyflie flies a few m/s at most in a lab). */
#define PB_SPEED_MAX 3.0f
/** Largest tube half-width delta, m. */
#define PB_DELTA_MAX 10.0f
/** Control rates the law supports, Hz. */
#define PB_RATE_MIN_HZ 1.0f
#define PB_RATE_MAX_HZ 1000.0f
/** Largest measurement latency the tube guard covers, s (MoCap plus estimator). */
#define PB_LATENCY_MAX_S 0.025f
/** |e| / delta up to which the guard lets the law move |e| freely. */
#define PB_GUARD_LEVEL 0.9f
/** Ellipse: largest sampling residual (v T)^2 C of the keep-e rate, as a fraction of delta. */
#define PB_SAMPLING_MARGIN_MAX 0.001f
/** Ellipse: largest latency drift v PB_LATENCY_MAX_S ln(kappa_max / kappa_min), fraction of delta. */
#define PB_LATENCY_DRIFT_MAX 0.1f
/** What the tube claim allows above max(|e(0)|, PB_GUARD_LEVEL delta) on an ellipse, fraction of delta. */
#define PB_ELLIPSE_ALLOWANCE 0.002f
/** Turn rates remembered: PB_LATENCY_MAX_S at PB_RATE_MAX_HZ, rounded up. */
#define PB_LAW_HISTORY 32

/** Everything a mission fixes about the law. */
typedef struct {
  pbCurveParams_t curve;
  float kc;                  /**< m, barrier gain */
  float k;                   /**< phase coupling gain (> 0 balances, < 0 synchronizes) */
  float delta;               /**< m, half-width of the tube around the curve */
  float speed;               /**< m/s, constant forward speed v */
  float uMax;                /**< rad/s, turn-rate limit; must be >= v kappa_max */
  float rateHz;              /**< Hz, control rate */
  int32_t nAgents;           /**< N, swarm size, 1..PB_MAX_AGENTS */
  int32_t harmonics;         /**< M, 0..PB_MAX_HARMONICS, or PB_HARMONICS_SPLAY */
  float peerTimeoutS;        /**< s, peers older than this are left out */
  int32_t sampledCorrection; /**< 1: evaluate half a period ahead; 0: plain evaluation */
} pbLawConfig_t;

/** A configured law; built once by pbLawInit, read-only in the control step. */
typedef struct {
  pbLawConfig_t config;
  pbCurve_t curve;
  int32_t harmonics;      /**< M in effect */
  float omegaNominal;     /**< rad/s, 2 pi v / perimeter */
  float period;           /**< s, 1 / rateHz */
  float rhoMin;           /**< m, smallest radius of curvature 1 / kappa_max */
  float rhoMax;           /**< m, largest radius of curvature 1 / kappa_min */
  float rhoSlopeMax;      /**< m/rad, bound on |d rho / d theta| (0 for a circle) */
  float logRhoSlopeMax;   /**< 1/rad, bound on |d ln rho / d theta| (0 for a circle) */
  float samplingMargin;   /**< m, (v T)^2 C: the ellipse's sampling residual at this rate */
  float guardLevel;       /**< m, PB_GUARD_LEVEL delta */
  int32_t windowPeriods;  /**< whole control periods in PB_LATENCY_MAX_S */
  float windowTail;       /**< s, the rest of PB_LATENCY_MAX_S after them */
  int32_t configured;     /**< 1 once pbLawInit succeeded */
  /** Coupling kernel f_M(x) = sum_{m=1..M} sin(m x) / m at x = k pi / INTERVALS. */
  float kernel[PB_KERNEL_INTERVALS + 1];
  /** f_M'(x) = sum_{m=1..M} cos(m x) at the same nodes, exact, times the node step. */
  float kernelSlope[PB_KERNEL_INTERVALS + 1];
} pbLaw_t;

/** The agent's own pose estimate. */
typedef struct {
  float x;      /**< m, world frame */
  float y;      /**< m, world frame */
  float theta;  /**< rad, heading of the velocity in the world frame */
} pbPose_t;

/** One entry of the peer table. */
typedef struct {
  float phase;  /**< rad, curve phase the peer last reported */
  float ageS;   /**< s, age of that report; < 0 means never heard */
} pbPeer_t;

/**
 * The turn rates one agent's law commanded, newest first, each held one
 * control period: what the tube guard needs to bound how far the agent has
 * moved since its pose was measured. The caller keeps one per agent, zeroed
 * (pbLawMemoryReset) when the agent starts flying the law; pbLawStep adds
 * each turn rate it returns. Before the first entry the agent is taken to
 * have been at rest at its start pose (hovering, on a Crazyflie).
 */
typedef struct {
  float u[PB_LAW_HISTORY];  /**< rad/s, ring of commanded turn rates */
  int32_t count;            /**< entries held, 0..PB_LAW_HISTORY */
  int32_t newest;           /**< index of the newest entry */
} pbLawMemory_t;

/** What a control step produces (all at the evaluation point). */
typedef struct {
  float u;          /**< rad/s, turn rate to apply (saturated, guarded), + = CCW */
  float phase;      /**< rad, own curve phase at the measured pose (for beacons) */
  float eNorm;      /**< m, |e_k| at the measured pose */
  float barrier;    /**< 1/m, g_k at the evaluation point */
  float zeta;       /**< zeta_k at the evaluation point */
  float kappa;      /**< 1/m, curvature at the evaluation heading */
  float contactX;   /**< m, contact point of the measured heading */
  float contactY;   /**< m */
  int32_t peersUsed;  /**< peers that entered the coupling sum */
  int32_t saturated;  /**< 1 if the law's turn rate was limited to u_max */
  float uLaw;         /**< rad/s, the law's saturated turn rate before the tube guard */
  int32_t guarded;    /**< 1 if the tube guard moved u away from uLaw */
} pbLawOutput_t;

/**
 * Check a configuration and build the law (phase table included).
 * @return PB_OK, or the status naming the first offending field; on error
 *         the law is left unconfigured.
 */
int32_t pbLawInit(pbLaw_t* law, const pbLawConfig_t* config);

/** What the tube guard's assumptions require of a configuration (docs/FORMULAS.md). */
typedef struct {
  float rateMinHz;     /**< Hz, lowest control rate for this curve, speed and delta (0: circle) */
  float speedMax;      /**< m/s, highest speed the latency assumption allows (PB_SPEED_MAX: circle) */
  float margin;        /**< m, sampling residual (v T)^2 C at the configured rate (0: circle) */
  float latencyDrift;  /**< m, v PB_LATENCY_MAX_S ln(kappa_max / kappa_min) (0: circle) */
  float rhoSlope;      /**< m/rad, bound on |d rho / d theta| */
  float logRhoSlope;   /**< 1/rad, bound on |d ln rho / d theta| */
} pbLawLimits_t;

/**
 * The limits above for a configuration whose curve, delta and speed are
 * valid (the rest is not looked at; margin needs rateHz > 0).
 * @return PB_OK, or the status naming the invalid field.
 */
int32_t pbLawLimits(const pbLawConfig_t* config, pbLawLimits_t* out);

/**
 * Default turn-rate limit for a configuration: 1.5 v kappa_max (docs/FORMULAS.md:
 * saturation below v kappa_max breaks the barrier guarantee).
 * @return rad/s, or a negative value if the curve is invalid.
 */
float pbLawDefaultUMax(const pbLawConfig_t* config);

/** Forget every commanded turn rate (the agent is at rest, at the start of a run). */
void pbLawMemoryReset(pbLawMemory_t* memory);

/** The newest commanded turn rate, rad/s (0 for an empty memory). */
float pbLawMemoryNewest(const pbLawMemory_t* memory);

/**
 * One control step.
 * @param memory    this agent's commanded turn rates; the returned u is added on PB_OK
 * @param pose      own pose estimate, measured at most PB_LATENCY_MAX_S before the sample instant
 * @param peers     peer table (may include the agent itself with age 0: its term is zero)
 * @param nPeers    entries in peers, 0..PB_MAX_AGENTS
 * @return PB_OK, or the status naming the bad input; out is then zero u and
 *         the memory is unchanged. Never PB_OK with a non-finite u, phase or zeta.
 */
int32_t pbLawStep(const pbLaw_t* law, pbLawMemory_t* memory, const pbPose_t* pose,
                  const pbPeer_t* peers, int32_t nPeers, pbLawOutput_t* out);

/** How a step evaluates the curve at a local heading: pbCurveEvalLocal's signature. */
typedef void (*pbCurveEvalFn_t)(const pbCurve_t* curve, float thetal, pbCurveLocal_t* out);

/**
 * pbLawStep with the curve's geometry evaluated by evalLocal instead of
 * pbCurveEvalLocal (the phase table). pbLawStep is this with the table; the
 * benchmarks price another way of getting the phase (an elliptic integral
 * in flight) through it, so that the two steps differ in nothing else.
 */
int32_t pbLawStepWith(const pbLaw_t* law, pbCurveEvalFn_t evalLocal, pbLawMemory_t* memory,
                      const pbPose_t* pose, const pbPeer_t* peers, int32_t nPeers,
                      pbLawOutput_t* out);

/** |e| of a pose from its contact point, m: the tube test (|e| < delta). */
float pbLawTubeError(const pbLaw_t* law, const pbPose_t* pose);

#endif /* PHASE_LAW_H */
