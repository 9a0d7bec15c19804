/**
 * @file host_positioning.h
 * Host model of the Crazyflie's own positioning: the Lighthouse deck with
 * base stations and the Loco deck with UWB anchors, the measurements they
 * feed the Kalman estimator (rate and noise of crazyflie-firmware 2026.08 and
 * the LPS node firmware, docs/POSITIONING.md), the estimator's position
 * covariance (logged as kalman.varX/varY/varZ, the firmware's names) and the
 * estimate error it implies. Host-only: double precision is fine here.
 *
 * One loaded copy of the library is one Crazyflie (host_exports.h), so the
 * model's state is static, like the firmware's. host_estimator.c and
 * host_exports.c call the hostPos* hooks; Python (phasebal.swarm.positioning)
 * calls the pbHostPos* exports to set up the room (base stations, anchors)
 * and to degrade it.
 */
#ifndef PB_HOST_POSITIONING_H
#define PB_HOST_POSITIONING_H

#include <stdbool.h>
#include <stdint.h>

/** Positioning deck of the model (pbHostPosSetSystem). */
enum {
  PB_HOST_POS_NONE = 0,        /* no deck: MoCap (external poses) only */
  PB_HOST_POS_LIGHTHOUSE = 1,  /* Lighthouse deck (deck.bcLighthouse4), LH2 base stations */
  PB_HOST_POS_LOCO = 2,        /* Loco deck (deck.bcLoco), UWB anchors */
};

/** CONFIG_DECK_LIGHTHOUSE_MAX_N_BS and CONFIG_DECK_LOCO_NR_OF_ANCHORS defaults (Kconfig). */
#define PB_HOST_LH_MAX_BS 4
#define PB_HOST_LOCO_MAX_ANCHORS 8

/** Counters of pbHostPosStats, in order. */
enum {
  PB_HOST_POS_STAT_MEASUREMENTS = 0,  /* measurements given to the estimator */
  PB_HOST_POS_STAT_THROTTLED,         /* Lighthouse samples dropped by lighthouse.lh2maxRate */
  PB_HOST_POS_STAT_ERR_X,             /* estimate minus truth, m */
  PB_HOST_POS_STAT_ERR_Y,
  PB_HOST_POS_STAT_ERR_Z,
  PB_HOST_POS_STATS
};

/* --- exports (Python) ------------------------------------------------------------------ */
/** Fit a deck (PB_HOST_POS_*) and seed the model's noise; the estimate becomes the model's. */
int32_t pbHostPosSetSystem(int32_t system, uint32_t seed);
/** Base station i (0..3): position (m); geometry and calibration stored on the drone. */
int32_t pbHostPosSetBaseStation(int32_t i, double x, double y, double z, int32_t geometry,
                                int32_t calibration);
/** Anchor i (0..7): position (m); present = powered and part of the system. */
int32_t pbHostPosSetAnchor(int32_t i, double x, double y, double z, int32_t present);
/** What the anchors run: 1 TWR, 2 TDoA 2, 3 TDoA 3 (loco.mode values). */
int32_t pbHostPosSetLocoMode(int32_t mode);
/** Hide base station / anchor i from the drone (occluded, out of range) or show it again. */
int32_t pbHostPosBlock(int32_t i, int32_t blocked);
/** Probability (0..1) that a measurement due is received: 1 = all, 0 = none. */
int32_t pbHostPosSetReception(double probability);
/** Counters and the estimate error (PB_HOST_POS_STAT_*). */
void pbHostPosStats(double* out);

/* --- hooks (host_estimator.c, host_exports.c) ---------------------------------------- */
/** True when a deck positions the drone (the estimate is the model's). */
bool hostPosActive(void);
/** The drone was placed at a pose: no estimate error, a converged covariance. */
void hostPosPlace(void);
/** kalman.resetEstimation: the estimate restarts at kalman.initialX/Y/Z with the
 *  firmware's initial covariance; initial = that position (m). */
void hostPosEstimatorReset(const double initial[3], const double truth[3]);
/** One millisecond: measurements due, covariance, estimate error; writes est when active. */
void hostPosTick(uint32_t tick, const double truth[3], double est[3]);
/** An external pose (MoCap) of standard deviation stdDev (m) updated the estimator. */
void hostPosExternalPose(double stdDev);

#endif /* PB_HOST_POSITIONING_H */
