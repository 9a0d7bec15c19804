/**
 * @file app_phasebal.c
 * The Crazyflie app: thin glue between the firmware and the pure modules.
 *
 *  - mission_link: app-channel frames <-> decoded configuration/commands
 *  - mission_fsm:  states, failsafes, what to fly
 *  - phase_law:    the turn rate (once per control period)
 *  - peer_table:   beacons heard, their ages, the TDMA beacon schedule
 *
 * One task (appMain) wakes with vTaskDelayUntil at the control ticks
 * (law.rate_hz, >= 50 Hz, so streamed setpoints are <= 20 ms apart and the
 * commander watchdog never fires) and at this agent's beacon slots. The P2P
 * callback (syslink task) only copies the packet into a ring and returns.
 *
 * Heading modes (law.heading_mode):
 *  yaw     - the paper's: body-frame vx = v, yaw rate = u, heading = estimated yaw
 *  virtual - heading integrated onboard, world-frame velocity v e^{i theta}, yaw held
 *
 * Landing is always: stop streaming, crtpCommanderHighLevelLand, then
 * commanderRelaxPriority (relaxing first would let the stopped HL planner
 * output "motors off"). It is called once per landing: the planner refuses
 * a second land while it lands. When the supervisor has stopped the motors
 * (no land call), the priority is relaxed all the same, once streaming ends.
 *
 * Every setpoint is checked just before commanderSetSetpoint (finite, inside
 * the mission's speed, yaw-rate and height envelope); a bad one is never
 * sent: the drone lands from the last good one (failsafe SETPOINT).
 *
 * Per flight: everything a flight leaves behind (|e|, the turn rate, the
 * phase, the heading integrator) is reset when a mission is accepted and
 * again when RUN starts, and the tube failsafe sees |e| of the very step it
 * judges (the law is evaluated before the state machine's step).
 */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "app.h"
#include "FreeRTOS.h"
#include "task.h"

#include "app_channel.h"
#include "commander.h"
#include "crtp_commander_high_level.h"
#include "log.h"
#include "param.h"
#include "pm.h"
#include "radiolink.h"
#include "supervisor.h"

#define DEBUG_MODULE "PHASEBAL"
#include "debug.h"

#include "mission_fsm.h"
#include "mission_link.h"
#include "pb_math.h"
#include "pb_status.h"
#include "peer_table.h"
#include "position_source.h"
#include "phase_law.h"

/** P2P port of the phase beacons (4 bits). */
#define BEACON_P2P_PORT 0x05u
/** P2P packets buffered between the callback and the app task. */
#define P2P_RING 16u
/** App-channel packets handled per control step at most. */
#define APPCHANNEL_PER_STEP 8
/** Status frames to the ground every this many ms. */
#define STATUS_PERIOD_MS 250u
/** Range of phasebal.velLag and phasebal.yawLag (s): a write outside it does not stick. */
#define LAG_MIN_S 0.0f
#define LAG_MAX_S 1.0f
/** Headroom of the setpoint envelope over what the law can command (rounding). */
#define SETPOINT_HEADROOM 1.01f
/** Largest |yaw| of an absolute yaw setpoint (deg). */
#define SETPOINT_YAW_MAX_DEG 360.0f
/** Control period before a mission sets one (and while idle), ms. */
#define IDLE_PERIOD_MS 20u
/** The control period is a whole number of 1 ms FreeRTOS ticks, from
 *  CONTROL_PERIOD_MIN_MS to CONTROL_PERIOD_MAX_MS: law.rate_hz = 1000 / k Hz
 *  for whole k in 2..20 (500 Hz down to 50 Hz). A whole number of ticks keeps
 *  the sampling uniform and the law's period (1 / rate_hz, which the virtual
 *  heading integrates with) the period that is flown; a truncated period ran
 *  400 Hz at 500 Hz and 600 Hz at 1 kHz. 20 ms keeps the streamed setpoints
 *  well inside the commander's 500 ms watchdog; 2 ms leaves the app task
 *  (priority 1) a tick for its beacons and the app channel between steps.
 *  The ground refuses other rates at load with the same rule
 *  (ground/phasebal/flight/config.py). */
#define CONTROL_PERIOD_MIN_MS 2u
#define CONTROL_PERIOD_MAX_MS 20u
/** ms, how far 1000 / rate_hz may be from a whole tick (float rounding of e.g. 333.333 Hz). */
#define CONTROL_PERIOD_TOLERANCE_MS 0.0001f
/** Landing duration when no mission set one (s): a landing requested before any
 *  configuration was accepted (the mission's PB_CFG_TIMING land_s otherwise). */
#define LAND_DURATION_UNCONFIGURED_S 2.5f
#define RAD_TO_DEG 57.29577951308232f
#define DEG_TO_RAD 0.017453292519943295f
/** Controller / estimator values the mission needs (stabilizer.controller PID, estimator Kalman). */
#define CONTROLLER_PID 1
#define ESTIMATOR_KALMAN 2
/** law.heading_mode values, as PB_HEADING_MODE on the wire. */
#define HEADING_MODE_YAW 0
#define HEADING_MODE_VIRTUAL 1

/** A beacon packet between the P2P callback and the app task. */
typedef struct {
  uint8_t size;
  uint8_t data[P2P_MAX_DATA_SIZE];
  uint32_t tick;
} p2pSlot_t;

/** The beacons heard: the P2P callback (syslink task) writes head, the app task tail. */
typedef struct {
  p2pSlot_t slot[P2P_RING];
  volatile uint32_t head;
  volatile uint32_t tail;
  volatile uint32_t overflow;  /* packets dropped on a full ring */
} beaconRing_t;

/** The firmware logs and params the app reads, looked up once in appMain. */
typedef struct {
  logVarId_t x, y, z, yaw;  /* stateEstimate (m, m, m, deg) */
  logVarId_t poseTick;      /* locSrvZ.tick */
  /* The position source's logs (position_source.h): estimator variance,
   * Lighthouse and Loco health. Any one missing reads as "no position". */
  logVarId_t varX, varY, varZ, bsActive, lhStatus, ranging, locoMode;
  paramVarId_t controller, estimator;  /* stabilizer.controller, stabilizer.estimator */
} firmwareIds_t;

/** The age of the last MoCap pose: locSrvZ.tick (uint16) tracked into a 32-bit tick. */
typedef struct {
  bool seen;        /* a pose arrived since boot */
  uint16_t tick16;  /* locSrvZ.tick last read */
  uint32_t tick;    /* its 32-bit tick */
  bool fresh;       /* last pose younger than the MoCap timeout */
} mocapAge_t;

