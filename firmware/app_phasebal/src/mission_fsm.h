/**
 * @file mission_fsm.h
 * The onboard mission state machine and its failsafes, pure C over a state
 * struct: no RTOS call, no firmware call, so it is unit-tested on the host.
 * app_phasebal.c feeds it the estimate, the position source's verdict
 * (position_source.c: MoCap pose age, or the Lighthouse/Loco estimator
 * variance and system health), the age of the ground heartbeat, |e| of this
 * step's law evaluation, the battery and the supervisor's view, and carries
 * out what it asks (high-level takeoff, go-to, land; streaming the law or a
 * hover hold).
 *
 *   IDLE -> CONFIGURED -> TAKEOFF -> HOVER -> GOTO_START -> HOLD -> RUN -> LANDING -> IDLE
 *   any airborne state -> ABORT (failsafe or abort command: a landing) -> IDLE
 *
 * The state, command, result and error values are the wire protocol's
 * (PB_STATE, PB_CMD, PB_RESULT, PB_LAW_STATUS / PB_APP_CHECK / PB_FAILSAFE /
 * PB_APP_NOTE in protocol/phasebal.xml); mission_link.c ties every one of
 * them to the generated definition with _Static_assert.
 *
 * Time is the firmware's 32-bit millisecond tick; every duration is an
 * unsigned tick difference, so the machine is right across the tick's wrap.
 *
 * Failsafes (checked every step in every airborne state, first match wins):
 *  tumbled; the supervisor no longer lets the drone fly; battery (filtered,
 *  held, see below) or pmIsBatteryLow; ground heartbeat older than
 *  heartbeatTimeoutS (with groundLink OPTIONAL, in RUN: the drone flies on,
 *  noting PB_APP_ERR_GROUND_LOST, unless a peer is silent too, which lands
 *  with PB_APP_ERR_ALONE); estimate outside the arena box; the position
 *  source LOST (positionError: PB_APP_ERR_MOCAP for MoCap, PB_APP_ERR_POSITION
 *  for Lighthouse/Loco; in RUN a HOLD verdict first holds position with a
 *  hover setpoint); in RUN, |e| >= delta + tubeMargin at this step, and
 *  more than runLimitS in RUN. Each lands (state ABORT) and
 *  records the reason as the last error. A drone whose supervisor does not
 *  let it fly (tumbled, locked) is not asked to land: the firmware refuses
 *  the call and its motors are already stopped.
 *
 * While landing (LANDING, ABORT) the failsafes stay armed: the first one to
 * fire during a commanded landing turns it into ABORT with that reason (the
 * descent goes on: a second land call would be refused by the planner); in
 * ABORT the first reason is kept. The descent is the high-level planner's,
 * bounded in time (landDurationS, after which the planner stops the motors),
 * so a MoCap or link loss during it cannot keep the drone in the air.
 *
 * Battery: a first-order filter (time constant PB_FSM_BATTERY_TAU_S) of the
 * measured voltage must stay below batteryMinV for PB_FSM_BATTERY_HOLD_S
 * before the failsafe fires, so a sag under thrust does not land the swarm;
 * the firmware's own low-battery state (pmIsBatteryLow, held 5 s) lands at once.
 */
#ifndef MISSION_FSM_H
#define MISSION_FSM_H

#include <stdbool.h>
#include <stdint.h>

