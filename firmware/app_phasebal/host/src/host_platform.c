/**
 * @file host_platform.c
 * Host implementation of the crazyflie-firmware API subset app_phasebal uses
 * (declarations in host/include/), plus a quadrotor response model, a
 * MoCap-fed estimator and a lock-step scheduler (host_platform.h).
 *
 * Host-only: double precision and pthreads are fine here. Nothing in this
 * file is firmware code; behaviour follows docs/FIRMWARE_FACTS.md:
 *  - commander: the highest priority wins and keeps the commander until
 *    commanderRelaxPriority drops it to LOWEST; a setpoint at priority >
 *    HIGHLEVEL stops the HL planner; while the supervisor lets the drone fly,
 *    the HL planner feeds the commander at HIGHLEVEL (a stopped planner feeds
 *    "motors off"), and while it does not, the planner is stopped and its
 *    commands refused (crtpCommanderBlock).
 *  - supervisor: host_supervisor.c (the firmware's state machine at 25 Hz):
 *    a setpoint older than 500 ms in flight levels the drone out, older than
 *    2 s locks it; a landing with the motors cut is not a crash.
 *  - HL commander: smooth (minimum-jerk) takeoff / go-to / land segments
 *    planned from the current state; a finished landing stops the motors.
 *    It refuses what crazyflie-firmware's crtp_commander_high_level.c and
 *    planner.c refuse: every call while the supervisor does not let the drone
 *    fly (EBUSY, the stabilizer blocks the commander), a take-off unless the
 *    planner is idle (1: plan_takeoff), a land while it lands (1: plan_land);
 *    go-to and stop are never refused. Durations are not checked (the
 *    firmware does not either); the model clamps them to 50 ms.
 *  - response model: velocity and yaw-rate tracking with first-order lags,
 *    acceleration / velocity / yaw-rate limits of a Crazyflie 2.x with the
 *    PID controller (pbHostSetModel); body-frame velocity is rotated by the
 *    estimated yaw, as the firmware does.
 *  - estimator: IMU-aided prediction (true velocity and yaw rate) corrected
 *    towards each external pose; locSrvZ.tick records the pose's tick.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <semaphore.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "FreeRTOS.h"
#include "app.h"
#include "app_channel.h"
#include "commander.h"
#include "configblock.h"
#include "console.h"
#include "crtp_commander_high_level.h"
#include "host_platform.h"
#include "host_positioning.h"
#include "host_supervisor.h"
#include "host_trajectory.h"
#include "log.h"
#include "param.h"
#include "pm.h"
#include "radiolink.h"
#include "supervisor.h"
#include "task.h"
#include "usec_time.h"

#define HOST_PI 3.14159265358979323846
#define GRAVITY 9.81
#define MAX_PARAM_GROUPS 32
#define MAX_LOG_GROUPS 32
#define P2P_QUEUE 128
#define APP_QUEUE 64
#define APP_RX_QUEUE 16 /* firmware app-channel rx queue length */
#define CONSOLE_SIZE 8192

/* --- registries ------------------------------------------------------------ */
static struct param_s* paramGroups[MAX_PARAM_GROUPS];
static int paramGroupLen[MAX_PARAM_GROUPS];
static int nParamGroups;
static const struct log_s* logGroups[MAX_LOG_GROUPS];
static int logGroupLen[MAX_LOG_GROUPS];
static int nLogGroups;

void pbHostRegisterParamGroup(struct param_s* table, int count) {
  if (nParamGroups < MAX_PARAM_GROUPS && count >= 2) {
    paramGroups[nParamGroups] = table;
    paramGroupLen[nParamGroups] = count;
    nParamGroups++;
  }
}

void pbHostRegisterLogGroup(const struct log_s* table, int count) {
  if (nLogGroups < MAX_LOG_GROUPS && count >= 2) {
    logGroups[nLogGroups] = table;
    logGroupLen[nLogGroups] = count;
    nLogGroups++;
  }
}

/* Flat index -> (group table, entry); variables only (group markers skipped). */
static struct param_s* paramAt(int index, const char** group) {
  int n = 0;
  for (int g = 0; g < nParamGroups; g++) {
    for (int i = 1; i < paramGroupLen[g] - 1; i++) {
      if (n == index) {
        if (group) {
          *group = paramGroups[g][0].name;
        }
        return &paramGroups[g][i];
      }
      n++;
    }
  }
  return NULL;
}

static const struct log_s* logAt(int index, const char** group) {
  int n = 0;
  for (int g = 0; g < nLogGroups; g++) {
    for (int i = 1; i < logGroupLen[g] - 1; i++) {
      if (n == index) {
        if (group) {
          *group = logGroups[g][0].name;
        }
        return &logGroups[g][i];
      }
      n++;
    }
  }
  return NULL;
}

int32_t pbHostParamCount(void) {
  int n = 0;
  for (int g = 0; g < nParamGroups; g++) {
    n += paramGroupLen[g] - 2;
  }
  return n;
}

int32_t pbHostLogCount(void) {
  int n = 0;
  for (int g = 0; g < nLogGroups; g++) {
    n += logGroupLen[g] - 2;
  }
  return n;
}

/* Param type with the persistent flag (extended type bit 0) moved to bit 8, as PARAM_PERSISTENT. */
int32_t pbHostParamInfo(int32_t index, const char** group, const char** name, int32_t* type) {
  const struct param_s* p = paramAt(index, group);
  if (p == NULL) {
    return -1;
  }
  if (name) {
    *name = p->name;
  }
  if (type) {
    *type = (int32_t)(p->type & ~PARAM_EXTENDED) | ((int32_t)p->extended_type << 8);
  }
  return 0;
}

int32_t pbHostLogInfo(int32_t index, const char** group, const char** name, int32_t* type) {
  const struct log_s* l = logAt(index, group);
  if (l == NULL) {
    return -1;
  }
  if (name) {
    *name = l->name;
  }
  if (type) {
    *type = l->type;
  }
  return 0;
}

static int paramSize(uint8_t type) {
  return 1 << (type & PARAM_BYTES_MASK);
}

static int logSize(uint8_t type) {
  switch (type & 0x0F) {
    case LOG_UINT8: case LOG_INT8: return 1;
    case LOG_UINT16: case LOG_INT16: case LOG_FP16: return 2;
    default: return 4;
  }
}

int32_t pbHostParamRead(int32_t index, uint8_t* out) {
  const struct param_s* p = paramAt(index, NULL);
  if (p == NULL || out == NULL) {
    return -1;
  }
  const int size = paramSize(p->type);
  memcpy(out, p->address, (size_t)size);
  return size;
}

int32_t pbHostParamWrite(int32_t index, const uint8_t* data, int32_t len) {
  struct param_s* p = paramAt(index, NULL);
  if (p == NULL || data == NULL) {
    return -1;
  }
  if (p->type & PARAM_RONLY) {
    return -2;
  }
  const int size = paramSize(p->type);
  if (len != size) {
    return -3;
  }
  memcpy(p->address, data, (size_t)size);
  if (p->callback) {
    p->callback();
  }
  return size;
}

int32_t pbHostLogRead(int32_t index, uint8_t* out) {
  const struct log_s* l = logAt(index, NULL);
  if (l == NULL || out == NULL) {
    return -1;
  }
  const int size = logSize(l->type);
  memcpy(out, l->address, (size_t)size);
  return size;
}

paramVarId_t paramGetVarId(const char* group, const char* name) {
  paramVarId_t id = {0xffffu, 0xffffu};
  const int n = pbHostParamCount();
  for (int i = 0; i < n; i++) {
    const char* g;
    const struct param_s* p = paramAt(i, &g);
    if (p && strcmp(g, group) == 0 && strcmp(p->name, name) == 0) {
      id.id = (uint16_t)i;
      id.index = (uint16_t)i;
      return id;
    }
  }
  return id;
}

int paramGetType(paramVarId_t varid) {
  const struct param_s* p = paramAt(varid.index, NULL);
  return p ? p->type : -1;
}

static double paramValue(const struct param_s* p) {
  switch (p->type & 0x0F) {
    case PARAM_UINT8: return *(uint8_t*)p->address;
    case PARAM_INT8: return *(int8_t*)p->address;
    case PARAM_UINT16: return *(uint16_t*)p->address;
    case PARAM_INT16: return *(int16_t*)p->address;
    case PARAM_UINT32: return *(uint32_t*)p->address;
    case PARAM_INT32: return *(int32_t*)p->address;
    case PARAM_FLOAT: return *(float*)p->address;
    default: return 0.0;
  }
}