/** The last law step flown (|e|: the last one evaluated): what the phasebal logs,
 *  the status frame and the beacons report. Reset per flight. */
typedef struct {
  float phase;      /* rad, own curve phase at the measured pose (phasebal.psi) */
  float u;          /* rad/s, turn rate (phasebal.u) */
  float eNorm;      /* m, |e| (phasebal.e) */
  float theta;      /* rad, heading the law used (phasebal.theta) */
  uint32_t tick;    /* ms, tick of that step (phasebal.lawTick) */
  float zeta;       /* the step's zeta: the beacon extrapolates the phase with it */
  bool inTube;
  bool saturated;
} lawStep_t;

/** RUN's own state, set up when RUN starts. */
typedef struct {
  bool active;           /* the per-run state has been set up */
  bool firstStep;        /* no law step flown yet: no turn-rate derivative */
  float virtualTheta;    /* rad, the virtual heading */
  float yawHoldDeg;      /* deg, the yaw held in virtual mode */
  float uApplied;        /* rad/s, the turn rate last flown */
  pbLawMemory_t memory;  /* the law's record of the turn rates it commanded this run */
  pbLawMemory_t trial;   /* this step's candidate memory (here, not on the stack: 136 B) */
} runState_t;

/** What the phasebal status log and params report, written once per control step. */
typedef struct {
  uint8_t state;       /* PB_STATE (phasebal.state) */
  uint8_t peers;       /* peers heard within the peer timeout (phasebal.npeers) */
  uint8_t lastErr;     /* phasebal.lastErr */
  uint8_t loss;        /* %, beacons lost over the last second (phasebal.loss) */
  uint8_t position;    /* position verdict | why << 2 (phasebal.pos) */
  float positionStd;   /* m (phasebal.posStd) */
  uint32_t record;     /* state | lastErr << 8 | npeers << 16 | loss << 24 (phasebal.status) */
  uint16_t missionId;  /* accepted mission, 0 if none (phasebal.missionId) */
} statusReport_t;

/* --- state (firmware style: static, one instance) ------------------------- */
/* The app's state; its logs and params point into it (see the bottom). Zero at
 * boot (.bss): an initialiser would put all 9 KB of it into flash (.data). */
static struct {
  pbFsm_t fsm;
  pbLaw_t law;
  pbMissionLink_t link;
  pbMissionConfig_t mission;
  bool haveMission;
  uint32_t periodMs;        /* control period (ms): IDLE_PERIOD_MS until a mission sets one */
  uint32_t heartbeatTick;   /* tick of the last PB_CMD_HEARTBEAT */
  uint32_t lastStatusTick;  /* tick of the last status frame */
  pbPeerTable_t peerTable;
  pbPeer_t peerList[PB_MAX_AGENTS];
  pbPos_t position;         /* the position source's verdict */
  mocapAge_t mocap;
  beaconRing_t beacons;
  firmwareIds_t ids;
  lawStep_t lastStep;
  runState_t run;
  statusReport_t report;
  uint8_t abortRequest;     /* phasebal.abort: 1 = land from any state (the param task writes it) */
  bool estimateFinite;      /* this step's x, y, z and yaw estimates are all finite */
} app;

/** A lag param (s) and the checked copy the control step uses. The param
 *  variable can briefly hold a refused write (the param task writes it before
 *  it calls the callback): only `kept`, which the callback updates, is flown. */
typedef struct {
  float value;       /* s, the param variable */
  float kept;        /* s, the last value in range */
  bool ok;           /* false: the stored value is out of range, missions are refused */
  paramVarId_t id;   /* invalid until appMain looks it up: a write refused before that is
                      * put back without the client notification */
  const char* name;  /* the param's name in group phasebal */
} lagParam_t;

/* The persistent lag params keep their defaults here, apart from `app`: a stored
 * value replaces them at boot, before appMain runs. */
static struct {
  /* time constant of the velocity loop the lead term compensates (PID: ~0.2 s) */
  lagParam_t velocity;
  /* time constant of the yaw-rate response the yaw-mode lead compensates */
  lagParam_t yawRate;
  bool restoring;  /* a refused write is being put back (its callback comes round again) */
} lags = {
    .velocity = {.value = 0.2f, .kept = 0.2f, .ok = true, .id = {0xffffu, 0xffffu}, .name = "velLag"},
    .yawRate = {.value = 0.1f, .kept = 0.1f, .ok = true, .id = {0xffffu, 0xffffu}, .name = "yawLag"},
};

/* P2P callback, syslink task: copy and return. */
static void p2pReceive(P2PPacket* p) {
  if (p == 0 || p->port != BEACON_P2P_PORT || p->size == 0u || p->size > PB_LINK_MAX_FRAME) {
    return;
  }
  const uint32_t head = app.beacons.head;
  if (head - app.beacons.tail >= P2P_RING) {
    app.beacons.overflow++;
    return;
  }
  p2pSlot_t* slot = &app.beacons.slot[head % P2P_RING];
  slot->size = p->size;
  memcpy(slot->data, p->data, p->size);
  slot->tick = xTaskGetTickCount();
  __sync_synchronize();
  app.beacons.head = head + 1u;
}

/* Param callback (param task): only raise a flag for the app task. */
static void abortRequested(void) {
  /* handled in the control step */
}

static bool lagInRange(float lag) {
  return pbIsFinite(lag) && lag >= LAG_MIN_S && lag <= LAG_MAX_S;
}

/* A lag as integer milliseconds for the console (%f would need double
 * arithmetic, and the firmware's eprintf converts floats through int);
 * false if it has no such form (non-finite or huge). */
static bool lagMs(float v, int* ms) {
  if (!(pbIsFinite(v) && fabsf(v) < 1e6f)) {
    return false;
  }
  *ms = (int)(v * 1000.0f);
  return true;
}

/* A lag param was written (param task, after the value was stored and the
 * write answered): keep it if it is in range, else put the previous value
 * back and tell the client (paramSetFloat sends the value-updated
 * notification, so cflib's cache shows what the drone really holds). */
static void lagChanged(lagParam_t* lag) {
  if (lags.restoring) {
    return;
  }
  const float v = lag->value;
  if (lagInRange(v)) {
    lag->kept = v;
    lag->ok = true;
    return;
  }
  const char* name = lag->name;
  int vMs = 0;
  int keptMs = 0;
  if (!lagMs(lag->kept, &keptMs)) {
    DEBUG_PRINT("phasebal.%s: refused, must be finite in [0, 1] s; keeping the invalid stored "
                "value (missions stay refused)\n", name);
  } else if (lagMs(v, &vMs)) {
    DEBUG_PRINT("phasebal.%s: refused %d ms, must be finite in [0, 1] s; keeping %d ms\n", name, vMs,
                keptMs);
  } else {
    DEBUG_PRINT("phasebal.%s: refused a non-finite or huge value, must be finite in [0, 1] s; "
                "keeping %d ms\n", name, keptMs);
  }
  lags.restoring = true;
  lag->value = lag->kept;
  if (PARAM_VARID_IS_VALID(lag->id)) {
    paramSetFloat(lag->id, lag->kept);
  }
  lags.restoring = false;
}