/** Battery filter time constant (s) and how long the filtered voltage must stay low (s). */
#define PB_FSM_BATTERY_TAU_S 1.0f
#define PB_FSM_BATTERY_HOLD_S 2.0f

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
 * pbStatus_t codes of the law (PB_LAW_STATUS); 64..79 configuration checks of
 * the app (PB_APP_CHECK); 80.. failsafe reasons (PB_FAILSAFE) and notes that
 * do not land (PB_APP_NOTE). protocol/phasebal.xml is the definition.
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
  PB_APP_ERR_LIMITS = 71,         /**< a timeout, margin, battery or time limit not finite / positive */
  PB_APP_ERR_LAG = 72,            /**< phasebal.velLag or yawLag outside [0, 1] s */
  PB_APP_ERR_POSITIONING = 73,    /**< positioning limits refused (position_source.c) */
  PB_APP_ERR_MOCAP = 80,          /**< MoCap pose too old */
  PB_APP_ERR_HEARTBEAT = 81,      /**< ground heartbeat lost */
  PB_APP_ERR_TUBE = 82,           /**< |e| >= delta (1 + margin) */
  PB_APP_ERR_ARENA_EXIT = 83,     /**< estimate outside the arena box */
  PB_APP_ERR_BATTERY = 84,        /**< battery low */
  PB_APP_ERR_ABORT = 85,          /**< abort command */
  PB_APP_ERR_PEER_SILENT = 86,    /**< a peer is silent (warning: degraded coupling, no landing) */
  PB_APP_ERR_TUMBLED = 87,        /**< supervisor reports tumbled */
  PB_APP_ERR_VERSION = 88,        /**< a message of another protocol version was refused (note) */
  PB_APP_ERR_LAW_STEP = 89,       /**< the law refused a step input (lands) */
  PB_APP_ERR_HL = 90,             /**< the high-level commander refused a call */
  PB_APP_ERR_RUN_TIME = 91,       /**< longer in RUN than the mission's run limit */
  PB_APP_ERR_SETPOINT = 92,       /**< a setpoint was not finite or out of range (not sent) */
  PB_APP_ERR_CANNOT_FLY = 93,     /**< the supervisor does not let the drone fly (locked, crashed) */
  PB_APP_ERR_POSITION = 94,       /**< Lighthouse/Loco position lost (or not ready for take-off) */
  PB_APP_ERR_ALONE = 95,          /**< ground link optional: no ground and a peer silent in RUN */
  PB_APP_ERR_GROUND_LOST = 96,    /**< ground link optional: heartbeat lost in RUN, flying on (note) */
} pbAppError_t;

/** What losing the ground heartbeat means (values of PB_GROUND_LINK). */
typedef enum {
  PB_FSM_GROUND_LINK_REQUIRED = 0,  /**< land (PB_APP_ERR_HEARTBEAT) */
  PB_FSM_GROUND_LINK_OPTIONAL = 1,  /**< in RUN fly on while position, peers, run limit allow */
} pbFsmGroundLink_t;

/** What the mission fixes for the state machine (from the configuration). */
typedef struct {
  float height;              /**< m, flight height */
  float startX, startY;      /**< m, start position, world frame */
  float startHeading;        /**< rad, start heading */
  float delta;               /**< m, tube half-width */
  float tubeMargin;          /**< m beyond delta: failsafe at |e| >= delta + tubeMargin, >= 0 */
  float arenaMin[3];         /**< m, arena box */
  float arenaMax[3];         /**< m */
  float mocapTimeoutS;       /**< s, > 0 */
  float heartbeatTimeoutS;   /**< s, > 0 */
  float batteryMinV;         /**< V, land / refuse takeoff below */
  float takeoffDurationS;    /**< s, HL take-off duration (PB_CFG_TIMING takeoff_s), > 0 */
  float gotoSpeed;           /**< m/s, go-to duration = distance / speed (at least 1 s), > 0 */
  float landDurationS;       /**< s, HL landing duration (PB_CFG_TIMING land_s), > 0 */
  float runLimitS;           /**< s, longest time in RUN (PB_CFG_TIMING run_limit_s), > 0 */
  int32_t groundLink;        /**< pbFsmGroundLink_t (PB_CFG_POSITIONING ground_link) */
  int32_t positionError;     /**< failsafe code of a LOST position: PB_APP_ERR_MOCAP or _POSITION */
} pbFsmLimits_t;

