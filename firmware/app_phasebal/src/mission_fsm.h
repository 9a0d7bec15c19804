/**
 * @file mission_fsm.h
 * The onboard mission state machine and its failsafes, pure C over a state
 * struct: no RTOS call, no firmware call, so it is unit-tested on the host.
 * app_phasebal.c feeds it the estimate, the ages of the MoCap pose and of the
 * ground heartbeat, |e| and the battery, and carries out what it asks
 * (high-level takeoff, go-to, land; streaming the law or a hover hold).
 *
 *   IDLE -> CONFIGURED -> TAKEOFF -> HOVER -> GOTO_START -> HOLD -> RUN -> LANDING -> IDLE
 *   any airborne state -> ABORT (failsafe or abort command: a landing) -> IDLE
 *
 * The state values are the wire protocol's PB_STATE values (a landed drone
 * reports IDLE, so PB_STATE_LANDED is not used).
 *
 * Failsafes (checked every step in every airborne state, first match wins):
 *  tumbled; battery below the mission minimum or pmIsBatteryLow; ground
 *  heartbeat older than heartbeatTimeoutS; estimate outside the arena box;
 *  MoCap pose older than 2 x mocapTimeoutS (in RUN: older than mocapTimeoutS
 *  first holds position with a hover setpoint, 2 x lands); in RUN,
 *  |e| >= delta (1 + tubeMargin). Each lands (state ABORT) and records the
 *  reason as the last error.
 */
#ifndef MISSION_FSM_H
#define MISSION_FSM_H

#include <stdbool.h>
#include <stdint.h>

/** Mission states (values of the wire protocol's PB_STATE). */
typedef enum {
  PB_FSM_IDLE = 0,
  PB_FSM_CONFIGURED = 1,
  PB_FSM_TAKEOFF = 2,
  PB_FSM_HOVER = 3,
  PB_FSM_GOTO_START = 4,
  PB_FSM_HOLD = 5,
  PB_FSM_RUN = 6,
  PB_FSM_LANDING = 7,
  PB_FSM_ABORT = 9,
} pbFsmState_t;

/** Ground commands (values of PB_CMD). */
typedef enum {
  PB_FSM_CMD_TAKEOFF = 1,
  PB_FSM_CMD_GO_TO_START = 2,
  PB_FSM_CMD_START = 3,
  PB_FSM_CMD_LAND = 4,
  PB_FSM_CMD_ABORT = 5,
  PB_FSM_CMD_HEARTBEAT = 6,
} pbFsmCommand_t;

/** Command results (values of PB_RESULT). */
typedef enum {
  PB_FSM_RESULT_OK = 0,
  PB_FSM_RESULT_NOT_CONFIGURED = 6,
  PB_FSM_RESULT_WRONG_STATE = 7,
  PB_FSM_RESULT_UNSAFE = 8,
} pbFsmResult_t;

/**
 * App error codes: the last error of the status record. Below 64 they are
 * pbStatus_t codes of the law; from 64 configuration checks of the app;
 * from 80 failsafe reasons and link errors.
 */
typedef enum {
  PB_APP_OK = 0,
  PB_APP_ERR_RATE = 64,           /**< law.rate_hz not 1000/k Hz for a whole k of 2..20 ticks (app_phasebal.c) */
  PB_APP_ERR_AGENT_INDEX = 65,    /**< agent index not below N */
  PB_APP_ERR_HEIGHT = 66,         /**< height not inside the arena box (or < 0.2 m) */
  PB_APP_ERR_HEADING_MODE = 67,   /**< heading mode neither yaw nor virtual */
  PB_APP_ERR_ARENA = 68,          /**< arena box empty or not finite */
  PB_APP_ERR_START_ARENA = 69,    /**< start position outside the arena box */
  PB_APP_ERR_START_TUBE = 70,     /**< start pose not inside the tube |e| < delta */
  PB_APP_ERR_LIMITS = 71,         /**< a timeout, margin or battery limit not finite / positive */
  PB_APP_ERR_MOCAP = 80,          /**< MoCap pose too old */
  PB_APP_ERR_HEARTBEAT = 81,      /**< ground heartbeat lost */
  PB_APP_ERR_TUBE = 82,           /**< |e| >= delta (1 + margin) */
  PB_APP_ERR_ARENA_EXIT = 83,     /**< estimate outside the arena box */
  PB_APP_ERR_BATTERY = 84,        /**< battery low */
  PB_APP_ERR_ABORT = 85,          /**< abort command */
  PB_APP_ERR_PEER_SILENT = 86,    /**< a peer is silent (warning: degraded coupling, no landing) */
  PB_APP_ERR_TUMBLED = 87,        /**< supervisor reports tumbled */
  PB_APP_ERR_VERSION = 88,        /**< a message of another protocol version was refused */
  PB_APP_ERR_LAW_STEP = 89,       /**< the law refused a step input (lands) */
  PB_APP_ERR_HL = 90,             /**< a high-level commander call failed */
} pbAppError_t;