static void velLagChanged(void) {
  lagChanged(&lags.velocity);
}

static void yawLagChanged(void) {
  lagChanged(&lags.yawRate);
}

/* At boot a persistent value comes from storage without the callback: check
 * it once. An invalid one stays (the drone reports what it holds) and every
 * mission is refused (PB_APP_ERR_LAG) until a valid value is written. */
static void checkStoredLag(lagParam_t* lag) {
  lag->kept = lag->value;
  lag->ok = lagInRange(lag->value);
  if (!lag->ok) {
    int ms = 0;
    if (lagMs(lag->value, &ms)) {
      DEBUG_PRINT("phasebal.%s: stored %d ms is outside [0, 1] s: missions are refused until a "
                  "valid value is written\n", lag->name, ms);
    } else {
      DEBUG_PRINT("phasebal.%s: the stored value is not finite: missions are refused until a "
                  "valid value is written\n", lag->name);
    }
  }
}

static void drainBeacons(void) {
  for (uint32_t n = 0; n < P2P_RING && app.beacons.tail != app.beacons.head; n++) {
    const p2pSlot_t* slot = &app.beacons.slot[app.beacons.tail % P2P_RING];
    pbLinkBeacon_t beacon;
    if (app.haveMission && pbLinkDecodeBeacon(slot->data, slot->size, &beacon) &&
        beacon.missionId == app.mission.missionId) {
      /* Every beacon aligns the schedule; only phases of running peers count. */
      (void)pbPeerTableRecord(&app.peerTable, beacon.sender, beacon.phase, beacon.state == PB_FSM_RUN,
                              beacon.seq, slot->tick);
    }
    __sync_synchronize();
    app.beacons.tail = app.beacons.tail + 1u;
  }
}

static float readLogFloat(logVarId_t id) {
  return logVarIdIsValid(id) ? logGetFloat(id) : NAN;
}

static uint32_t readLogUint(logVarId_t id) {
  return logVarIdIsValid(id) ? (uint32_t)logGetUint(id) : 0u;
}

/* MoCap pose age (s, < 0: never): locSrvZ.tick is the uint16 tick of the last
 * external pose, tracked into a 32-bit tick so the age survives the 65 s wrap. */
static float mocapAge(uint32_t now) {
  const uint16_t tick16 = (uint16_t)logGetUint(app.ids.poseTick);
  if (tick16 != app.mocap.tick16) {
    app.mocap.tick16 = tick16;
    app.mocap.tick = now - (uint16_t)((uint16_t)now - tick16);
    app.mocap.seen = true;
  }
  return app.mocap.seen ? (float)(now - app.mocap.tick) * 0.001f : -1.0f;
}

/* This step's position verdict (position_source.c) into the state machine's input. */
static void readPosition(uint32_t now, pbFsmInput_t* in) {
  pbPosInput_t pin;
  memset(&pin, 0, sizeof(pin));
  pin.nowMs = now;
  pin.mocapAgeS = mocapAge(now);
  pin.varX = readLogFloat(app.ids.varX);
  pin.varY = readLogFloat(app.ids.varY);
  pin.varZ = readLogFloat(app.ids.varZ);
  pin.bsActive = (uint16_t)readLogUint(app.ids.bsActive);
  pin.lhStatus = (uint8_t)readLogUint(app.ids.lhStatus);
  pin.rangingState = (uint16_t)readLogUint(app.ids.ranging);
  pin.locoMode = (uint8_t)readLogUint(app.ids.locoMode);
  app.mocap.fresh = pin.mocapAgeS >= 0.0f && pin.mocapAgeS <= app.fsm.limits.mocapTimeoutS;
  in->position = pbPosStep(&app.position, &pin);
  in->positionReady = pbPosTakeoffOk(&app.position);
  app.report.position = (uint8_t)(app.position.verdict | (uint8_t)(app.position.why << 2));
  app.report.positionStd = app.position.stdM;
}

static uint8_t agentFlags(const pbFsmInput_t* in) {
  uint8_t flags = 0;
  if (app.lastStep.inTube) {
    flags |= PB_AGENT_FLAG_IN_TUBE;
  }
  if (app.lastStep.saturated) {
    flags |= PB_AGENT_FLAG_SATURATED;
  }
  if (app.mocap.fresh) {
    flags |= PB_AGENT_FLAG_MOCAP_FRESH;
  }
  if (app.position.verdict == PB_POS_OK) {
    flags |= PB_AGENT_FLAG_POSITION_OK;
  }
  if (in->batteryLow) {
    flags |= PB_AGENT_FLAG_BATTERY_LOW;
  }
  return flags;
}

static void sendBeacon(uint8_t flags) {
  static P2PPacket packet;
  pbLinkBeacon_t beacon;
  /* Report the phase at the send instant: the slot comes up to one control
   * period after the law step, and the receiver only knows the age from here. */
  float phase = app.lastStep.phase;
  if (app.fsm.state == PB_FSM_RUN) {
    const float since = (float)(xTaskGetTickCount() - app.lastStep.tick) * 0.001f;
    phase = pbWrapTwoPi(app.lastStep.phase + app.law.omegaNominal * (1.0f + app.lastStep.zeta) * since);
  }
  beacon.phase = phase;
  beacon.missionId = app.mission.missionId;
  beacon.sender = (uint8_t)app.mission.agentIndex;
  beacon.state = (uint8_t)app.fsm.state;
  beacon.flags = flags;
  beacon.seq = 0;
  const size_t len = pbLinkEncodeBeacon(&app.link, &beacon, packet.data);
  if (len > 0u) {
    packet.port = BEACON_P2P_PORT;
    packet.size = (uint8_t)len;
    (void)radiolinkSendP2PPacketBroadcast(&packet);
  }
}

static void sendFrame(uint8_t* frame, size_t len) {
  if (len > 0u) {
    (void)appchannelSendDataPacket(frame, len);
  }
}

/* The control period (ms, whole ticks) of law.rate_hz, or 0 when the app does
 * not run that rate (NaN and infinities included). */