static void paramAssign(struct param_s* p, double v) {
  switch (p->type & 0x0F) {
    case PARAM_UINT8: *(uint8_t*)p->address = (uint8_t)v; break;
    case PARAM_INT8: *(int8_t*)p->address = (int8_t)v; break;
    case PARAM_UINT16: *(uint16_t*)p->address = (uint16_t)v; break;
    case PARAM_INT16: *(int16_t*)p->address = (int16_t)v; break;
    case PARAM_UINT32: *(uint32_t*)p->address = (uint32_t)v; break;
    case PARAM_INT32: *(int32_t*)p->address = (int32_t)v; break;
    case PARAM_FLOAT: *(float*)p->address = (float)v; break;
    default: break;
  }
  if (p->callback) {
    p->callback();
  }
}

float paramGetFloat(paramVarId_t varid) {
  const struct param_s* p = paramAt(varid.index, NULL);
  return p ? (float)paramValue(p) : 0.0f;
}

int paramGetInt(paramVarId_t varid) {
  const struct param_s* p = paramAt(varid.index, NULL);
  return p ? (int)paramValue(p) : 0;
}

unsigned int paramGetUint(paramVarId_t varid) {
  const struct param_s* p = paramAt(varid.index, NULL);
  return p ? (unsigned int)paramValue(p) : 0u;
}

/* paramSetInt / paramSetFloat tell a connected client the new value
 * (param_logic.c sends MISC_VALUE_UPDATED): the indices wait here for the
 * virtual Crazyflie to send them (pbHostParamUpdatedPop). */
#define PARAM_UPDATES 32
static uint16_t paramUpdated[PARAM_UPDATES];
static int nParamUpdated;

static void noteParamUpdated(uint16_t index) {
  if (nParamUpdated < PARAM_UPDATES) {
    paramUpdated[nParamUpdated++] = index;
  }
}

int32_t pbHostParamUpdatedPop(void) {
  if (nParamUpdated == 0) {
    return -1;
  }
  const int32_t index = paramUpdated[0];
  memmove(&paramUpdated[0], &paramUpdated[1], sizeof(paramUpdated[0]) * (size_t)(nParamUpdated - 1));
  nParamUpdated--;
  return index;
}

void paramSetInt(paramVarId_t varid, int valuei) {
  struct param_s* p = paramAt(varid.index, NULL);
  if (p) {
    noteParamUpdated(varid.index); /* before the callback, as the firmware sends first */
    paramAssign(p, valuei);
  }
}

void paramSetFloat(paramVarId_t varid, float valuef) {
  struct param_s* p = paramAt(varid.index, NULL);
  if (p) {
    noteParamUpdated(varid.index);
    paramAssign(p, valuef);
  }
}

logVarId_t logGetVarId(const char* group, const char* name) {
  const int n = pbHostLogCount();
  for (int i = 0; i < n; i++) {
    const char* g;
    const struct log_s* l = logAt(i, &g);
    if (l && strcmp(g, group) == 0 && strcmp(l->name, name) == 0) {
      return (logVarId_t)i;
    }
  }
  return 0xffffu;
}

int logGetType(logVarId_t varid) {
  const struct log_s* l = logAt(varid, NULL);
  return l ? l->type : -1;
}

static double logValue(logVarId_t varid) {
  const struct log_s* l = logAt(varid, NULL);
  if (l == NULL) {
    return 0.0;
  }
  switch (l->type & 0x0F) {
    case LOG_UINT8: return *(uint8_t*)l->address;
    case LOG_INT8: return *(int8_t*)l->address;
    case LOG_UINT16: return *(uint16_t*)l->address;
    case LOG_INT16: return *(int16_t*)l->address;
    case LOG_UINT32: return *(uint32_t*)l->address;
    case LOG_INT32: return *(int32_t*)l->address;
    case LOG_FLOAT: return *(float*)l->address;
    default: return 0.0;
  }
}

float logGetFloat(logVarId_t varid) { return (float)logValue(varid); }
int logGetInt(logVarId_t varid) { return (int)logValue(varid); }
unsigned int logGetUint(logVarId_t varid) { return (unsigned int)logValue(varid); }

/* --- simulated time and the app task ---------------------------------------- */
enum { WAIT_START, WAIT_DELAY, WAIT_APPRX, WAIT_RUNNING, WAIT_EXITED };

static uint32_t simTick;
static uint8_t radioId;
static pthread_t appThread;
static sem_t semApp, semHost;
static int started, shutdownFlag, waitKind = WAIT_START;
static uint32_t wakeTick;

static void handToHost(void) {
  sem_post(&semHost);
  sem_wait(&semApp);
  if (shutdownFlag) {
    waitKind = WAIT_EXITED;
    sem_post(&semHost);
    pthread_exit(NULL);
  }
}

static void* appThreadMain(void* arg) {
  (void)arg;
  sem_wait(&semApp);
  if (!shutdownFlag) {
    waitKind = WAIT_RUNNING;
    appMain();
  }
  waitKind = WAIT_EXITED;
  sem_post(&semHost);
  return NULL;
}

TickType_t xTaskGetTickCount(void) {
  return simTick;
}

uint64_t usecTimestamp(void) {
  return (uint64_t)simTick * 1000u;
}

void vTaskDelay(const TickType_t ticks) {
  if (ticks == 0u) {
    return;
  }
  wakeTick = simTick + ticks;
  waitKind = WAIT_DELAY;
  handToHost();
}

BaseType_t xTaskDelayUntil(TickType_t* const previous, const TickType_t increment) {
  const TickType_t target = *previous + increment;
  *previous = target;
  if ((int32_t)(target - simTick) <= 0) {
    return pdFALSE;
  }
  wakeTick = target;
  waitKind = WAIT_DELAY;
  handToHost();
  return pdTRUE;
}

uint64_t configblockGetRadioAddress(void) {
  return 0xE7E7E7E700ull | radioId;
}

/* --- console ------------------------------------------------------------------ */
static char consoleBuf[CONSOLE_SIZE];
static int consoleLen;

int consolePrintf(const char* format, ...) {
  char line[256];
  va_list ap;
  va_start(ap, format);
  const int n = vsnprintf(line, sizeof(line), format, ap);
  va_end(ap);
  const int len = (int)strlen(line);
  if (consoleLen + len < CONSOLE_SIZE) {
    memcpy(consoleBuf + consoleLen, line, (size_t)len);
    consoleLen += len;
  }
  return n;
}

int32_t pbHostConsoleRead(char* buf, int32_t cap) {
  if (buf == NULL || cap <= 0) {
    return 0;
  }
  int32_t n = consoleLen < cap ? consoleLen : cap;
  memcpy(buf, consoleBuf, (size_t)n);
  memmove(consoleBuf, consoleBuf + n, (size_t)(consoleLen - n));
  consoleLen -= n;
  return n;
}

/* --- P2P ---------------------------------------------------------------------- */
typedef struct {
  P2PPacket packet;
  uint32_t tick;
} p2pEntry_t;

static P2PCallback p2pCallback;
static p2pEntry_t p2pOut[P2P_QUEUE];
static int p2pOutLen;
static p2pEntry_t p2pIn[P2P_QUEUE];
static int p2pInLen;

bool radiolinkSendP2PPacketBroadcast(P2PPacket* p) {
  if (p != NULL && p->size <= P2P_MAX_DATA_SIZE && p2pOutLen < P2P_QUEUE) {
    p2pOut[p2pOutLen].packet = *p;
    p2pOut[p2pOutLen].tick = simTick;
    p2pOutLen++;
  }
  return true; /* as the firmware: no ack, always true */
}

void p2pRegisterCB(P2PCallback cb) {
  p2pCallback = cb;
}

/* Oldest outgoing packet: raw = port byte then data; returns size (data bytes) or -1. */
int32_t pbHostP2PPop(uint8_t* raw, uint32_t* tick) {
  if (p2pOutLen == 0 || raw == NULL) {
    return -1;
  }
  const p2pEntry_t e = p2pOut[0];
  memmove(&p2pOut[0], &p2pOut[1], sizeof(p2pOut[0]) * (size_t)(p2pOutLen - 1));
  p2pOutLen--;
  memcpy(raw, e.packet.raw, (size_t)e.packet.size + 1u);
  if (tick) {
    *tick = e.tick;
  }
  return e.packet.size;
}

int32_t pbHostP2POutCount(void) {
  return p2pOutLen;
}

/* Queue a packet (raw = port byte then data, len = data bytes) for delivery at atTick. */
int32_t pbHostP2PDeliver(const uint8_t* raw, int32_t len, uint8_t rssi, uint32_t atTick) {
  if (raw == NULL || len < 0 || len > P2P_MAX_DATA_SIZE || p2pInLen >= P2P_QUEUE) {
    return -1;
  }
  p2pEntry_t* e = &p2pIn[p2pInLen++];
  memset(e, 0, sizeof(*e));
  e->packet.size = (uint8_t)len;
  e->packet.rssi = rssi;
  memcpy(e->packet.raw, raw, (size_t)len + 1u);
  e->tick = atTick;
  return 0;
}