/** What the mission fixes for the state machine (from the configuration). */
typedef struct {
  float height;              /**< m, flight height */
  float startX, startY;      /**< m, start position, world frame */
  float startHeading;        /**< rad, start heading */
  float delta;               /**< m, tube half-width */
  float tubeMargin;          /**< failsafe at |e| >= delta (1 + tubeMargin), >= 0 */
  float arenaMin[3];         /**< m, arena box */
  float arenaMax[3];         /**< m */
  float mocapTimeoutS;       /**< s, > 0 */
  float heartbeatTimeoutS;   /**< s, > 0 */
  float batteryMinV;         /**< V, land / refuse takeoff below */
  float takeoffDurationS;    /**< s, HL take-off duration (PB_CFG_TIMING takeoff_s), > 0 */
  float gotoSpeed;           /**< m/s, go-to duration = distance / speed (at least 1 s), > 0 */
  float landDurationS;       /**< s, HL landing duration (PB_CFG_TIMING land_s), > 0 */
} pbFsmLimits_t;

/** What the app measured for one step. */
typedef struct {
  float nowS;                /**< s, monotonic */
  float x, y, z;             /**< m, state estimate */
  float mocapAgeS;           /**< s, age of the last external pose; < 0: never */
  float heartbeatAgeS;       /**< s, age of the last ground heartbeat */
  float eNorm;               /**< m, |e| at the last law step (RUN only) */
  float vbat;                /**< V */
  bool batteryLow;           /**< pmIsBatteryLow() */
  bool trajectoryFinished;   /**< crtpCommanderHighLevelIsTrajectoryFinished() */
  bool flying;               /**< supervisorIsFlying() */
  bool tumbled;              /**< supervisorIsTumbled() */
} pbFsmInput_t;

/** One-shot high-level commander requests of a step. */
typedef enum {
  PB_FSM_ACT_NONE = 0,
  PB_FSM_ACT_TAKEOFF,       /**< HL takeoff to height */
  PB_FSM_ACT_GOTO_START,    /**< HL go-to (startX, startY, height), yaw startHeading */
  PB_FSM_ACT_LAND,          /**< stop streaming, HL land, relax priority (the safe hand-over) */
} pbFsmAction_t;

/** What is streamed at the control rate. */
typedef enum {
  PB_FSM_STREAM_NONE = 0,   /**< nothing: the HL commander flies */
  PB_FSM_STREAM_LAW,        /**< the law's setpoint */
  PB_FSM_STREAM_HOVER,      /**< hold position (MoCap stale) */
} pbFsmStream_t;

typedef struct {
  pbFsmAction_t action;
  pbFsmStream_t stream;
  float gotoDurationS;      /**< s, for PB_FSM_ACT_GOTO_START */
} pbFsmOutput_t;

typedef struct {
  pbFsmState_t state;
  pbFsmLimits_t limits;
  bool configured;
  bool pendingAction;       /**< an action waits for the next step */
  pbFsmAction_t action;
  float enteredS;           /**< s, time the state was entered */
  float lastNowS;
  int32_t lastError;        /**< pbAppError_t or pbStatus_t, 0 if none */
} pbFsm_t;

/** Reset to IDLE, unconfigured, no error. */
void pbFsmInit(pbFsm_t* fsm);

/** Check the state-machine part of a configuration; PB_APP_OK or the offending pbAppError_t. */
int32_t pbFsmCheckLimits(const pbFsmLimits_t* limits);

/**
 * Accept a checked configuration (the law's own check is done by the caller).
 * Allowed on the ground only (IDLE or CONFIGURED).
 * @return PB_FSM_RESULT_OK or PB_FSM_RESULT_WRONG_STATE.
 */
int32_t pbFsmConfigure(pbFsm_t* fsm, const pbFsmLimits_t* limits, float nowS);

/** Record a refused configuration or another error as the last error (state unchanged). */
void pbFsmSetError(pbFsm_t* fsm, int32_t error);

/**
 * Handle a ground command (the heartbeat is the caller's to record).
 * @param detail out: pbAppError_t for UNSAFE, 0 otherwise (may be NULL)
 * @return pbFsmResult_t
 */
int32_t pbFsmCommand(pbFsm_t* fsm, int32_t command, const pbFsmInput_t* in, int32_t* detail);

/** Land now for a reason (failsafe from outside, e.g. a law step error); no-op on the ground. */
void pbFsmFailsafe(pbFsm_t* fsm, int32_t reason, float nowS);

/** One step: transitions, failsafes, and what to do now. */
void pbFsmStep(pbFsm_t* fsm, const pbFsmInput_t* in, pbFsmOutput_t* out);

/** True in the states where the drone is (or may be) in the air. */
bool pbFsmIsAirborne(const pbFsm_t* fsm);

/** Short name of a state ("IDLE", "RUN", ...). */
const char* pbFsmStateName(int32_t state);

#endif /* MISSION_FSM_H */