static uint32_t controlPeriodMs(float rateHz) {
  if (!(rateHz > 0.0f && rateHz < 1.0e6f)) {
    return 0u;
  }
  const float exact = 1000.0f / rateHz;
  if (!(exact > (float)CONTROL_PERIOD_MIN_MS - 0.5f && exact < (float)CONTROL_PERIOD_MAX_MS + 0.5f)) {
    return 0u;
  }
  const uint32_t whole = (uint32_t)(exact + 0.5f);
  if (fabsf(exact - (float)whole) > CONTROL_PERIOD_TOLERANCE_MS) {
    return 0u;
  }
  return whole;
}

/* Nothing of the last flight reaches the next: telemetry, turn rate, phase,
 * flags, heading integrator, a pending abort. */
static void resetFlight(uint32_t now) {
  app.lastStep.phase = 0.0f;
  app.lastStep.u = 0.0f;
  app.lastStep.eNorm = 0.0f;
  app.lastStep.theta = 0.0f;
  app.run.uApplied = 0.0f;
  pbLawMemoryReset(&app.run.memory);
  app.lastStep.zeta = 0.0f;
  app.lastStep.tick = now;
  app.lastStep.inTube = false;
  app.lastStep.saturated = false;
  app.run.active = false;
  app.run.firstStep = true;
  app.abortRequest = 0;
}

/* Mission configuration -> law + state machine, every field checked. */
static int32_t acceptMission(const pbMissionConfig_t* cfg, uint32_t nowMs) {
  if (pbFsmIsAirborne(&app.fsm)) {
    return -1;
  }
  /* A rate the app cannot run is refused as such, before the law's own limits. */
  const uint32_t period = controlPeriodMs(cfg->law.rateHz);
  if (period == 0u) {
    return PB_APP_ERR_RATE;
  }
  /* Static: a law with its tables is 2.7 KB, more than the app task's stack. */
  static pbLaw_t candidate;
  int32_t status = pbLawInit(&candidate, &cfg->law);
  if (status != PB_OK) {
    return status;
  }
  if (cfg->agentIndex < 0 || cfg->agentIndex >= cfg->law.nAgents) {
    return PB_APP_ERR_AGENT_INDEX;
  }
  if (cfg->headingMode != HEADING_MODE_YAW && cfg->headingMode != HEADING_MODE_VIRTUAL) {
    return PB_APP_ERR_HEADING_MODE;
  }
  if (!lags.velocity.ok || !lags.yawRate.ok || !lagInRange(lags.velocity.kept) ||
      !lagInRange(lags.yawRate.kept)) {
    return PB_APP_ERR_LAG;
  }
  pbFsmLimits_t limits;
  memset(&limits, 0, sizeof(limits));
  limits.height = cfg->height;
  limits.startX = cfg->startX;
  limits.startY = cfg->startY;
  limits.startHeading = cfg->startHeading;
  limits.delta = cfg->law.delta;
  limits.tubeMargin = cfg->tubeMargin; /* m beyond delta, on the wire and in the state machine */
  for (int32_t i = 0; i < 3; i++) {
    limits.arenaMin[i] = cfg->arenaMin[i];
    limits.arenaMax[i] = cfg->arenaMax[i];
  }
  limits.mocapTimeoutS = (float)cfg->mocapTimeoutMs * 0.001f;
  limits.heartbeatTimeoutS = (float)cfg->heartbeatTimeoutMs * 0.001f;
  limits.batteryMinV = cfg->batteryMinV;
  limits.takeoffDurationS = cfg->takeoffDurationS;
  limits.gotoSpeed = cfg->gotoSpeed;
  limits.landDurationS = cfg->landDurationS;
  limits.runLimitS = cfg->runLimitS;
  limits.groundLink = cfg->groundLink;
  /* MoCap keeps its pose-age timeout; Lighthouse and Loco get their own bounds. */
  pbPosLimits_t posLimits;
  memset(&posLimits, 0, sizeof(posLimits));
  posLimits.system = cfg->positioningSystem;
  posLimits.timeoutMs = cfg->positioningSystem == PB_POS_SYSTEM_MOCAP ? cfg->mocapTimeoutMs
                                                                      : cfg->healthTimeoutMs;
  posLimits.stdMaxM = cfg->positionStdMaxM;
  posLimits.minBaseStations = (uint8_t)cfg->minBaseStations;
  limits.positionError =
      cfg->positioningSystem == PB_POS_SYSTEM_MOCAP ? PB_APP_ERR_MOCAP : PB_APP_ERR_POSITION;
  if (pbPosCheckLimits(&posLimits) != PB_POS_LIMITS_OK ||
      (cfg->groundLink != PB_FSM_GROUND_LINK_REQUIRED && cfg->groundLink != PB_FSM_GROUND_LINK_OPTIONAL)) {
    return PB_APP_ERR_POSITIONING;
  }
  status = pbFsmCheckLimits(&limits);
  if (status != PB_APP_OK) {
    return status;
  }
  const pbPose_t start = {cfg->startX, cfg->startY, cfg->startHeading};
  if (!(pbLawTubeError(&candidate, &start) < cfg->law.delta)) {
    return PB_APP_ERR_START_TUBE;
  }
  if (pbFsmConfigure(&app.fsm, &limits, nowMs) != PB_FSM_RESULT_OK) {
    return -1;
  }
  (void)pbPosConfigure(&app.position, &posLimits); /* checked above */
  app.law = candidate;
  app.mission = *cfg;
  app.haveMission = true;
  app.periodMs = period;
  const uint32_t now = xTaskGetTickCount();
  (void)pbPeerTableInit(&app.peerTable, cfg->law.nAgents, cfg->agentIndex, now);
  pbLinkSetAgent(&app.link, cfg->agentIndex);
  app.heartbeatTick = now;
  resetFlight(now);
  /* velocity_body needs the PID controller; MoCap yaw needs the Kalman estimator. */
  if (PARAM_VARID_IS_VALID(app.ids.controller)) {
    paramSetInt(app.ids.controller, CONTROLLER_PID);
  }
  if (PARAM_VARID_IS_VALID(app.ids.estimator)) {
    paramSetInt(app.ids.estimator, ESTIMATOR_KALMAN);
  }
  DEBUG_PRINT("mission %u accepted: agent %d of %d, %s heading\n", (unsigned)cfg->missionId,
              (int)cfg->agentIndex, (int)cfg->law.nAgents,
              cfg->headingMode == HEADING_MODE_YAW ? "yaw" : "virtual");
  return PB_OK;
}