static void deliverP2P(void) {
  int kept = 0;
  for (int i = 0; i < p2pInLen; i++) {
    if ((int32_t)(simTick - p2pIn[i].tick) >= 0) {
      if (p2pCallback) {
        P2PPacket copy = p2pIn[i].packet;
        p2pCallback(&copy); /* the syslink task's context: the app task is blocked */
      }
    } else {
      p2pIn[kept++] = p2pIn[i];
    }
  }
  p2pInLen = kept;
}

/* --- app channel ------------------------------------------------------------------ */
typedef struct {
  uint8_t len;
  uint8_t data[APPCHANNEL_MTU];
} appPacket_t;

static appPacket_t appRx[APP_RX_QUEUE];
static int appRxLen;
static bool appOverflow;
static appPacket_t appTx[APP_QUEUE];
static int appTxLen;

int appchannelSendDataPacket(void* data, size_t length) {
  if (data == NULL || length > APPCHANNEL_MTU || appTxLen >= APP_QUEUE) {
    return 0;
  }
  appTx[appTxLen].len = (uint8_t)length;
  memcpy(appTx[appTxLen].data, data, length);
  appTxLen++;
  return 1;
}

void appchannelSendDataPacketBlock(void* data, size_t length) {
  (void)appchannelSendDataPacket(data, length);
}

size_t appchannelReceiveDataPacket(void* buffer, size_t max_length, int timeout_ms) {
  if (appRxLen == 0 && timeout_ms != 0) {
    wakeTick = (timeout_ms < 0) ? simTick - 1u : simTick + (uint32_t)timeout_ms;
    waitKind = (timeout_ms < 0) ? WAIT_APPRX : WAIT_APPRX;
    if (timeout_ms < 0) {
      wakeTick = 0xffffffffu; /* forever: only a packet wakes it */
    }
    handToHost();
  }
  if (appRxLen == 0 || buffer == NULL) {
    return 0;
  }
  const appPacket_t p = appRx[0];
  memmove(&appRx[0], &appRx[1], sizeof(appRx[0]) * (size_t)(appRxLen - 1));
  appRxLen--;
  const size_t n = p.len < max_length ? p.len : max_length;
  memcpy(buffer, p.data, n);
  return n;
}

bool appchannelHasOverflowOccurred() {
  const bool o = appOverflow;
  appOverflow = false;
  return o;
}

int32_t pbHostAppPush(const uint8_t* data, int32_t len) {
  if (data == NULL || len <= 0 || len > APPCHANNEL_MTU) {
    return -1;
  }
  if (appRxLen >= APP_RX_QUEUE) {
    appOverflow = true;
    return -2;
  }
  appRx[appRxLen].len = (uint8_t)len;
  memcpy(appRx[appRxLen].data, data, (size_t)len);
  appRxLen++;
  return 0;
}

int32_t pbHostAppPop(uint8_t* data) {
  if (appTxLen == 0 || data == NULL) {
    return -1;
  }
  const appPacket_t p = appTx[0];
  memmove(&appTx[0], &appTx[1], sizeof(appTx[0]) * (size_t)(appTxLen - 1));
  appTxLen--;
  memcpy(data, p.data, p.len);
  return p.len;
}

/* --- firmware params and logs a mission uses ------------------------------------------ */
static uint8_t estimatorType = 0;   /* stabilizer.estimator: 0 auto, 1 complementary, 2 Kalman */
static uint8_t controllerType = 0;  /* stabilizer.controller: 0 auto, 1 PID, 2 Mellinger */
static uint8_t resetEstimation;
static float extPosStdDev = 0.01f;
static float extQuatStdDev = 4.5e-3f;
static uint16_t tickOfLastPacket;
/* Position variance the Kalman estimator would report (m^2), per axis: small
 * while poses arrive, growing without them; cflib's reset_estimators waits
 * for it to settle. */
static float kalmanVarLog[3];
static uint32_t poseTick;
static float estLog[16];            /* x y z vx vy vz ax ay az(g) roll pitch yaw(deg) qx qy qz qw */
static float vbatLog = 4.1f;
/* What a Crazyflie 2.1 logs about itself, modelled from the response model:
 * attitude from the specific force (the tilt that produces the model's
 * acceleration, legacy pitch sign) plus the estimate's noise; the thrust
 * command scales posCtlPid.thrustBase by the specific force; the four motors
 * run at the thrust command (no attitude control to split them). */
static float stabLog[4];            /* stabilizer.roll pitch yaw (deg), thrust (0..65535) */
static uint16_t motorLog[4];        /* motor.m1..m4 */
static float accLog[3];             /* acc.x y z: body-frame specific force, g */
static float gyroLog[3];            /* gyro.x y z, deg/s */
static float kalmanStateLog[6];     /* kalman.stateX Y Z, statePX PY PZ (body velocity) */
static float kalmanQLog[4];         /* kalman.q0..q3 (w x y z) */
static float locSrvLog[7];          /* locSrv.x y z qx qy qz qw: the last external pose */
static int8_t pmStateLog;           /* pm.state: 0 battery, 3 low power */
static uint8_t batteryLevelLog;     /* pm.batteryLevel, % */
static uint16_t vbatMvLog;          /* pm.vbatMV */
static float pmLowVoltage = 3.2f;   /* pm.lowVoltage (V) */
static float pmCriticalLowVoltage = 3.0f;
static uint16_t thrustBase = 36000; /* posCtlPid.thrustBase: hover thrust */
static uint16_t thrustMin = 20000;  /* posCtlPid.thrustMin */
static uint32_t idleThrust;         /* powerDist.idleThrust */
static float initialPos[4];         /* kalman.initialX Y Z, initialYaw (rad) */
static uint8_t groupMask;           /* hlCommander.groupmask */
static float defaultTakeoffVelocity = 0.5f; /* hlCommander.vtoff, m/s */
static float defaultLandingVelocity = 0.5f; /* hlCommander.vland, m/s */
static bool upsideDown;             /* test hook: the accelerometer reads the drone flipped */
static double accWorld[3];          /* last tick's acceleration, m/s^2 */
static uint32_t noiseState;
static float targetLog[7];          /* ctrltarget.x y z vx vy vz (setpoint in effect), yaw (deg) */
static uint32_t batteryLowTick;      /* last pm task tick with the voltage above pm.lowVoltage */

/* --- estimator, response model, commander, HL planner --------------------------------- */
typedef struct {
  double p[3], v[3], yaw, yawRate;
  bool motorsOn;
} simQuad_t;

typedef struct {
  bool active;       /* producing setpoints */
  bool landing;      /* the active segment is a landing */
  double p0[3], p1[3], yaw0, yaw1;
  uint32_t t0;
  double duration;
  bool trajectory;   /* the plan is host_trajectory.c's (start_trajectory, spiral) */
} hlPlan_t;

static simQuad_t quad;
static double est[3], estYaw, lastPose[3];
static bool poseEver;
static hlPlan_t plan;
static setpoint_t streamSp;
static int priority = COMMANDER_PRIORITY_DISABLE;
static uint32_t streamTick;
static float batteryOverride = -1.0f;
static double flightSeconds;
static double model[PB_MODEL_FIELDS] = {
    0.20,  /* tau_xy: s */
    0.25,  /* tau_z */
    0.10,  /* tau_yaw */
    3.5,   /* acc_max: m/s^2 (about 20 deg tilt) */
    2.0,   /* vxy_max */
    1.0,   /* vz_max */
    6.98,  /* yaw_rate_max: 400 deg/s */
    2.0,   /* kp_xy */
    2.0,   /* kp_z */
    6.0,   /* kp_yaw */
    0.5,   /* est_gain */
};

static double wrapPi(double a) {
  return a - 2.0 * HOST_PI * floor((a + HOST_PI) / (2.0 * HOST_PI));
}

/* kalman.resetEstimation: the estimate restarts at kalman.initialX/Y/Z/Yaw with
 * a large covariance, so the next external pose is taken whole (as the
 * Kalman filter's first update after a reset does). */
static void resetEstimationCb(void) {
  if (resetEstimation) {
    est[0] = initialPos[0];
    est[1] = initialPos[1];
    est[2] = initialPos[2];
    estYaw = wrapPi(initialPos[3]);
    poseEver = false;
    hostPosEstimatorReset(est, quad.p);
    resetEstimation = 0;
  }
}

