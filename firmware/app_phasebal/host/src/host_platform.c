/**
 * @file host_platform.c
 * Host implementation of the crazyflie-firmware API subset app_phasebal uses
 * (declarations in host/include/), plus a quadrotor response model, a
 * MoCap-fed estimator and a lock-step scheduler (host_platform.h).
 *
 * Host-only: double precision and pthreads are fine here. Nothing in this
 * file is firmware code; behaviour follows docs/FIRMWARE_FACTS.md:
 *  - commander: the highest priority wins; a setpoint at priority > HIGHLEVEL
 *    stops the HL planner; commanderRelaxPriority drops to LOWEST; a stopped
 *    planner outputs "motors off"; a streamed setpoint older than 500 ms
 *    loses its priority (as the firmware's commander overwrites the priority
 *    with DISABLE) and levels the drone (x/y velocity 0, z held) until a new
 *    stream or an HL command takes over; older than 2000 ms it stops the
 *    motors, and the supervisor locks if the drone was flying.
 *  - HL commander: smooth (minimum-jerk) takeoff / go-to / land segments
 *    planned from the current state; a finished landing stops the motors.
 *  - response model: velocity and yaw-rate tracking with first-order lags,
 *    acceleration / velocity / yaw-rate limits of a Crazyflie 2.x with the
 *    PID controller (pbHostSetModel); body-frame velocity is rotated by the
 *    estimated yaw, as the firmware does.
 *  - estimator: IMU-aided prediction (true velocity and yaw rate) corrected
 *    towards each external pose; locSrvZ.tick records the pose's tick.
 */
#define _GNU_SOURCE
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
#define WATCHDOG_LEVEL_MS 500u
#define WATCHDOG_SHUTDOWN_MS 2000u
#define BATTERY_LOW_V 3.2f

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

void paramSetInt(paramVarId_t varid, int valuei) {
  struct param_s* p = paramAt(varid.index, NULL);
  if (p) {
    paramAssign(p, valuei);
  }
}