static void readInputs(uint32_t now, pbFsmInput_t* in) {
  memset(in, 0, sizeof(*in));
  in->nowMs = now;
  in->x = logGetFloat(app.ids.x);
  in->y = logGetFloat(app.ids.y);
  in->z = logGetFloat(app.ids.z);
  readPosition(now, in);
  /* A non-finite estimate is no position to take off on: a NaN pose stays in the
   * Kalman filter until it is reset, and the take-off would keep its NaN yaw. */
  app.estimateFinite = pbIsFinite(in->x) && pbIsFinite(in->y) && pbIsFinite(in->z) &&
                       pbIsFinite(logGetFloat(app.ids.yaw));
  if (!app.estimateFinite) {
    in->positionReady = false;
  }
  in->heartbeatAgeS = (float)(now - app.heartbeatTick) * 0.001f;
  in->eNorm = NAN; /* set in RUN from this step's law evaluation */
  in->vbat = pmGetBatteryVoltage();
  in->batteryLow = pmIsBatteryLow();
  in->trajectoryFinished = crtpCommanderHighLevelIsTrajectoryFinished();
  in->flying = supervisorIsFlying();
  in->tumbled = supervisorIsTumbled();
  in->canFly = supervisorCanFly();
}

static void handleGround(uint32_t now, const pbFsmInput_t* in) {
  static uint8_t rx[APPCHANNEL_MTU];
  static uint8_t tx[PB_LINK_MAX_FRAME];
  for (int32_t n = 0; n < APPCHANNEL_PER_STEP; n++) {
    const size_t len = appchannelReceiveDataPacket(rx, sizeof(rx), 0);
    if (len == 0u) {
      return;
    }
    pbLinkEvent_t ev;
    pbLinkHandleGround(&app.link, rx, len, &ev);
    switch (ev.kind) {
      case PB_LINK_EVENT_HELLO:
        if (ev.peerVersion != PB_PROTOCOL_VERSION) {
          pbFsmSetError(&app.fsm, PB_APP_ERR_VERSION);
        }
        sendFrame(tx, pbLinkEncodeHelloReply(&app.link, ev.peerVersion, tx));
        break;
      case PB_LINK_EVENT_COMMAND_REFUSED:
        pbFsmSetError(&app.fsm, PB_APP_ERR_VERSION);
        sendFrame(tx, pbLinkEncodeCommandAck(&app.link, app.haveMission ? app.mission.missionId : 0u,
                                             ev.command, PB_RESULT_VERSION_MISMATCH, PB_PROTOCOL_VERSION,
                                             (uint8_t)app.fsm.state, ev.seq, tx));
        break;
      case PB_LINK_EVENT_FOREIGN:
        pbFsmSetError(&app.fsm, PB_APP_ERR_VERSION);
        break;
      case PB_LINK_EVENT_COMMAND: {
        uint8_t result;
        int32_t detail = 0;
        if (ev.command != PB_CMD_ABORT && (!app.haveMission || ev.missionId != app.mission.missionId)) {
          result = app.haveMission ? PB_RESULT_WRONG_MISSION : PB_RESULT_NOT_CONFIGURED;
        } else {
          /* Only a heartbeat says the ground is alive: a ground that lost this drone
           * stops them and keeps sending LAND, and the drone must then take its
           * heartbeat failsafe even if it hears those LANDs. */
          if (ev.command == PB_CMD_HEARTBEAT) {
            app.heartbeatTick = now;
          }
          result = (uint8_t)pbFsmCommand(&app.fsm, ev.command, in, &detail);
          if (ev.command == PB_CMD_TAKEOFF && result == PB_RESULT_UNSAFE && !app.estimateFinite) {
            DEBUG_PRINT("take-off refused: state estimate not finite (reset the estimator)\n");
          }
        }
        sendFrame(tx, pbLinkEncodeCommandAck(&app.link, app.haveMission ? app.mission.missionId : 0u,
                                             ev.command, result, (uint8_t)detail, (uint8_t)app.fsm.state,
                                             ev.seq, tx));
        break;
      }
      case PB_LINK_EVENT_CONFIG: {
        const int32_t status = acceptMission(&ev.config, now);
        uint8_t result = PB_RESULT_OK;
        uint8_t detail = 0;
        if (status == -1) {
          result = PB_RESULT_WRONG_STATE;
        } else if (status != PB_OK) {
          result = PB_RESULT_CONFIG_INVALID;
          detail = (uint8_t)status;
          pbFsmSetError(&app.fsm, status);
        }
        sendFrame(tx, pbLinkEncodeConfigAck(&app.link, ev.crc, ev.missionId, result, detail, tx));
        break;
      }
      case PB_LINK_EVENT_CONFIG_REFUSED:
        sendFrame(tx, pbLinkEncodeConfigAck(&app.link, ev.crc, ev.missionId, ev.result, ev.detail, tx));
        break;
      default:
        break;
    }
  }
}

/* Safe hand-over to the HL planner (docs/FIRMWARE_FACTS.md): the caller has already
 * stopped streaming; land first, relax the priority last. The duration is the
 * mission's (checked > 0 by pbFsmCheckLimits when it was accepted). Called
 * once per landing (the state machine asks once; the planner would refuse a
 * second call while it lands). */
static void landNow(const pbFsmInput_t* in) {
  const float duration = (app.fsm.limits.landDurationS > 0.0f) ? app.fsm.limits.landDurationS
                                                           : LAND_DURATION_UNCONFIGURED_S;
  if (crtpCommanderHighLevelLand(0.0f, duration) != 0) {
    pbFsmActionRefused(&app.fsm, PB_FSM_ACT_LAND, in);
  }
  commanderRelaxPriority();
}

/* Streaming has ended without a landing (the supervisor stopped the motors:
 * tumbled, disarmed): hand the commander back all the same. Left at EXTRX, the
 * last streamed setpoint stays the commander's, and the controller flies it
 * again as soon as the supervisor lets the drone fly (a re-arm, a crash
 * recovered), while every high-level setpoint of the next flight is ignored.
 * Relaxed, the stopped planner holds the motors off. A landing relaxes in
 * landNow, after its land call, in the same step: nothing to do then. */
static void releaseCommander(void) {
  if (commanderGetActivePriority() > COMMANDER_PRIORITY_HIGHLEVEL) {
    commanderRelaxPriority();
  }
}

/* The envelope of what the law can command: speed v sqrt(1 + (u_max tau)^2)
 * with tau at most LAG_MAX_S, yaw rate u + lead with both bounded by u_max,
 * height inside the arena box. A setpoint outside it, or not finite, is a bug
 * or bad data: it must not fly. */