static void hlPlanFrom(const double from[3], double fromYaw, const double to[3], double toYaw,
                       double duration, bool landing) {
  memcpy(plan.p0, from, sizeof(plan.p0));
  memcpy(plan.p1, to, sizeof(plan.p1));
  plan.yaw0 = fromYaw;
  plan.yaw1 = fromYaw + wrapPi(toYaw - fromYaw);
  plan.t0 = simTick;
  plan.duration = duration > 0.05 ? duration : 0.05; /* NaN and <= 0 too */
  plan.landing = landing;
  plan.active = true;
  plan.trajectory = false;
}

/* The last setpoint a trajectory produced (the firmware's `pos`, `yaw`): a new command starts
 * there, not from a re-evaluation of memory the client may have overwritten since. */
static double trajLastPos[3], trajLastYaw;

/* Minimum-jerk segment: position, velocity, yaw at the current tick. */
static void hlEval(double p[3], double v[3], double* yaw, bool* finished) {
  if (plan.trajectory) {
    const double t = (double)simTick * 0.001;
    const pbTrajEval_t ev = pbTrajEvaluate(t);
    *finished = pbTrajFinished(t);
    if (!ev.valid) {
      /* A non-finite evaluation never reaches the controller: the planner stops. */
      plan.active = false;
      memcpy(p, est, sizeof(est));
      memset(v, 0, 3 * sizeof(double));
      *yaw = estYaw;
      return;
    }
    memcpy(p, ev.pos, sizeof(ev.pos));
    memcpy(v, ev.vel, sizeof(ev.vel));
    *yaw = ev.yaw;
    memcpy(trajLastPos, ev.pos, sizeof(ev.pos));
    trajLastYaw = ev.yaw;
    return;
  }
  double tau = (double)(simTick - plan.t0) * 0.001 / plan.duration;
  *finished = tau >= 1.0;
  if (tau > 1.0) {
    tau = 1.0;
  }
  const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
  const double ds = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / plan.duration;
  for (int i = 0; i < 3; i++) {
    p[i] = plan.p0[i] + (plan.p1[i] - plan.p0[i]) * s;
    v[i] = (plan.p1[i] - plan.p0[i]) * ds;
  }
  *yaw = plan.yaw0 + (plan.yaw1 - plan.yaw0) * s;
}

static void hlCurrent(double p[3], double* yaw) {
  if (plan.active && plan.trajectory) {
    memcpy(p, trajLastPos, sizeof(trajLastPos));
    *yaw = trajLastYaw;
  } else if (plan.active) {
    double v[3];
    bool finished;
    hlEval(p, v, yaw, &finished);
  } else {
    memcpy(p, est, sizeof(est));
    *yaw = estYaw;
  }
}

/* Instrumentation for the tests: non-finite setpoints received (what the app
 * sets: z, x/y velocity, yaw and yaw rate), high-level calls refused. */
static uint32_t badSetpoints;
static uint32_t hlRefusals;

uint32_t pbHostBadSetpoints(void) { return badSetpoints; }
uint32_t pbHostHlRefusals(void) { return hlRefusals; }

static int32_t hlRefuse(int32_t code) {
  hlRefusals++;
  return code;
}

void commanderSetSetpoint(setpoint_t* setpoint, int prio) {
  if (setpoint != NULL &&
      !(isfinite(setpoint->position.z) && isfinite(setpoint->velocity.x) && isfinite(setpoint->velocity.y) &&
        isfinite(setpoint->attitude.yaw) && isfinite(setpoint->attitudeRate.yaw))) {
    badSetpoints++;
  }
  if (setpoint == NULL || prio < priority) {
    return;
  }
  streamSp = *setpoint;
  streamSp.timestamp = simTick;
  streamTick = simTick;
  priority = prio;
  if (prio > COMMANDER_PRIORITY_HIGHLEVEL) {
    plan.active = false; /* streaming stops the HL planner */
  }
}

int commanderGetActivePriority(void) {
  return priority;
}

void commanderRelaxPriority(void) {
  priority = COMMANDER_PRIORITY_LOWEST;
}

uint32_t commanderGetInactivityTime(void) {
  return simTick - streamTick;
}

bool crtpCommanderHighLevelIsStopped() {
  return !plan.active;
}

/* The planner's states (planner.h): IDLE is !plan.active. */
static bool plannerLanding(void) {
  return plan.active && plan.landing;
}

int crtpCommanderHighLevelTakeoffYaw(const float height, const float duration, const float yaw) {
  if (!supervisorCanFly()) {
    return hlRefuse(EBUSY); /* crtpCommanderBlock(!canFly) */
  }
  if (plan.active) {
    return hlRefuse(1); /* plan_takeoff: only from TRAJECTORY_STATE_IDLE */
  }
  double from[3], fromYaw;  /* an idle planner: from the estimate */
  memcpy(from, est, sizeof(from));
  fromYaw = estYaw;
  const double to[3] = {from[0], from[1], (double)height};
  hlPlanFrom(from, fromYaw, to, (double)yaw, (double)duration, false);
  return 0;
}

int crtpCommanderHighLevelTakeoff(const float height, const float duration) {
  return crtpCommanderHighLevelTakeoffYaw(height, duration, (float)estYaw);
}

int crtpCommanderHighLevelLandYaw(const float height, const float duration, const float yaw) {
  if (!supervisorCanFly()) {
    return hlRefuse(EBUSY);
  }
  if (plannerLanding()) {
    return hlRefuse(1); /* plan_land: refused while TRAJECTORY_STATE_LANDING */
  }
  double from[3], fromYaw;
  hlCurrent(from, &fromYaw);
  const double to[3] = {from[0], from[1], (double)height};
  hlPlanFrom(from, fromYaw, to, (double)yaw, (double)duration, true);
  return 0;
}

int crtpCommanderHighLevelLand(const float height, const float duration) {
  double p[3], yaw;
  hlCurrent(p, &yaw);
  return crtpCommanderHighLevelLandYaw(height, duration, (float)yaw);
}

int crtpCommanderHighLevelStop() {
  plan.active = false;
  return 0;
}

int crtpCommanderHighLevelGoTo(const float x, const float y, const float z, const float yaw,
                               const float duration, const bool relative) {
  if (!supervisorCanFly()) {
    return hlRefuse(EBUSY); /* go_to: refused only while blocked */
  }
  double from[3], fromYaw;
  hlCurrent(from, &fromYaw);
  double to[3] = {x, y, z};
  double toYaw = yaw;
  if (relative) {
    for (int i = 0; i < 3; i++) {
      to[i] += from[i];
    }
    toYaw += fromYaw;
  }
  hlPlanFrom(from, fromYaw, to, toYaw, duration, false);
  return 0;
}

/* The go-to that 2026.08 recommends over crtpCommanderHighLevelGoTo (marked for
 * deprecation). The host plans only the smooth polynomial: a linear go-to is refused. */
int crtpCommanderHighLevelGoTo2(const float x, const float y, const float z, const float yaw,
                                const float duration, const bool relative, const bool linear) {
  if (linear) {
    return -1;
  }
  return crtpCommanderHighLevelGoTo(x, y, z, yaw, duration, relative);
}

bool crtpCommanderHighLevelIsTrajectoryFinished() {
  if (!plan.active) {
    return true;
  }
  if (plan.trajectory) {
    return pbTrajFinished((double)simTick * 0.001);
  }
  return (double)(simTick - plan.t0) * 0.001 >= plan.duration;
}

/* Trajectories and spirals (host_trajectory.c); errno results as the firmware's CRTP answers. */
int crtpCommanderHighLevelDefineTrajectory(const uint8_t trajectoryId, const uint8_t type,
                                           const uint32_t offset, const uint8_t nPieces) {
  return pbTrajDefine(trajectoryId, PB_TRAJ_LOCATION_MEM, type, offset, nPieces);
}

int crtpCommanderHighLevelStartTrajectory(const uint8_t trajectoryId, const float timeScale,
                                          const bool relativePosition, const bool relativeYaw,
                                          const bool reversed) {
  if (!supervisorCanFly()) {
    return 16; /* EBUSY: blocked by the supervisor */
  }
  double from[3], fromYaw;
  hlCurrent(from, &fromYaw);
  bool started;
  const int rc = pbTrajStart(trajectoryId, timeScale, relativePosition, relativeYaw, reversed, from,
                             fromYaw, (double)simTick * 0.001, &started);
  if (rc == 0 && started) {
    plan.active = true;
    plan.landing = false;
    plan.trajectory = true;
  }
  return rc;
}

