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

/** What a control step produces (all at the evaluation point). */
typedef struct {
  float u;          /**< rad/s, turn rate to apply (saturated), + = CCW */
  float phase;      /**< rad, own curve phase at the measured pose (for beacons) */
  float eNorm;      /**< m, |e_k| at the measured pose */
  float barrier;    /**< 1/m, g_k at the evaluation point */
  float zeta;       /**< zeta_k at the evaluation point */
  float kappa;      /**< 1/m, curvature at the evaluation heading */
  float contactX;   /**< m, contact point of the measured heading */
  float contactY;   /**< m */
  int32_t peersUsed;  /**< peers that entered the coupling sum */
  int32_t saturated;  /**< 1 if |u| was limited to u_max */
} pbLawOutput_t;

/**
 * Check a configuration and build the law (phase table included).
 * @return PB_OK, or the status naming the first offending field; on error
 *         the law is left unconfigured.
 */
int32_t pbLawInit(pbLaw_t* law, const pbLawConfig_t* config);

/**
 * Default turn-rate limit for a configuration: 1.5 v kappa_max (docs/FORMULAS.md:
 * saturation below v kappa_max breaks the barrier guarantee).
 * @return rad/s, or a negative value if the curve is invalid.
 */
float pbLawDefaultUMax(const pbLawConfig_t* config);

/**
 * One control step.
 * @param pose      own pose estimate at the sample instant
 * @param uApplied  rad/s, turn rate currently being applied (for the prediction)
 * @param peers     peer table (may include the agent itself with age 0: its term is zero)
 * @param nPeers    entries in peers, 0..PB_MAX_AGENTS
 * @return PB_OK, or the status naming the bad input; out is then zero u.
 */
int32_t pbLawStep(const pbLaw_t* law, const pbPose_t* pose, float uApplied,
                  const pbPeer_t* peers, int32_t nPeers, pbLawOutput_t* out);

/** How a step evaluates the curve at a local heading: pbCurveEvalLocal's signature. */
typedef void (*pbCurveEvalFn_t)(const pbCurve_t* curve, float thetal, pbCurveLocal_t* out);

/**
 * pbLawStep with the curve's geometry evaluated by evalLocal instead of
 * pbCurveEvalLocal (the phase table). pbLawStep is this with the table; the
 * benchmarks price another way of getting the phase (an elliptic integral
 * in flight) through it, so that the two steps differ in nothing else.
 */
int32_t pbLawStepWith(const pbLaw_t* law, pbCurveEvalFn_t evalLocal, const pbPose_t* pose,
                      float uApplied, const pbPeer_t* peers, int32_t nPeers, pbLawOutput_t* out);

/** |e| of a pose from its contact point, m: the tube test (|e| < delta). */
float pbLawTubeError(const pbLaw_t* law, const pbPose_t* pose);

#endif /* PHASE_LAW_H */