static bool setpointSafe(const setpoint_t* sp) {
  const float uLag = app.law.config.uMax * LAG_MAX_S;
  const float vMax = app.law.config.speed * sqrtf(1.0f + uLag * uLag);
  const float v2 = sp->velocity.x * sp->velocity.x + sp->velocity.y * sp->velocity.y;
  const float yawRateMaxDeg = 2.0f * app.law.config.uMax * RAD_TO_DEG;
  return pbIsFinite(sp->position.z) && pbIsFinite(sp->velocity.x) && pbIsFinite(sp->velocity.y) &&
         pbIsFinite(sp->attitudeRate.yaw) && pbIsFinite(sp->attitude.yaw) &&
         sp->position.z >= app.fsm.limits.arenaMin[2] && sp->position.z <= app.fsm.limits.arenaMax[2] &&
         v2 <= vMax * vMax * (SETPOINT_HEADROOM * SETPOINT_HEADROOM) &&
         fabsf(sp->attitudeRate.yaw) <= yawRateMaxDeg * SETPOINT_HEADROOM &&
         fabsf(sp->attitude.yaw) <= SETPOINT_YAW_MAX_DEG;
}

/* The one place a setpoint leaves the app. */
static void sendSetpoint(setpoint_t* sp, const pbFsmInput_t* in) {
  if (!setpointSafe(sp)) {
    DEBUG_PRINT("setpoint not finite or out of range: not sent, landing\n");
    pbFsmFailsafe(&app.fsm, PB_APP_ERR_SETPOINT, in);
    return;
  }
  commanderSetSetpoint(sp, COMMANDER_PRIORITY_EXTRX);
}

static void streamHover(const pbFsmInput_t* in) {
  setpoint_t sp;
  memset(&sp, 0, sizeof(sp));
  sp.mode.x = modeVelocity;
  sp.mode.y = modeVelocity;
  sp.mode.z = modeAbs;
  sp.mode.yaw = modeVelocity;
  sp.position.z = app.fsm.limits.height;
  sp.velocity_body = false;
  sendSetpoint(&sp, in);
}

/* RUN starts: the per-run state (heading integrator, held yaw, turn rate). */
static void startRun(void) {
  app.run.virtualTheta = app.mission.startHeading;
  app.run.yawHoldDeg = logGetFloat(app.ids.yaw);
  app.run.uApplied = 0.0f;
  pbLawMemoryReset(&app.run.memory);
  app.run.firstStep = true;
  app.run.active = true;
}

/* This step's law evaluation (no setpoint yet); false (and the failsafe) if
 * the law refused its input. */
static bool evaluateLaw(const pbFsmInput_t* in, pbPose_t* pose, pbLawOutput_t* out) {
  const float yawRad = logGetFloat(app.ids.yaw) * DEG_TO_RAD;
  const float theta = (app.mission.headingMode == HEADING_MODE_YAW) ? yawRad : app.run.virtualTheta;
  pose->x = in->x;
  pose->y = in->y;
  pose->theta = pbWrapPi(theta); /* NaN for a NaN heading: the law refuses it */
  const int32_t nPeers = pbPeerTableFill(&app.peerTable, xTaskGetTickCount(), app.peerList);
  /* On a copy of the law's memory: it becomes the memory only if this step's
   * turn rate is flown (a hover hold or a refused setpoint flies none). */
  app.run.trial = app.run.memory;
  const int32_t status = pbLawStep(&app.law, &app.run.trial, pose, app.peerList, nPeers, out);
  if (status != PB_OK) {
    DEBUG_PRINT("law step refused: %s (%d), landing\n", pbStatusField(status), (int)status);
    pbFsmFailsafe(&app.fsm, PB_APP_ERR_LAW_STEP, in);
    return false;
  }
  if (pbIsFinite(out->eNorm)) {
    app.lastStep.eNorm = out->eNorm;
  }
  return true;
}

static void streamLaw(const pbFsmInput_t* in, const pbPose_t* pose, const pbLawOutput_t* out) {
  const float v = app.law.config.speed;
  setpoint_t sp;
  memset(&sp, 0, sizeof(sp));
  sp.mode.x = modeVelocity;
  sp.mode.y = modeVelocity;
  sp.mode.z = modeAbs;
  sp.position.z = app.fsm.limits.height;
  const float velLag = lags.velocity.kept;
  float nextTheta = app.run.virtualTheta;
  if (app.mission.headingMode == HEADING_MODE_YAW) {
    /* The heading is the estimated yaw, which follows the commanded yaw rate
     * through a first-order lag: commanding u + tau du/dt makes the yaw rate
     * itself follow u (on an ellipse u varies, and the lag would otherwise
     * leave a phase residual). The lead is bounded by u_max, and absent on
     * the first step of a run, where u jumps from the hover's 0. */
    float lead =
        app.run.firstStep ? 0.0f : lags.yawRate.kept * (out->u - app.run.uApplied) / app.law.period;
    const float leadMax = app.law.config.uMax;
    lead = (lead > leadMax) ? leadMax : ((lead < -leadMax) ? -leadMax : lead);
    sp.mode.yaw = modeVelocity;
    sp.attitudeRate.yaw = (out->u + lead) * RAD_TO_DEG; /* + = CCW */
    /* A first-order velocity loop turns v e^{i theta} into v e^{i theta} / (1 + i u tau):
     * commanding v e^{i theta} (1 + i u tau) makes the velocity follow the heading. */
    sp.velocity.x = v;
    sp.velocity.y = v * out->u * velLag;
    sp.velocity_body = true;
  } else {
    float sn, cs;
    pbSinCos(pose->theta, &sn, &cs);
    sp.mode.yaw = modeAbs;
    sp.attitude.yaw = app.run.yawHoldDeg;
    const float lead = out->u * velLag;
    sp.velocity.x = v * (cs - lead * sn);
    sp.velocity.y = v * (sn + lead * cs);
    sp.velocity_body = false;
    nextTheta = pbWrapPi(app.run.virtualTheta + out->u * app.law.period);
  }
  sendSetpoint(&sp, in);
  if (app.fsm.state != PB_FSM_RUN) {
    return; /* refused: nothing of this step is applied */
  }
  app.run.uApplied = out->u; /* finite: the setpoint built from it passed the check */
  app.run.memory = app.run.trial; /* the turn rate is flown: the law remembers it */
  app.lastStep.tick = xTaskGetTickCount();
  app.lastStep.zeta = pbIsFinite(out->zeta) ? out->zeta : 0.0f;
  /* Telemetry and beacons carry only finite values (the wire refuses others). */
  if (pbIsFinite(out->phase)) {
    app.lastStep.phase = out->phase;
  }
  app.lastStep.u = out->u;
  app.lastStep.theta = pose->theta;
  app.lastStep.inTube = out->eNorm < app.law.config.delta;
  app.lastStep.saturated = out->saturated != 0;
  app.run.virtualTheta = nextTheta;
  app.run.firstStep = false;
}