int pbHostHlSpiral(int32_t sideways, int32_t clockwise, float phi, float r0, float rF, float dz,
                   float duration) {
  if (!supervisorCanFly()) {
    return 16; /* EBUSY */
  }
  double from[3], fromYaw, vel[3] = {0.0, 0.0, 0.0};
  hlCurrent(from, &fromYaw);
  const int rc = pbTrajSpiral(sideways != 0, clockwise != 0, phi, r0, rF, dz, duration, from, vel,
                              fromYaw, (double)simTick * 0.001);
  if (rc == 0) {
    plan.active = true;
    plan.landing = false;
    plan.trajectory = true;
  }
  return rc;
}

/* COMMAND_TAKEOFF_WITH_VELOCITY / LAND_WITH_VELOCITY: the duration from the height to go at
 * the velocity (hlCommander.vtoff / vland when it is not positive). */
int pbHostHlTakeoffWithVelocity(float height, int32_t relative, float yawRad, int32_t useCurrentYaw,
                                float velocity) {
  double from[3], fromYaw;
  hlCurrent(from, &fromYaw);
  const float target = relative ? height + (float)from[2] : height;
  const float v = velocity > 0.0f ? velocity : defaultTakeoffVelocity;
  const float duration = fabsf(target - (float)from[2]) / v;
  return useCurrentYaw ? crtpCommanderHighLevelTakeoff(target, duration)
                       : crtpCommanderHighLevelTakeoffYaw(target, duration, yawRad);
}

int pbHostHlLandWithVelocity(float height, int32_t relative, float yawRad, int32_t useCurrentYaw,
                             float velocity) {
  double from[3], fromYaw;
  hlCurrent(from, &fromYaw);
  const float target = relative ? (float)from[2] - height : height;
  const float v = velocity > 0.0f ? velocity : defaultLandingVelocity;
  const float duration = fabsf(target - (float)from[2]) / v;
  return useCurrentYaw ? crtpCommanderHighLevelLand(target, duration)
                       : crtpCommanderHighLevelLandYaw(target, duration, yawRad);
}

int32_t pbHostTrajMemWrite(uint32_t offset, const uint8_t* data, uint32_t length) {
  return pbTrajMemWrite(offset, data, length) ? 0 : -1;
}

int32_t pbHostTrajMemRead(uint32_t offset, uint8_t* out, uint32_t length) {
  return pbTrajMemRead(offset, out, length) ? 0 : -1;
}

/* --- battery ---------------------------------------------------------------------------- */
float pmGetBatteryVoltage(void) {
  return vbatLog;
}

/* The firmware's pm task: low power once the voltage has stayed below pm.lowVoltage
 * for 5 s (DEFAULT_BAT_LOW_DURATION_TO_TRIGGER_SEC of a Crazyflie 2.x). */
bool pmIsBatteryLow(void) {
  return pmStateLog == 3;
}

/* --- one physics tick ------------------------------------------------------------------- */
typedef struct {
  bool motorsOff;
  int modeXY, modeZ, modeYaw;  /* stab_mode_t */
  bool body;
  double pos[3], vel[3], yaw, yawRate;  /* m, m/s, rad, rad/s */
  /* Attitude setpoints (x/y disabled, roll/pitch absolute): the tilt's horizontal force. */
  bool tilt;
  double roll, pitch;                   /* rad; pitch in the legacy sign (nose up +) */
  double thrust;                        /* z disabled: 0..65535, hover at thrustBase */
} reference_t;

static void referenceFromSetpoint(const setpoint_t* sp, reference_t* r) {
  r->modeXY = sp->mode.x;
  r->modeZ = sp->mode.z;
  r->modeYaw = sp->mode.yaw;
  r->body = sp->velocity_body;
  r->pos[0] = sp->position.x;
  r->pos[1] = sp->position.y;
  r->pos[2] = sp->position.z;
  r->vel[0] = sp->velocity.x;
  r->vel[1] = sp->velocity.y;
  r->vel[2] = sp->velocity.z;
  r->yaw = (double)sp->attitude.yaw * HOST_PI / 180.0;
  r->yawRate = (double)sp->attitudeRate.yaw * HOST_PI / 180.0;
  r->motorsOff = sp->mode.z == modeDisable && sp->thrust <= 0.0f;
  r->thrust = sp->thrust;
  r->tilt = sp->mode.x == modeDisable && sp->mode.roll == modeAbs && sp->mode.pitch == modeAbs;
  r->roll = (double)sp->attitude.roll * HOST_PI / 180.0;
  r->pitch = (double)sp->attitude.pitch * HOST_PI / 180.0;
  if (sp->mode.quat == modeAbs) {
    /* Full state: the attitude quaternion's yaw is the yaw setpoint. */
    const double x = sp->attitudeQuaternion.x, y = sp->attitudeQuaternion.y;
    const double z = sp->attitudeQuaternion.z, w = sp->attitudeQuaternion.w;
    r->modeYaw = modeAbs;
    r->yaw = atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  }
}

/* The setpoint the controller gets this tick (stabilizer.c: HL planner,
 * commander, supervisor override); its age feeds the supervisor. */
static uint32_t setpointTick;

static void currentReference(reference_t* r) {
  memset(r, 0, sizeof(*r));
  const bool canFly = supervisorCanFly();
  if (!canFly) {
    plan.active = false; /* crtpCommanderBlock stops the planner */
  }
  if (canFly && priority <= COMMANDER_PRIORITY_HIGHLEVEL) {
    /* The HL planner feeds the commander at 100 Hz; stopped, it feeds "motors off". */
    priority = COMMANDER_PRIORITY_HIGHLEVEL;
    setpointTick = simTick - simTick % 10u;
    if (!plan.active) {
      r->motorsOff = true;
    } else {
      bool finished;
      hlEval(r->pos, r->vel, &r->yaw, &finished);
      r->modeXY = modeAbs;
      r->modeZ = modeAbs;
      r->modeYaw = modeAbs;
      if (finished && plan.landing) {
        plan.active = false; /* a finished landing stops the planner: motors off */
        r->motorsOff = true;
      }
    }
  } else if (priority > COMMANDER_PRIORITY_HIGHLEVEL) {
    referenceFromSetpoint(&streamSp, r);
    setpointTick = streamTick;
  } else {
    r->motorsOff = true; /* nothing feeds the commander: the null setpoint */
  }
  if (!canFly) {
    r->motorsOff = true; /* flight setpoints are not executed */
  }
  if (pbSupervisorLevelOut()) {
    /* Level out: x/y dropped (roll and pitch level: no horizontal force), yaw rate 0, z kept. */
    r->modeXY = modeDisable;
    r->modeYaw = modeVelocity;
    r->yawRate = 0.0;
  }
  if (!pbSupervisorMotorsAllowed()) {
    r->motorsOff = true;
  }
}

/* Uniform in [-1, 1): xorshift32, deterministic per drone (seeded by the radio id). */
static double noise(void) {
  noiseState ^= noiseState << 13;
  noiseState ^= noiseState >> 17;
  noiseState ^= noiseState << 5;
  return (double)noiseState / 2147483648.0 - 1.0;
}

