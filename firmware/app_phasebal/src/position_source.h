/**
 * @file position_source.h
 * Is the drone's position good enough to fly the law? One pure decision for
 * the three positioning systems a mission may name (positioning.system),
 * over values the firmware logs (names and meanings of crazyflie-firmware
 * 2026.08): no RTOS call, no firmware call, so it is unit-tested on the host.
 *
 *  MoCap: the age of the last external pose (log locSrvZ.tick, tracked by
 *    the app): HOLD beyond timeoutMs, LOST beyond twice it or before any pose.
 *  Lighthouse, Loco: the drone estimates its own position, so two signals:
 *    - the Kalman estimator's position variance, kalman.varX/varY/varZ (m^2;
 *      note kalman.varPX/PY/PZ are the body-frame *velocity* variances):
 *      std = sqrt of the largest; HOLD above stdMaxM, LOST above twice it;
 *    - the system's own health, bad for longer than timeoutMs: HOLD, twice
 *      it: LOST. Lighthouse: lighthouse.status == 2 ("data sent to the
 *      estimator") and at least minBaseStations bits in lighthouse.bsActive
 *      (base stations with calibration, geometry and sweeps received, updated
 *      every 200 ms). Loco in TWR mode (loco.mode == 1): at least 4 anchors
 *      ranging (bits of ranging.state). Loco TDoA 2/3: the firmware exposes
 *      no health an app can read (ranging.state is never set in TDoA 2 on
 *      2026.08, not at all in TDoA 3, and the TDoA rates are log-by-function
 *      variables, which logGetFloat cannot read): the variance alone decides.
 *
 * The verdict is the mission state machine's: OK flies the law, HOLD streams
 * a hover hold in RUN (the position is doubtful, not yet lost), LOST lands.
 * Take-off needs pbPosTakeoffOk: MoCap a pose younger than timeoutMs; the
 * onboard systems healthy now and std at most half of stdMaxM, so a drone
 * that takes off has twice its margin before the hover hold.
 */
#ifndef POSITION_SOURCE_H
#define POSITION_SOURCE_H

#include <stdbool.h>
#include <stdint.h>

/** Positioning systems (values of the wire protocol's PB_POSITIONING). */
typedef enum {
  PB_POS_SYSTEM_MOCAP = 0,
  PB_POS_SYSTEM_LIGHTHOUSE = 1,
  PB_POS_SYSTEM_LOCO = 2,
} pbPosSystem_t;

/** What the position allows, from best to worst. */
typedef enum {
  PB_POS_OK = 0,    /**< fly the law */
  PB_POS_HOLD = 1,  /**< hold a hover (RUN); doubtful, not lost */
  PB_POS_LOST = 2,  /**< land */
} pbPosVerdict_t;

/** Why a verdict is not OK (bits of pbPos_t.why). */
#define PB_POS_WHY_NEVER 0x01u       /**< no position yet: no MoCap pose ever */
#define PB_POS_WHY_AGE 0x02u         /**< MoCap pose older than the timeout */
#define PB_POS_WHY_STD 0x04u         /**< estimator std. dev. above stdMaxM */
#define PB_POS_WHY_HEALTH 0x08u      /**< system health bad longer than the timeout */
#define PB_POS_WHY_NOT_FINITE 0x10u  /**< a variance not finite or negative */
#define PB_POS_WHY_UNHEALTHY 0x20u   /**< system health bad now (not yet for the timeout) */

/** lighthouse.status value "base station data is sent to the estimator" (lighthouse_core.c). */
#define PB_LH_STATUS_TO_ESTIMATOR 2u
/** loco.mode values (locodeck.h lpsMode_t). */
#define PB_LOCO_MODE_AUTO 0u
#define PB_LOCO_MODE_TWR 1u
#define PB_LOCO_MODE_TDOA2 2u
#define PB_LOCO_MODE_TDOA3 3u
/** Anchors a TWR position needs (3D trilateration). */
#define PB_LOCO_TWR_MIN_ANCHORS 4u
/** Largest std. dev. limit accepted (m): beyond it nothing is checked any more. */
#define PB_POS_STD_MAX_LIMIT_M 10.0f
/** Longest timeout accepted (ms). */
#define PB_POS_TIMEOUT_LIMIT_MS 60000u
/** Most base stations a Lighthouse deck tracks (lighthouse.bsActive is 16 bits). */
#define PB_LH_MAX_BASE_STATIONS 16u

/** Result of pbPosCheckLimits. */
typedef enum {
  PB_POS_LIMITS_OK = 0,
  PB_POS_LIMITS_SYSTEM = 1,         /**< system not one of pbPosSystem_t */
  PB_POS_LIMITS_TIMEOUT = 2,        /**< timeoutMs 0 or above PB_POS_TIMEOUT_LIMIT_MS */
  PB_POS_LIMITS_STD = 3,            /**< stdMaxM not finite, not positive or too large */
  PB_POS_LIMITS_BASE_STATIONS = 4,  /**< Lighthouse: minBaseStations outside 1..16 */
} pbPosLimitsStatus_t;

/** What the mission fixes (PB_CFG_POSITIONING, and safety.mocap_timeout_s for MoCap). */
typedef struct {
  int32_t system;           /**< pbPosSystem_t */
  uint32_t timeoutMs;       /**< MoCap: pose age; onboard: health bad; HOLD beyond, LOST beyond 2x */
  float stdMaxM;            /**< m, onboard systems: HOLD above, LOST above 2x (MoCap: unused) */
  uint8_t minBaseStations;  /**< Lighthouse: active base stations needed (others: unused) */
} pbPosLimits_t;

/** What the app read for one step (the firmware's logs). */
typedef struct {
  uint32_t nowMs;           /**< ms, firmware tick (wraps) */
  float mocapAgeS;          /**< s, age of the last external pose; < 0: never (MoCap only) */
  float varX, varY, varZ;   /**< m^2, kalman.varX / varY / varZ */
  uint16_t bsActive;        /**< lighthouse.bsActive */
  uint8_t lhStatus;         /**< lighthouse.status */
  uint16_t rangingState;    /**< ranging.state */
  uint8_t locoMode;         /**< loco.mode */
} pbPosInput_t;

typedef struct {
  pbPosLimits_t limits;
  bool configured;
  bool unhealthy;           /**< the system's health was bad at the last step */
  uint32_t unhealthySinceMs;
  /* The last step's view, for logs and the ground. */
  uint8_t verdict;          /**< pbPosVerdict_t */
  uint8_t why;              /**< PB_POS_WHY_* bits */
  uint8_t sources;          /**< base stations active / TWR anchors ranging */
  float stdM;               /**< m, estimator std. dev. (onboard systems), NaN if not finite */
} pbPos_t;

/** Check a configuration: PB_POS_LIMITS_OK or the offending field. */
int32_t pbPosCheckLimits(const pbPosLimits_t* limits);

/** Unconfigured: every step is LOST (no mission, no position to trust). */
void pbPosInit(pbPos_t* pos);

/** Accept checked limits (pbPosCheckLimits) and forget the health history. */
int32_t pbPosConfigure(pbPos_t* pos, const pbPosLimits_t* limits);

/** One step: the verdict now (also in pos->verdict, with pos->why). */
int32_t pbPosStep(pbPos_t* pos, const pbPosInput_t* in);

/** After a step: good enough to take off (stricter than OK, see the file comment). */
bool pbPosTakeoffOk(const pbPos_t* pos);

/** Number of set bits of a 16-bit map (base stations, anchors). */
uint8_t pbPosBitCount(uint16_t map);

#endif /* POSITION_SOURCE_H */