static void runAction(pbFsmAction_t action, const pbFsmInput_t* in, const pbFsmOutput_t* out) {
  switch (action) {
    case PB_FSM_ACT_TAKEOFF:
      /* The planner takes off keeping the estimated yaw: a NaN one would be its target. */
      if (!pbIsFinite(logGetFloat(app.ids.yaw))) {
        DEBUG_PRINT("take-off refused: estimated yaw not finite\n");
        pbFsmActionRefused(&app.fsm, PB_FSM_ACT_TAKEOFF, in); /* stays on the ground */
        pbFsmSetError(&app.fsm, PB_APP_ERR_SETPOINT);
      } else if (crtpCommanderHighLevelTakeoff(app.fsm.limits.height, app.fsm.limits.takeoffDurationS) != 0) {
        DEBUG_PRINT("take-off refused by the high-level commander\n");
        pbFsmActionRefused(&app.fsm, PB_FSM_ACT_TAKEOFF, in);
      }
      break;
    case PB_FSM_ACT_GOTO_START: {
      /* Yaw mode starts with yaw = start heading; virtual mode keeps its yaw. */
      const float yaw = (app.mission.headingMode == HEADING_MODE_YAW)
                            ? app.mission.startHeading
                            : logGetFloat(app.ids.yaw) * DEG_TO_RAD;
      /* The go-to's yaw and duration are checked as a setpoint is: virtual mode keeps the
       * estimated yaw, which a broken pose makes NaN. A bad one is not sent: land. */
      if (!pbIsFinite(yaw) || !pbIsFinite(out->gotoDurationS) || !(out->gotoDurationS > 0.0f)) {
        DEBUG_PRINT("go-to not finite: not sent, landing\n");
        pbFsmFailsafe(&app.fsm, PB_APP_ERR_SETPOINT, in);
        break;
      }
      /* GoTo2 (smooth, not linear): 2026.08 marks crtpCommanderHighLevelGoTo for deprecation. */
      if (crtpCommanderHighLevelGoTo2(app.fsm.limits.startX, app.fsm.limits.startY,
                                      app.fsm.limits.height, yaw, out->gotoDurationS, false,
                                      false) != 0) {
        DEBUG_PRINT("go-to refused by the high-level commander, landing\n");
        pbFsmActionRefused(&app.fsm, PB_FSM_ACT_GOTO_START, in);
      }
      break;
    }
    case PB_FSM_ACT_LAND:
      /* Streaming stops here: nothing below streams outside RUN. */
      landNow(in);
      break;
    default:
      break;
  }
}

static void controlStep(uint32_t now) {
  pbFsmInput_t in;
  readInputs(now, &in);
  handleGround(now, &in);
  if (app.abortRequest) {
    app.abortRequest = 0;
    pbFsmFailsafe(&app.fsm, PB_APP_ERR_ABORT, &in);
  }
  if (app.fsm.state == PB_FSM_RUN && !app.run.active) {
    startRun();
  }
  pbPose_t pose;
  pbLawOutput_t lawOut;
  memset(&lawOut, 0, sizeof(lawOut));
  bool haveLaw = false;
  if (app.fsm.state == PB_FSM_RUN) {
    haveLaw = evaluateLaw(&in, &pose, &lawOut);
    if (haveLaw) {
      in.eNorm = lawOut.eNorm;
    }
  }
  /* A peer silent for twice the peer timeout (the PEER_SILENT note's rule): with
   * an optional ground link, a drone that also lost the ground lands. */
  const uint32_t peerTimeoutMs = (uint32_t)(app.law.config.peerTimeoutS * 1000.0f);
  in.peerSilent = app.haveMission && app.fsm.state == PB_FSM_RUN &&
                  pbPeerTableFresh(&app.peerTable, now, peerTimeoutMs) < app.law.config.nAgents - 1 &&
                  (float)(now - app.fsm.enteredMs) * 0.001f > 2.0f * app.law.config.peerTimeoutS;
  pbFsmOutput_t out;
  pbFsmStep(&app.fsm, &in, &out);
  runAction(out.action, &in, &out);
  if (out.action != PB_FSM_ACT_LAND && app.fsm.state == PB_FSM_RUN) {
    if (out.stream == PB_FSM_STREAM_LAW && haveLaw) {
      streamLaw(&in, &pose, &lawOut);
    } else if (out.stream == PB_FSM_STREAM_HOVER) {
      streamHover(&in);
    }
  }
  /* A failsafe found while streaming (a setpoint that must not fly): land now,
   * from the last good setpoint the commander still holds. */
  const pbFsmAction_t late = pbFsmTakeAction(&app.fsm);
  if (late != PB_FSM_ACT_NONE) {
    runAction(late, &in, &out);
  }
  if (app.fsm.state != PB_FSM_RUN) {
    if (app.run.active) {
      releaseCommander();
    }
    app.run.active = false;
  }

  pbPeerTableTick(&app.peerTable, now);
  const int32_t fresh = app.haveMission ? pbPeerTableFresh(&app.peerTable, now, peerTimeoutMs) : 0;
  if (app.fsm.state == PB_FSM_RUN && fresh < app.law.config.nAgents - 1 &&
      app.fsm.lastError == PB_APP_OK &&
      (float)(now - app.fsm.enteredMs) * 0.001f > 2.0f * app.law.config.peerTimeoutS) {
    /* Degradation, not a failsafe: the silent peer leaves the coupling sum. */
    pbFsmSetError(&app.fsm, PB_APP_ERR_PEER_SILENT);
  }
  app.report.state = (uint8_t)app.fsm.state;
  app.report.peers = (uint8_t)fresh;
  app.report.lastErr = (uint8_t)app.fsm.lastError;
  app.report.loss = app.peerTable.lossPercent;
  app.report.missionId = app.haveMission ? app.mission.missionId : 0u;
  app.report.record = (uint32_t)app.report.state | ((uint32_t)app.report.lastErr << 8) |
                      ((uint32_t)app.report.peers << 16) | ((uint32_t)app.report.loss << 24);

  if (app.fsm.state != PB_FSM_IDLE || app.fsm.lastError != PB_APP_OK) {
    if ((now - app.lastStatusTick) >= STATUS_PERIOD_MS) {
      static uint8_t tx[PB_LINK_MAX_FRAME];
      app.lastStatusTick = now;
      pbLinkStatus_t st;
      st.phase = app.lastStep.phase;
      st.u = app.lastStep.u;
      st.eNorm = app.lastStep.eNorm;
      st.missionId = app.report.missionId;
      const float mv = in.vbat * 1000.0f;
      st.batteryMv = (uint16_t)(mv > 0.0f && mv < 65535.0f ? mv : 0.0f);
      st.state = app.report.state;
      st.freshPeers = app.report.peers;
      st.beaconLoss = app.report.loss;
      st.lastError = app.report.lastErr;
      st.flags = agentFlags(&in);
      st.position = app.report.position;
      sendFrame(tx, pbLinkEncodeStatus(&app.link, &st, tx));
    }
  }
}