/* Attitude, thrust, motors, IMU, Kalman state and battery as the firmware logs them. */
static void updateFirmwareLogs(void) {
  /* Specific force (m/s^2): what thrust must provide; the body z axis points along it. */
  const double f[3] = {accWorld[0], accWorld[1], accWorld[2] + GRAVITY};
  const double c = cos(estYaw), sn = sin(estYaw);
  const double fFwd = c * f[0] + sn * f[1], fLeft = -sn * f[0] + c * f[1];
  const bool thrusting = quad.motorsOn && quad.p[2] > 0.0;
  /* On the ground the drone sits level whatever the model's vertical contact force. */
  const double pitch = thrusting ? atan2(fFwd, f[2]) : 0.0;  /* nose down positive */
  const double roll = thrusting ? atan2(-fLeft, hypot(fFwd, f[2])) : 0.0;
  /* Estimator noise of a Crazyflie at rest: a few hundredths of a degree. */
  const double rollDeg = roll * 180.0 / HOST_PI + 0.03 * noise();
  const double pitchDeg = pitch * 180.0 / HOST_PI + 0.03 * noise();
  const double yawDeg = estYaw * 180.0 / HOST_PI;
  const double fNorm = upsideDown ? -GRAVITY : (quad.p[2] > 0.0 || quad.motorsOn ? sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) : GRAVITY);
  const double thrust = quad.motorsOn ? fmin(fmax(thrustBase * fNorm / GRAVITY, thrustMin), 65535.0) : 0.0;

  estLog[0] = (float)est[0];
  estLog[1] = (float)est[1];
  estLog[2] = (float)est[2];
  estLog[3] = (float)quad.v[0];
  estLog[4] = (float)quad.v[1];
  estLog[5] = (float)quad.v[2];
  for (int i = 0; i < 3; i++) {
    estLog[6 + i] = (float)(accWorld[i] / GRAVITY);
  }
  estLog[9] = (float)rollDeg;
  estLog[10] = (float)-pitchDeg; /* legacy CF2 sign: nose up positive */
  estLog[11] = (float)yawDeg;
  /* Quaternion of yaw, pitch, roll (ZYX), not in the legacy convention. */
  const double cy = cos(0.5 * estYaw), sy = sin(0.5 * estYaw);
  const double cp = cos(0.5 * pitch), sp = sin(0.5 * pitch);
  const double cr = cos(0.5 * roll), sr = sin(0.5 * roll);
  const double qw = cr * cp * cy + sr * sp * sy, qx = sr * cp * cy - cr * sp * sy;
  const double qy = cr * sp * cy + sr * cp * sy, qz = cr * cp * sy - sr * sp * cy;
  estLog[12] = (float)qx;
  estLog[13] = (float)qy;
  estLog[14] = (float)qz;
  estLog[15] = (float)qw;
  kalmanQLog[0] = (float)qw;
  kalmanQLog[1] = (float)qx;
  kalmanQLog[2] = (float)qy;
  kalmanQLog[3] = (float)qz;

  stabLog[0] = estLog[9];
  stabLog[1] = estLog[10];
  stabLog[2] = estLog[11];
  stabLog[3] = (float)thrust;
  for (int i = 0; i < 4; i++) {
    motorLog[i] = (uint16_t)thrust;
  }
  /* Accelerometer: the specific force along the body z axis, in g. */
  accLog[0] = 0.0f;
  accLog[1] = 0.0f;
  accLog[2] = (float)(fNorm / GRAVITY);
  gyroLog[0] = 0.0f;
  gyroLog[1] = 0.0f;
  gyroLog[2] = (float)(quad.yawRate * 180.0 / HOST_PI);
  kalmanStateLog[0] = (float)est[0];
  kalmanStateLog[1] = (float)est[1];
  kalmanStateLog[2] = (float)est[2];
  kalmanStateLog[3] = (float)(c * quad.v[0] + sn * quad.v[1]);
  kalmanStateLog[4] = (float)(-sn * quad.v[0] + c * quad.v[1]);
  kalmanStateLog[5] = (float)quad.v[2];

  vbatMvLog = (uint16_t)(vbatLog * 1000.0f);
}

/* The pm task, every 100 ms: charge level and low-power state (pm_stm32f4.c). */
static void pmTask(void) {
  /* Charge from voltage by the firmware's LiPo table: 0..90 % in 10 % steps. */
  static const float chargeCurve[10] = {3.00f, 3.78f, 3.83f, 3.87f, 3.89f,
                                        3.92f, 3.96f, 4.00f, 4.04f, 4.10f};
  int charge = 0;
  while (charge < 9 && vbatLog > chargeCurve[charge]) {
    charge++;
  }
  batteryLevelLog = (uint8_t)(vbatLog < chargeCurve[0] ? 0 : charge * 10);
  if (vbatLog > pmLowVoltage) {
    batteryLowTick = simTick;
  }
  pmStateLog = simTick - batteryLowTick > 5000u ? 3 : 0; /* lowPower : battery */
}

static double clampAbs(double x, double limit) {
  return x > limit ? limit : (x < -limit ? -limit : x);
}

static void physicsStep(double dt) {
  reference_t r;
  currentReference(&r);
  const double v0[3] = {quad.v[0], quad.v[1], quad.v[2]};
  for (int i = 0; i < 3; i++) {
    targetLog[i] = (float)r.pos[i];
    targetLog[3 + i] = (float)r.vel[i];
  }
  targetLog[6] = (float)(r.yaw * 180.0 / HOST_PI);
  quad.motorsOn = !r.motorsOff;
  if (r.motorsOff) {
    if (quad.p[2] > 0.0) {
      quad.v[2] -= GRAVITY * dt;
      quad.v[0] *= 0.999;
      quad.v[1] *= 0.999;
      for (int i = 0; i < 3; i++) {
        quad.p[i] += quad.v[i] * dt;
      }
      if (quad.p[2] <= 0.0) {
        quad.p[2] = 0.0; /* a touchdown: the supervisor judges tumbles, not speed */
        memset(quad.v, 0, sizeof(quad.v));
      }
    } else {
      memset(quad.v, 0, sizeof(quad.v));
    }
    quad.yawRate = 0.0;
  } else {
    double vRef[3] = {0.0, 0.0, 0.0};
    if (r.modeXY == modeAbs) {
      vRef[0] = r.vel[0] + model[PB_MODEL_KP_XY] * (r.pos[0] - est[0]);
      vRef[1] = r.vel[1] + model[PB_MODEL_KP_XY] * (r.pos[1] - est[1]);
    } else if (r.modeXY == modeDisable) {
      vRef[0] = quad.v[0] * 0.999; /* level: coast */
      vRef[1] = quad.v[1] * 0.999;
      if (r.tilt) {
        /* The tilt's horizontal force: forward for nose down (legacy pitch < 0), right for
         * roll > 0, in the estimated heading; as a velocity reference one lag ahead. */
        const double aFwd = -GRAVITY * tan(clampAbs(r.pitch, 1.0));
        const double aLeft = -GRAVITY * tan(clampAbs(r.roll, 1.0));
        const double c = cos(estYaw), sn = sin(estYaw);
        vRef[0] = quad.v[0] + (c * aFwd - sn * aLeft) * model[PB_MODEL_TAU_XY];
        vRef[1] = quad.v[1] + (sn * aFwd + c * aLeft) * model[PB_MODEL_TAU_XY];
      }
    } else if (r.modeXY == modeVelocity) {
      if (r.body) {
        const double c = cos(estYaw), s = sin(estYaw);
        vRef[0] = c * r.vel[0] - s * r.vel[1];
        vRef[1] = s * r.vel[0] + c * r.vel[1];
      } else {
        vRef[0] = r.vel[0];
        vRef[1] = r.vel[1];
      }
    }
    const double vxy = hypot(vRef[0], vRef[1]);
    if (vxy > model[PB_MODEL_VXY_MAX]) {
      vRef[0] *= model[PB_MODEL_VXY_MAX] / vxy;
      vRef[1] *= model[PB_MODEL_VXY_MAX] / vxy;
    }
    if (r.modeZ == modeAbs) {
      vRef[2] = r.vel[2] + model[PB_MODEL_KP_Z] * (r.pos[2] - est[2]);
    } else if (r.modeZ == modeVelocity) {
      vRef[2] = r.vel[2];
    } else {
      /* Thrust: vertical force against gravity, hovering at posCtlPid.thrustBase. */
      const double az = GRAVITY * (r.thrust / (double)thrustBase - 1.0);
      vRef[2] = quad.v[2] + az * model[PB_MODEL_TAU_Z];
    }
    vRef[2] = clampAbs(vRef[2], model[PB_MODEL_VZ_MAX]);
    double yawRateRef = 0.0;
    if (r.modeYaw == modeAbs) {
      yawRateRef = model[PB_MODEL_KP_YAW] * wrapPi(r.yaw - estYaw);
    } else if (r.modeYaw == modeVelocity) {
      yawRateRef = r.yawRate;
    }
    yawRateRef = clampAbs(yawRateRef, model[PB_MODEL_YAW_RATE_MAX]);

    double ax = (vRef[0] - quad.v[0]) / model[PB_MODEL_TAU_XY];
    double ay = (vRef[1] - quad.v[1]) / model[PB_MODEL_TAU_XY];
    const double a = hypot(ax, ay);
    if (a > model[PB_MODEL_ACC_MAX]) {
      ax *= model[PB_MODEL_ACC_MAX] / a;
      ay *= model[PB_MODEL_ACC_MAX] / a;
    }
    quad.v[0] += ax * dt;
    quad.v[1] += ay * dt;
    quad.v[2] += (vRef[2] - quad.v[2]) / model[PB_MODEL_TAU_Z] * dt;
    quad.yawRate += (yawRateRef - quad.yawRate) / model[PB_MODEL_TAU_YAW] * dt;
    for (int i = 0; i < 3; i++) {
      quad.p[i] += quad.v[i] * dt;
    }
    quad.yaw = wrapPi(quad.yaw + quad.yawRate * dt);
    if (quad.p[2] < 0.0) {
      quad.p[2] = 0.0;
      if (quad.v[2] < 0.0) {
        quad.v[2] = 0.0;
      }
    }
    flightSeconds += dt;
  }
  /* Estimator prediction (IMU): integrate the true motion. */
  for (int i = 0; i < 3; i++) {
    est[i] += quad.v[i] * dt;
  }
  estYaw = wrapPi(estYaw + quad.yawRate * dt);
  /* The positioning model: the covariance always, the estimate when a deck positions. */
  hostPosTick(simTick, quad.p, est);

  const double sincePoseS = poseEver ? (double)(simTick - poseTick) * 0.001 : 1e3;
  const double variance = fmin(1e-4 + 1e-2 * sincePoseS, 100.0);
  for (int i = 0; i < 3; i++) {
    kalmanVarLog[i] = (float)variance;
  }
  for (int i = 0; i < 3; i++) {
    accWorld[i] = (quad.v[i] - v0[i]) / dt;
  }
  updateFirmwareLogs();
  vbatLog = batteryOverride > 0.0f ? batteryOverride : (float)(4.1 - 0.004 * flightSeconds);
  if (simTick % 100u == 0u) {
    pmTask();
  }
  if (simTick % PB_SUPERVISOR_PERIOD_MS == 0u) {
    pbSupervisorInput_t in;
    memcpy(in.acc, accLog, sizeof(in.acc));
    in.thrustOverIdle = quad.motorsOn && (uint32_t)stabLog[3] > idleThrust;
    in.setpointAgeMs = simTick - setpointTick;
    in.hlPlannerState = plan.active ? (plan.landing ? 3 : 2) : 1;
    in.hlTrajectoryFinished = crtpCommanderHighLevelIsTrajectoryFinished();
    pbSupervisorUpdate(simTick, &in);
  }
}