void paramSetFloat(paramVarId_t varid, float valuef) {
  struct param_s* p = paramAt(varid.index, NULL);
  if (p) {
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
static float estLog[13];            /* x y z vx vy vz roll pitch yaw(deg) qx qy qz qw */
static float vbatLog = 4.1f;
static uint16_t supervisorInfo;

/* --- estimator, response model, commander, HL planner --------------------------------- */
typedef struct {
  double p[3], v[3], yaw, yawRate;
  bool motorsOn, crashed, locked, emergency, armed;
} simQuad_t;

typedef struct {
  bool active;       /* producing setpoints */
  bool landing;      /* the active segment is a landing */
  double p0[3], p1[3], yaw0, yaw1;
  uint32_t t0;
  double duration;
} hlPlan_t;

static simQuad_t quad = {.armed = true};
static double est[3], estYaw, lastPose[3];
static bool poseEver;
static hlPlan_t plan;
static setpoint_t streamSp;
static int priority = COMMANDER_PRIORITY_LOWEST;
static uint32_t streamTick;
/* The watchdog dropped the stream's priority; its levelled setpoint holds. */
static bool streamStale;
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

static void resetEstimationCb(void) {
  if (resetEstimation) {
    if (poseEver) {
      memcpy(est, lastPose, sizeof(est));
    }
    const double initial[3] = {0.0, 0.0, 0.0}; /* kalman.initialX/Y/Z */
    hostPosEstimatorReset(initial, quad.p);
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
  plan.duration = duration > 0.05 ? duration : 0.05;
  plan.landing = landing;
  plan.active = true;
}

/* Minimum-jerk segment: position, velocity, yaw at the current tick. */
static void hlEval(double p[3], double v[3], double* yaw, bool* finished) {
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
  if (plan.active) {
    double v[3];
    bool finished;
    hlEval(p, v, yaw, &finished);
  } else {
    memcpy(p, est, sizeof(est));
    *yaw = estYaw;
  }
}

void commanderSetSetpoint(setpoint_t* setpoint, int prio) {
  if (setpoint == NULL || prio < priority) {
    return;
  }
  streamSp = *setpoint;
  streamSp.timestamp = simTick;
  streamTick = simTick;
  streamStale = false;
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
  streamStale = false;
}

uint32_t commanderGetInactivityTime(void) {
  return simTick - streamTick;
}

bool crtpCommanderHighLevelIsStopped() {
  return !plan.active;
}

int crtpCommanderHighLevelTakeoffYaw(const float height, const float duration, const float yaw) {
  if (quad.locked || !(duration > 0.0f)) {
    return -1;
  }
  double from[3], fromYaw;
  memcpy(from, est, sizeof(from));
  fromYaw = estYaw;
  if (plan.active) {
    hlCurrent(from, &fromYaw);
  }
  const double to[3] = {from[0], from[1], (double)height};
  hlPlanFrom(from, fromYaw, to, (double)yaw, (double)duration, false);
  return 0;
}

int crtpCommanderHighLevelTakeoff(const float height, const float duration) {
  return crtpCommanderHighLevelTakeoffYaw(height, duration, (float)estYaw);
}

int crtpCommanderHighLevelLandYaw(const float height, const float duration, const float yaw) {
  if (!(duration > 0.0f)) {
    return -1;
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
  if (quad.locked || !(duration > 0.0f)) {
    return -1;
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
  return (double)(simTick - plan.t0) * 0.001 >= plan.duration;
}

/* --- supervisor and battery ------------------------------------------------------------ */
static bool isFlying(void) {
  return quad.motorsOn && quad.p[2] > 0.03;
}

bool supervisorCanFly(void) { return !quad.locked && !quad.crashed; }
bool supervisorIsFlying(void) { return isFlying(); }
bool supervisorIsTumbled(void) { return quad.crashed; }
bool supervisorIsArmed() { return quad.armed; }
bool supervisorIsLocked() { return quad.locked; }
bool supervisorIsCrashed() { return quad.crashed; }

bool supervisorRequestArming(const bool doArm) {
  if (quad.locked) {
    return false;
  }
  quad.armed = doArm;
  return true;
}

uint16_t supervisorGetInfoBitfield(void) {
  return supervisorInfo;
}

float pmGetBatteryVoltage(void) {
  return vbatLog;
}

bool pmIsBatteryLow(void) {
  return vbatLog < BATTERY_LOW_V;
}

/* --- one physics tick ------------------------------------------------------------------- */
typedef struct {
  bool motorsOff;
  int modeXY, modeZ, modeYaw;  /* stab_mode_t */
  bool body;
  double pos[3], vel[3], yaw, yawRate;  /* m, m/s, rad, rad/s */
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
}

static void currentReference(reference_t* r) {
  memset(r, 0, sizeof(*r));
  if (quad.emergency || quad.locked || quad.crashed || !quad.armed) {
    r->motorsOff = true;
    return;
  }
  const uint32_t age = simTick - streamTick;
  if (priority > COMMANDER_PRIORITY_HIGHLEVEL && age > WATCHDOG_LEVEL_MS) {
    priority = COMMANDER_PRIORITY_LOWEST;
    streamStale = true;
  }
  if (priority > COMMANDER_PRIORITY_HIGHLEVEL || (streamStale && !plan.active)) {
    if (age > WATCHDOG_SHUTDOWN_MS) {
      if (quad.motorsOn) {
        quad.locked = true; /* in flight: the supervisor locks until reboot */
      }
      streamStale = false;
      r->motorsOff = true;
      return;
    }
    referenceFromSetpoint(&streamSp, r);
    if (age > WATCHDOG_LEVEL_MS) {
      /* Level out: x/y dropped (velocity 0), z held. */
      r->modeXY = modeVelocity;
      r->vel[0] = r->vel[1] = 0.0;
      r->body = false;
      r->modeYaw = modeVelocity;
      r->yawRate = 0.0;
    }
    return;
  }
  if (!plan.active) {
    r->motorsOff = true; /* a stopped planner outputs "motors off" */
    return;
  }
  bool finished;
  hlEval(r->pos, r->vel, &r->yaw, &finished);
  r->modeXY = modeAbs;
  r->modeZ = modeAbs;
  r->modeYaw = modeAbs;
  if (finished && plan.landing) {
    plan.active = false; /* a finished landing stops the motors */
    r->motorsOff = true;
  }
}

static double clampAbs(double x, double limit) {
  return x > limit ? limit : (x < -limit ? -limit : x);
}

static void physicsStep(double dt) {
  reference_t r;
  currentReference(&r);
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
        if (quad.v[2] < -1.0) {
          quad.crashed = true; /* fell from height */
        }
        quad.p[2] = 0.0;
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
  estLog[0] = (float)est[0];
  estLog[1] = (float)est[1];
  estLog[2] = (float)est[2];
  estLog[3] = (float)quad.v[0];
  estLog[4] = (float)quad.v[1];
  estLog[5] = (float)quad.v[2];
  estLog[6] = 0.0f;
  estLog[7] = 0.0f;
  estLog[8] = (float)(estYaw * 180.0 / HOST_PI);
  estLog[9] = 0.0f;
  estLog[10] = 0.0f;
  estLog[11] = (float)sin(0.5 * estYaw);
  estLog[12] = (float)cos(0.5 * estYaw);
  vbatLog = batteryOverride > 0.0f ? batteryOverride : (float)(4.1 - 0.004 * flightSeconds);
  supervisorInfo = (uint16_t)((supervisorCanFly() ? 0x0001 : 0) | (quad.armed ? 0x0002 : 0) | 0x0004 |
                              (supervisorCanFly() ? 0x0008 : 0) | (isFlying() ? 0x0010 : 0) |
                              (quad.crashed ? 0x0020 : 0) | (quad.locked ? 0x0040 : 0) |
                              (quad.crashed ? 0x0080 : 0) | (plan.active ? 0x0100 : 0) |
                              (crtpCommanderHighLevelIsTrajectoryFinished() ? 0x0200 : 0) |
                              (!plan.active ? 0x0400 : 0));
}

/* --- exports for the simulation --------------------------------------------------------- */
int32_t pbHostInit(uint32_t bootTick, uint8_t id) {
  if (started) {
    return -1;
  }
  simTick = bootTick;
  radioId = id;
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
  out[PB_TRUTH_CRASHED] = quad.crashed ? 1.0 : 0.0;
  out[PB_TRUTH_LOCKED] = quad.locked ? 1.0 : 0.0;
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

void pbHostEmergencyStop(void) {
  quad.emergency = true;
  quad.locked = true;
}

int32_t pbHostSizeofSetpoint(void) {
  return (int32_t)sizeof(setpoint_t);
}

PARAM_GROUP_START(stabilizer)
PARAM_ADD_CORE(PARAM_UINT8, estimator, &estimatorType)
PARAM_ADD_CORE(PARAM_UINT8, controller, &controllerType)
PARAM_GROUP_STOP(stabilizer)

PARAM_GROUP_START(kalman)
PARAM_ADD_FULL(PARAM_UINT8 | PARAM_CORE, resetEstimation, &resetEstimation, resetEstimationCb, 0)
PARAM_GROUP_STOP(kalman)

PARAM_GROUP_START(locSrv)
PARAM_ADD_CORE(PARAM_FLOAT, extPosStdDev, &extPosStdDev)
PARAM_ADD_CORE(PARAM_FLOAT, extQuatStdDev, &extQuatStdDev)
PARAM_GROUP_STOP(locSrv)

LOG_GROUP_START(stateEstimate)
LOG_ADD_CORE(LOG_FLOAT, x, &estLog[0])
LOG_ADD_CORE(LOG_FLOAT, y, &estLog[1])
LOG_ADD_CORE(LOG_FLOAT, z, &estLog[2])
LOG_ADD_CORE(LOG_FLOAT, vx, &estLog[3])
LOG_ADD_CORE(LOG_FLOAT, vy, &estLog[4])
LOG_ADD_CORE(LOG_FLOAT, vz, &estLog[5])
LOG_ADD_CORE(LOG_FLOAT, roll, &estLog[6])
LOG_ADD_CORE(LOG_FLOAT, pitch, &estLog[7])
LOG_ADD_CORE(LOG_FLOAT, yaw, &estLog[8])
LOG_ADD_CORE(LOG_FLOAT, qx, &estLog[9])
LOG_ADD_CORE(LOG_FLOAT, qy, &estLog[10])
LOG_ADD_CORE(LOG_FLOAT, qz, &estLog[11])
LOG_ADD_CORE(LOG_FLOAT, qw, &estLog[12])
LOG_GROUP_STOP(stateEstimate)

LOG_GROUP_START(kalman)
LOG_ADD_CORE(LOG_FLOAT, varPX, &kalmanVarLog[0])
LOG_ADD_CORE(LOG_FLOAT, varPY, &kalmanVarLog[1])
LOG_ADD_CORE(LOG_FLOAT, varPZ, &kalmanVarLog[2])
LOG_GROUP_STOP(kalman)

LOG_GROUP_START(pm)
LOG_ADD_CORE(LOG_FLOAT, vbat, &vbatLog)
LOG_GROUP_STOP(pm)

LOG_GROUP_START(supervisor)
LOG_ADD(LOG_UINT16, info, &supervisorInfo)
LOG_GROUP_STOP(supervisor)

LOG_GROUP_START(locSrvZ)
LOG_ADD_CORE(LOG_UINT16, tick, &tickOfLastPacket)
LOG_GROUP_STOP(locSrvZ)