static bool beaconing(void) {
  return app.haveMission && app.fsm.state >= PB_FSM_HOVER && app.fsm.state <= PB_FSM_RUN;
}

void appMain(void) {
  app.periodMs = IDLE_PERIOD_MS;
  pbFsmInit(&app.fsm);
  pbLinkInit(&app.link, 0u);
  memset(&app.peerTable, 0, sizeof(app.peerTable));
  app.ids.x = logGetVarId("stateEstimate", "x");
  app.ids.y = logGetVarId("stateEstimate", "y");
  app.ids.z = logGetVarId("stateEstimate", "z");
  app.ids.yaw = logGetVarId("stateEstimate", "yaw");
  app.ids.poseTick = logGetVarId("locSrvZ", "tick");
  app.ids.varX = logGetVarId("kalman", "varX");
  app.ids.varY = logGetVarId("kalman", "varY");
  app.ids.varZ = logGetVarId("kalman", "varZ");
  app.ids.bsActive = logGetVarId("lighthouse", "bsActive");
  app.ids.lhStatus = logGetVarId("lighthouse", "status");
  app.ids.ranging = logGetVarId("ranging", "state");
  app.ids.locoMode = logGetVarId("loco", "mode");
  pbPosInit(&app.position);
  app.ids.controller = paramGetVarId("stabilizer", "controller");
  app.ids.estimator = paramGetVarId("stabilizer", "estimator");
  lags.velocity.id = paramGetVarId("phasebal", lags.velocity.name);
  lags.yawRate.id = paramGetVarId("phasebal", lags.yawRate.name);
  checkStoredLag(&lags.velocity);
  checkStoredLag(&lags.yawRate);
  resetFlight(xTaskGetTickCount());
  p2pRegisterCB(p2pReceive);
  DEBUG_PRINT("ready, waiting for a mission\n");

  TickType_t lastWake = xTaskGetTickCount();
  uint32_t nextControl = lastWake + app.periodMs;
  while (1) {
    uint32_t next = nextControl;
    if (beaconing() && (int32_t)(pbPeerTableNextTx(&app.peerTable) - next) < 0) {
      next = pbPeerTableNextTx(&app.peerTable);
    }
    if ((int32_t)(next - lastWake) > 0) {
      vTaskDelayUntil(&lastWake, (TickType_t)(next - lastWake));
    }
    const uint32_t now = xTaskGetTickCount();
    drainBeacons();
    if ((int32_t)(now - nextControl) >= 0) {
      nextControl += app.periodMs;
      if ((int32_t)(now - nextControl) > 0) {
        nextControl = now + app.periodMs; /* overrun: resynchronise rather than burst */
      }
      controlStep(now);
    }
    if (beaconing() && pbPeerTableTxDue(&app.peerTable, now)) {
      pbFsmInput_t in;
      memset(&in, 0, sizeof(in));
      in.batteryLow = pmIsBatteryLow();
      sendBeacon(agentFlags(&in));
    }
  }
}

/**
 * Status of app_phasebal (group phasebal). The ground station reads these to
 * show each drone's mission state, peers and last error.
 */
LOG_GROUP_START(phasebal)
/** @brief Own curve phase at the measured pose (rad) */
LOG_ADD(LOG_FLOAT, psi, &app.lastStep.phase)
/** @brief Turn rate being applied (rad/s, + = CCW) */
LOG_ADD(LOG_FLOAT, u, &app.lastStep.u)
/** @brief |e|, distance from the contact point (m) */
LOG_ADD(LOG_FLOAT, e, &app.lastStep.eNorm)
/** @brief Heading the law uses: estimated yaw or the virtual heading (rad) */
LOG_ADD(LOG_FLOAT, theta, &app.lastStep.theta)
/** @brief Mission state (PB_STATE) */
LOG_ADD(LOG_UINT8, state, &app.report.state)
/** @brief Peers heard within the peer timeout */
LOG_ADD(LOG_UINT8, npeers, &app.report.peers)
/** @brief Last error (pbStatus_t < 64, app check 64..79, failsafe 80..) */
LOG_ADD(LOG_UINT8, lastErr, &app.report.lastErr)
/** @brief Beacons lost over the last second (%) */
LOG_ADD(LOG_UINT8, loss, &app.report.loss)
/** @brief Status record: state | lastErr << 8 | npeers << 16 | loss << 24 */
LOG_ADD(LOG_UINT32, status, &app.report.record)
/** @brief Tick of the law step psi, u, e, theta belong to (ms), to align telemetry */
LOG_ADD(LOG_UINT32, lawTick, &app.lastStep.tick)
/** @brief Position source: verdict (0 OK, 1 HOLD, 2 LOST) | why bits << 2 (position_source.h) */
LOG_ADD(LOG_UINT8, pos, &app.report.position)
/** @brief Estimator position std. dev. the verdict used (m; Lighthouse/Loco, NaN with MoCap) */
LOG_ADD(LOG_FLOAT, posStd, &app.report.positionStd)
LOG_GROUP_STOP(phasebal)

/**
 * Control of app_phasebal (group phasebal).
 */
PARAM_GROUP_START(phasebal)
/** @brief Status record (read-only): state | lastErr << 8 | npeers << 16 | loss << 24 */
PARAM_ADD(PARAM_UINT32 | PARAM_RONLY, status, &app.report.record)
/** @brief Accepted mission id (read-only), 0 if none */
PARAM_ADD(PARAM_UINT16 | PARAM_RONLY, missionId, &app.report.missionId)
/** @brief Write 1 to abort: land from any state (the ground's fallback to PB_CMD_ABORT) */
PARAM_ADD_WITH_CALLBACK(PARAM_UINT8, abort, &app.abortRequest, abortRequested)
/** @brief Velocity-loop lag the lead term compensates (s, [0, 1]; a write outside it is refused and the value kept); 0 streams the plain v e^{i theta} */
PARAM_ADD_WITH_CALLBACK(PARAM_FLOAT | PARAM_PERSISTENT, velLag, &lags.velocity.value, velLagChanged)
/** @brief Yaw-rate lag the yaw-mode lead compensates (s, [0, 1]; a write outside it is refused and the value kept); 0 commands the plain u */
PARAM_ADD_WITH_CALLBACK(PARAM_FLOAT | PARAM_PERSISTENT, yawLag, &lags.yawRate.value, yawLagChanged)
PARAM_GROUP_STOP(phasebal)