/* --- exports for the simulation --------------------------------------------------------- */
int32_t pbHostInit(uint32_t bootTick, uint8_t id) {
  if (started) {
    return -1;
  }
  simTick = bootTick;
  radioId = id;
  noiseState = 0x9E3779B9u ^ ((uint32_t)id * 2654435761u);
  sem_init(&semApp, 0, 0);
  sem_init(&semHost, 0, 0);
  return 0;
}

int32_t pbHostSetModel(const double* params, int32_t n) {
  if (params == NULL || n != PB_MODEL_FIELDS) {
    return -1;
  }
  for (int i = 0; i < n; i++) {
    if (!(params[i] > 0.0) || !isfinite(params[i])) {
      return -(i + 2);
    }
  }
  memcpy(model, params, sizeof(model));
  return 0;
}

void pbHostPlace(double x, double y, double z, double yawRad) {
  quad.p[0] = x;
  quad.p[1] = y;
  quad.p[2] = z;
  quad.yaw = wrapPi(yawRad);
  est[0] = x;
  est[1] = y;
  est[2] = z;
  estYaw = quad.yaw;
  hostPosPlace();
}

int32_t pbHostStart(void) {
  if (started) {
    return -1;
  }
  /* The boot (sensor calibration, self-test, auto-arming) is over before simulated
   * time starts: the supervisor runs at rest until it is ready to fly. */
  const pbSupervisorInput_t atRest = {.acc = {0.0f, 0.0f, 1.0f}, .hlPlannerState = 1,
                                      .hlTrajectoryFinished = true};
  for (int i = 0; i < 8; i++) {
    pbSupervisorUpdate(simTick, &atRest);
  }
  batteryLowTick = simTick;
  pmTask();
  updateFirmwareLogs(); /* the logs show the placed drone before its first tick */
  if (pthread_create(&appThread, NULL, appThreadMain, NULL) != 0) {
    return -2;
  }
  started = 1;
  return 0;
}

static void runAppIfDue(void) {
  bool due = false;
  if (waitKind == WAIT_START) {
    due = true;
  } else if (waitKind == WAIT_DELAY) {
    due = (int32_t)(simTick - wakeTick) >= 0;
  } else if (waitKind == WAIT_APPRX) {
    due = appRxLen > 0 || (wakeTick != 0xffffffffu && (int32_t)(simTick - wakeTick) >= 0);
  }
  if (due) {
    waitKind = WAIT_RUNNING;
    sem_post(&semApp);
    sem_wait(&semHost);
  }
}

int32_t pbHostAdvance(uint32_t ms) {
  if (!started || waitKind == WAIT_EXITED) {
    return -1;
  }
  for (uint32_t i = 0; i < ms; i++) {
    simTick++;
    physicsStep(0.001);
    deliverP2P();
    runAppIfDue();
  }
  return 0;
}

void pbHostShutdown(void) {
  if (!started || shutdownFlag) {
    return;
  }
  shutdownFlag = 1;
  if (waitKind != WAIT_EXITED) {
    sem_post(&semApp);
    sem_wait(&semHost);
  }
  pthread_join(appThread, NULL);
}

uint32_t pbHostTick(void) {
  return simTick;
}

void pbHostGetTruth(double* out) {
  if (out == NULL) {
    return;
  }
  out[PB_TRUTH_X] = quad.p[0];
  out[PB_TRUTH_Y] = quad.p[1];
  out[PB_TRUTH_Z] = quad.p[2];
  out[PB_TRUTH_VX] = quad.v[0];
  out[PB_TRUTH_VY] = quad.v[1];
  out[PB_TRUTH_VZ] = quad.v[2];
  out[PB_TRUTH_YAW] = quad.yaw;
  out[PB_TRUTH_YAW_RATE] = quad.yawRate;
  out[PB_TRUTH_MOTORS_ON] = quad.motorsOn ? 1.0 : 0.0;
  out[PB_TRUTH_CRASHED] = supervisorIsCrashed() ? 1.0 : 0.0;
  /* Locked for good: the free-fall exception always becomes Locked at the next update. */
  out[PB_TRUTH_LOCKED] =
      supervisorIsLocked() || pbSupervisorState() == pbSupExceptFreeFall ? 1.0 : 0.0;
  out[PB_TRUTH_PRIORITY] = priority;
}

void pbHostExtPose(float x, float y, float z, float qx, float qy, float qz, float qw) {
  const double meas[3] = {x, y, z};
  const double w = qw, a = qx, b = qy, c = qz;
  const double yaw = atan2(2.0 * (w * c + a * b), 1.0 - 2.0 * (b * b + c * c));
  const double k = model[PB_MODEL_EST_GAIN] > 1.0 ? 1.0 : model[PB_MODEL_EST_GAIN];
  if (!poseEver) {
    memcpy(est, meas, sizeof(est));
    estYaw = yaw;
  } else {
    for (int i = 0; i < 3; i++) {
      est[i] += k * (meas[i] - est[i]);
    }
    estYaw = wrapPi(estYaw + k * wrapPi(yaw - estYaw));
  }
  memcpy(lastPose, meas, sizeof(lastPose));
  hostPosExternalPose((double)extPosStdDev);
  const float pose[7] = {x, y, z, qx, qy, qz, qw};
  memcpy(locSrvLog, pose, sizeof(locSrvLog));
  poseEver = true;
  poseTick = simTick;
  tickOfLastPacket = (uint16_t)simTick;
}

void pbHostSetBattery(float volts) {
  batteryOverride = volts;
  vbatLog = volts > 0.0f ? volts : vbatLog;
}

int32_t pbHostSetpoint(const setpoint_t* sp, int32_t prio) {
  if (sp == NULL || prio < 0 || prio > COMMANDER_PRIORITY_EXTRX) {
    return -1;
  }
  setpoint_t copy = *sp;
  commanderSetSetpoint(&copy, prio);
  return 0;
}

/* cflib send_hover_setpoint: body-frame vx, vy, yaw rate (deg/s), absolute z, at priority CRTP. */
int32_t pbHostHover(float vx, float vy, float yawRateDeg, float z) {
  setpoint_t sp;
  memset(&sp, 0, sizeof(sp));
  sp.mode.x = modeVelocity;
  sp.mode.y = modeVelocity;
  sp.mode.z = modeAbs;
  sp.mode.yaw = modeVelocity;
  sp.velocity.x = vx;
  sp.velocity.y = vy;
  sp.position.z = z;
  sp.attitudeRate.yaw = yawRateDeg;
  sp.velocity_body = true;
  return pbHostSetpoint(&sp, COMMANDER_PRIORITY_CRTP);
}

int32_t pbHostHlTakeoff(float height, float duration) { return crtpCommanderHighLevelTakeoff(height, duration); }
int32_t pbHostHlLand(float height, float duration) { return crtpCommanderHighLevelLand(height, duration); }
int32_t pbHostHlGoTo(float x, float y, float z, float yawRad, float duration, int32_t relative) {
  return crtpCommanderHighLevelGoTo(x, y, z, yawRad, duration, relative != 0);
}
int32_t pbHostHlStop(void) { return crtpCommanderHighLevelStop(); }
int32_t pbHostArm(int32_t arm) { return supervisorRequestArming(arm != 0) ? 0 : -1; }

/* The CRTP emergency stop: the supervisor locks at its next update (<= 40 ms). */
void pbHostEmergencyStop(void) {
  pbSupervisorEmergencyStop();
}