/** What the app measured for one step. */
typedef struct {
  uint32_t nowMs;            /**< ms, the firmware tick (wraps at 2^32) */
  float x, y, z;             /**< m, state estimate */
  int32_t position;          /**< pbPosVerdict_t of this step (position_source.c) */
  bool positionReady;        /**< pbPosTakeoffOk(): good enough to take off */
  bool peerSilent;           /**< a peer has been silent longer than the app tolerates (RUN) */
  float heartbeatAgeS;       /**< s, age of the last ground heartbeat */
  float eNorm;               /**< m, |e| of this step's law evaluation (RUN only; NaN otherwise) */
  float vbat;                /**< V, pmGetBatteryVoltage() */
  bool batteryLow;           /**< pmIsBatteryLow() */
  bool trajectoryFinished;   /**< crtpCommanderHighLevelIsTrajectoryFinished() */
  bool flying;               /**< supervisorIsFlying() */
  bool tumbled;              /**< supervisorIsTumbled() */
  bool canFly;               /**< supervisorCanFly(): the HL commander accepts calls */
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
  uint32_t enteredMs;       /**< ms tick the state was entered */
  uint32_t lastNowMs;       /**< ms tick of the last step */
  int32_t lastError;        /**< pbAppError_t or pbStatus_t, 0 if none */
  /* Battery filter (kept across missions: it measures the battery, not the flight). */
  bool vbatSeen;            /**< a finite sample has initialised the filter */
  float vbatFiltered;       /**< V */
  bool vbatLowTiming;       /**< the filtered voltage is below the limit since vbatLowSinceMs */
  uint32_t vbatLowSinceMs;  /**< ms tick */
  uint32_t vbatLastMs;      /**< ms tick of the last filter update */
} pbFsm_t;

/** Reset to IDLE, unconfigured, no error. */
void pbFsmInit(pbFsm_t* fsm);

/** Check the state-machine part of a configuration; PB_APP_OK or the offending pbAppError_t. */
int32_t pbFsmCheckLimits(const pbFsmLimits_t* limits);

/**
 * Accept a checked configuration (the law's own check is done by the caller).
 * Allowed on the ground only (IDLE or CONFIGURED). Clears the last error.
 * @return PB_FSM_RESULT_OK or PB_FSM_RESULT_WRONG_STATE.
 */
int32_t pbFsmConfigure(pbFsm_t* fsm, const pbFsmLimits_t* limits, uint32_t nowMs);

/** Record a refused configuration or another error as the last error (state unchanged). */
void pbFsmSetError(pbFsm_t* fsm, int32_t error);

/**
 * Handle a ground command (the heartbeat is the caller's to record).
 * @param detail out: pbAppError_t for UNSAFE, 0 otherwise (may be NULL)
 * @return pbFsmResult_t
 */
int32_t pbFsmCommand(pbFsm_t* fsm, int32_t command, const pbFsmInput_t* in, int32_t* detail);

/**
 * Land now for a reason (a failsafe found outside the machine: a law step or
 * setpoint error, an abort). In a commanded landing the reason turns it into
 * ABORT (no second land call); in ABORT the first reason is kept; on the ground
 * the mission is dropped. The landing is asked for only if in->canFly.
 */
void pbFsmFailsafe(pbFsm_t* fsm, int32_t reason, const pbFsmInput_t* in);

/**
 * The firmware refused the action the last step asked for (its call returned
 * nonzero): a refused take-off leaves the drone on the ground (mission
 * dropped), a refused go-to lands, a refused landing keeps the state (the
 * planner is landing already or the motors are stopped). The last error
 * becomes PB_APP_ERR_HL unless a failsafe reason is already recorded.
 */
void pbFsmActionRefused(pbFsm_t* fsm, pbFsmAction_t action, const pbFsmInput_t* in);

/** One step: transitions, failsafes, and what to do now. */
void pbFsmStep(pbFsm_t* fsm, const pbFsmInput_t* in, pbFsmOutput_t* out);

/** The action a failsafe asked for after this step's pbFsmStep, cleared (PB_FSM_ACT_NONE if none). */
pbFsmAction_t pbFsmTakeAction(pbFsm_t* fsm);

/** True in the states where the drone is (or may be) in the air. */
bool pbFsmIsAirborne(const pbFsm_t* fsm);

/** True for the error codes that land the drone (PB_FAILSAFE). */
bool pbFsmIsFailsafe(int32_t error);

/** Short name of a state ("IDLE", "RUN", ...): the wire's PB_STATE names without the prefix. */
const char* pbFsmStateName(int32_t state);

/** sizeof of pbFsm_t (0), pbFsmLimits_t (1), pbFsmInput_t (2), pbFsmOutput_t (3): layout checks. */
int32_t pbFsmSizeof(int32_t which);

#endif /* MISSION_FSM_H */