void pbHostEmergencyStopWatchdog(void) {
  pbSupervisorEmergencyStopWatchdog(simTick);
}

int32_t pbHostCrashRecovery(void) {
  return pbSupervisorRequestCrashRecovery(true) ? 0 : -1;
}

int32_t pbHostSupervisorState(void) {
  return (int32_t)pbSupervisorState();
}

void pbHostSetUpsideDown(int32_t flipped) {
  upsideDown = flipped != 0;
}

int32_t pbHostSizeofSetpoint(void) {
  return (int32_t)sizeof(setpoint_t);
}

/* The firmware's params and logs the host models (names and types as the firmware's;
 * the virtual drone's TOC is the firmware's full list, see sitl/firmware_toc.py). */
PARAM_GROUP_START(stabilizer)
PARAM_ADD_CORE(PARAM_UINT8, estimator, &estimatorType)
PARAM_ADD_CORE(PARAM_UINT8, controller, &controllerType)
PARAM_GROUP_STOP(stabilizer)

PARAM_GROUP_START(kalman)
PARAM_ADD_FULL(PARAM_UINT8 | PARAM_CORE, resetEstimation, &resetEstimation, resetEstimationCb, 0)
PARAM_ADD_CORE(PARAM_FLOAT, initialX, &initialPos[0])
PARAM_ADD_CORE(PARAM_FLOAT, initialY, &initialPos[1])
PARAM_ADD_CORE(PARAM_FLOAT, initialZ, &initialPos[2])
PARAM_ADD_CORE(PARAM_FLOAT, initialYaw, &initialPos[3])
PARAM_GROUP_STOP(kalman)

PARAM_GROUP_START(locSrv)
PARAM_ADD_CORE(PARAM_FLOAT, extPosStdDev, &extPosStdDev)
PARAM_ADD_CORE(PARAM_FLOAT, extQuatStdDev, &extQuatStdDev)
PARAM_GROUP_STOP(locSrv)

PARAM_GROUP_START(pm)
PARAM_ADD_CORE(PARAM_FLOAT | PARAM_PERSISTENT, lowVoltage, &pmLowVoltage)
PARAM_ADD_CORE(PARAM_FLOAT | PARAM_PERSISTENT, criticalLowVoltage, &pmCriticalLowVoltage)
PARAM_GROUP_STOP(pm)

PARAM_GROUP_START(posCtlPid)
PARAM_ADD(PARAM_UINT16 | PARAM_PERSISTENT, thrustBase, &thrustBase)
PARAM_ADD(PARAM_UINT16 | PARAM_PERSISTENT, thrustMin, &thrustMin)
PARAM_GROUP_STOP(posCtlPid)

PARAM_GROUP_START(powerDist)
PARAM_ADD_CORE(PARAM_UINT32 | PARAM_PERSISTENT, idleThrust, &idleThrust)
PARAM_GROUP_STOP(powerDist)

PARAM_GROUP_START(hlCommander)
PARAM_ADD_CORE(PARAM_FLOAT, vtoff, &defaultTakeoffVelocity)
PARAM_ADD_CORE(PARAM_FLOAT, vland, &defaultLandingVelocity)
PARAM_ADD_CORE(PARAM_UINT8, groupmask, &groupMask)
PARAM_GROUP_STOP(hlCommander)

LOG_GROUP_START(stateEstimate)
LOG_ADD_CORE(LOG_FLOAT, x, &estLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &estLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &estLog[2])
LOG_ADD_CORE(LOG_FLOAT, vx, &estLog[3])
LOG_ADD_CORE(LOG_FLOAT, vy, &estLog[4])
LOG_ADD_CORE(LOG_FLOAT, vz, &estLog[5])
LOG_ADD_CORE(LOG_FLOAT, ax, &estLog[6])
LOG_ADD_CORE(LOG_FLOAT, ay, &estLog[7])
LOG_ADD_CORE(LOG_FLOAT, az, &estLog[8])
LOG_ADD_CORE(LOG_FLOAT, roll, &estLog[9])
LOG_ADD_CORE(LOG_FLOAT, pitch, &estLog[10])
LOG_ADD_CORE(LOG_FLOAT, yaw, &estLog[11])
LOG_ADD_CORE(LOG_FLOAT, qx, &estLog[12])
LOG_ADD_CORE(LOG_FLOAT, qy, &estLog[13])
LOG_ADD_CORE(LOG_FLOAT, qz, &estLog[14])
LOG_ADD_CORE(LOG_FLOAT, qw, &estLog[15])
LOG_GROUP_STOP(stateEstimate)

LOG_GROUP_START(stabilizer)
LOG_ADD(LOG_FLOAT, roll, &stabLog[0])
LOG_ADD(LOG_FLOAT, pitch, &stabLog[1])
LOG_ADD(LOG_FLOAT, yaw, &stabLog[2])
LOG_ADD(LOG_FLOAT, thrust, &stabLog[3])
LOG_GROUP_STOP(stabilizer)

LOG_GROUP_START(motor)
LOG_ADD_CORE(LOG_UINT16, m1, &motorLog[0])
LOG_ADD_CORE(LOG_UINT16, m2, &motorLog[1])
LOG_ADD_CORE(LOG_UINT16, m3, &motorLog[2])
LOG_ADD_CORE(LOG_UINT16, m4, &motorLog[3])
LOG_GROUP_STOP(motor)

LOG_GROUP_START(acc)
LOG_ADD_CORE(LOG_FLOAT, x, &accLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &accLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &accLog[2])
LOG_GROUP_STOP(acc)

LOG_GROUP_START(gyro)
LOG_ADD_CORE(LOG_FLOAT, x, &gyroLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &gyroLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &gyroLog[2])
LOG_GROUP_STOP(gyro)

LOG_GROUP_START(kalman)
LOG_ADD(LOG_FLOAT, stateX, &kalmanStateLog[0])
LOG_ADD(LOG_FLOAT, stateY, &kalmanStateLog[1])
LOG_ADD(LOG_FLOAT, stateZ, &kalmanStateLog[2])
LOG_ADD(LOG_FLOAT, statePX, &kalmanStateLog[3])
LOG_ADD(LOG_FLOAT, statePY, &kalmanStateLog[4])
LOG_ADD(LOG_FLOAT, statePZ, &kalmanStateLog[5])
LOG_ADD(LOG_FLOAT, varPX, &kalmanVarLog[0])
LOG_ADD(LOG_FLOAT, varPY, &kalmanVarLog[1])
LOG_ADD(LOG_FLOAT, varPZ, &kalmanVarLog[2])
LOG_ADD(LOG_FLOAT, q0, &kalmanQLog[0])
LOG_ADD(LOG_FLOAT, q1, &kalmanQLog[1])
LOG_ADD(LOG_FLOAT, q2, &kalmanQLog[2])
LOG_ADD(LOG_FLOAT, q3, &kalmanQLog[3])
LOG_GROUP_STOP(kalman)

LOG_GROUP_START(pm)
LOG_ADD_CORE(LOG_FLOAT, vbat, &vbatLog)
LOG_ADD(LOG_UINT16, vbatMV, &vbatMvLog)
LOG_ADD_CORE(LOG_INT8, state, &pmStateLog)
LOG_ADD_CORE(LOG_UINT8, batteryLevel, &batteryLevelLog)
LOG_GROUP_STOP(pm)

LOG_GROUP_START(ctrltarget)
LOG_ADD_CORE(LOG_FLOAT, x, &targetLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &targetLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &targetLog[2])
LOG_ADD_CORE(LOG_FLOAT, vx, &targetLog[3])
LOG_ADD_CORE(LOG_FLOAT, vy, &targetLog[4])
LOG_ADD_CORE(LOG_FLOAT, vz, &targetLog[5])
LOG_ADD_CORE(LOG_FLOAT, yaw, &targetLog[6])
LOG_GROUP_STOP(ctrltarget)

LOG_GROUP_START(locSrvZ)
LOG_ADD_CORE(LOG_UINT16, tick, &tickOfLastPacket)
LOG_GROUP_STOP(locSrvZ)

LOG_GROUP_START(locSrv)
LOG_ADD_CORE(LOG_FLOAT, x, &locSrvLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &locSrvLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &locSrvLog[2])
LOG_ADD_CORE(LOG_FLOAT, qx, &locSrvLog[3])
LOG_ADD_CORE(LOG_FLOAT, qy, &locSrvLog[4])
LOG_ADD_CORE(LOG_FLOAT, qz, &locSrvLog[5])
LOG_ADD_CORE(LOG_FLOAT, qw, &locSrvLog[6])
LOG_GROUP_STOP(locSrv)
