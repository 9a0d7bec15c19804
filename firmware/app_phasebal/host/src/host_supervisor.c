/**
 * @file host_supervisor.c
 * Host model of the firmware supervisor (see host_supervisor.h). Rules, as
 * crazyflie-firmware 2026.08 applies them on a Crazyflie 2.1 (auto-arming,
 * no DSHOT, crash detection by acceleration off):
 *  - flying = a motor above the idle thrust within the last 2 s;
 *  - tumbled = accelerometer z below 0.5 g for over 1 s, or below -0.2 g
 *    (upside down) for over 0.1 s; free fall (all axes under 0.1 g) restarts
 *    the clock. A landing with the motors cut is a free fall, then 1 g up: not
 *    a tumble, so not a crash;
 *  - crashed = tumbled while flying; recovery (CRTP) clears it once the drone
 *    is no longer tumbled;
 *  - locked (reboot needed) after an emergency stop (CRTP, the emergency-stop
 *    watchdog, or stabilizer.stop) or a setpoint older than 2 s in flight;
 *    older than 0.5 s in flight levels the drone out;
 *  - auto-arming: checks passed -> armed -> arming -> ready to fly; ready to
 *    fly for 30 s without flying, or 3 s after a landing, disarms and re-arms.
 * Each state transition runs the firmware's post-transition actions and
 * prints its console line.
 */
#include "host_supervisor.h"

#include <math.h>
#include <stddef.h>

#include "debug.h"
#include "log.h"
#include "param.h"
#include "supervisor.h"

#undef DEBUG_MODULE
#define DEBUG_MODULE "SUP"

/* Condition bits (supervisorConditions_t order). */
enum {
  cArmed = 1u << 0, cIsFlying = 1u << 1, cIsTumbled = 1u << 2, cWdtWarning = 1u << 3,
  cWdtTimeout = 1u << 4, cEmergencyStop = 1u << 5, cIsCrashed = 1u << 6,
  cPreflightTimeout = 1u << 7, cLandingTimeout = 1u << 8, cDeckFault = 1u << 9,
  cRpmAtArmingValid = 1u << 10, cSpinupTimeout = 1u << 11, cMotorsNotResponding = 1u << 12,
};

#define IS_FLYING_HYSTERESIS_MS 2000u
#define WDT_STABILIZE_MS 500u
#define WDT_SHUTDOWN_MS 2000u
#define EMERGENCY_STOP_WATCHDOG_MS 1000u
#define TILT_ACC_Z 0.5f
#define TILT_TIME_MS 1000u
#define UPSIDE_DOWN_ACC_Z (-0.2f)
#define UPSIDE_DOWN_TIME_MS 100u
#define FREE_FALL_G 0.1f

/* A transition fires when its trigger matches and its blocker does not.
 * ALL: every bit of `bits` set and none of `negated`; ANY: one bit of
 * `bits` set or one bit of `negated` clear. */
typedef enum { NEVER = 0, ALWAYS, ALL, ANY } combiner_t;
typedef struct {
  pbSupervisorState_t to;
  uint32_t trig, negTrig;
  combiner_t trigComb;
  uint32_t block, negBlock;
  combiner_t blockComb;
} transition_t;

#define MAX_TRANSITIONS 5
typedef struct {
  int n;
  transition_t t[MAX_TRANSITIONS];
} transitions_t;

static const transitions_t table[pbSupNrOfStates] = {
  [pbSupNotInitialized] = {1, {{pbSupPreFlChecksNotPassed, 0, 0, ALWAYS, 0, 0, NEVER}}},
  [pbSupPreFlChecksNotPassed] = {2, {
      {pbSupExceptFreeFall, cEmergencyStop, 0, ANY, 0, 0, NEVER},
      {pbSupPreFlChecksPassed, 0, 0, ALWAYS, cIsTumbled | cDeckFault, 0, ANY}}},
  [pbSupPreFlChecksPassed] = {3, {
      {pbSupExceptFreeFall, cEmergencyStop, 0, ANY, 0, 0, NEVER},
      {pbSupPreFlChecksNotPassed, cIsTumbled | cDeckFault, 0, ANY, 0, 0, NEVER},
      {pbSupArming, cArmed, 0, ALL, cIsTumbled, 0, ANY}}},
  [pbSupArming] = {3, {
      {pbSupExceptFreeFall, cEmergencyStop, 0, ANY, 0, 0, NEVER},
      {pbSupPreFlChecksNotPassed, cIsTumbled | cSpinupTimeout, cArmed, ANY, 0, 0, NEVER},
      {pbSupReadyToFly, cRpmAtArmingValid, 0, ALL, 0, 0, NEVER}}},
  [pbSupReadyToFly] = {3, {
      {pbSupExceptFreeFall, cEmergencyStop | cMotorsNotResponding, 0, ANY, 0, 0, NEVER},
      {pbSupPreFlChecksNotPassed, cIsTumbled | cPreflightTimeout | cDeckFault, cArmed, ANY, 0, 0,
       NEVER},
      {pbSupFlying, cIsFlying, 0, ALL, 0, 0, NEVER}}},
  [pbSupFlying] = {5, {
      {pbSupExceptFreeFall, cWdtTimeout | cEmergencyStop | cDeckFault | cMotorsNotResponding, 0,
       ANY, 0, 0, NEVER},
      {pbSupCrashed, cIsTumbled, 0, ANY, 0, 0, NEVER},
      {pbSupReset, 0, cArmed, ALL, 0, 0, NEVER},
      {pbSupWarningLevelOut, cWdtWarning, 0, ALL, 0, 0, NEVER},
      {pbSupLanded, 0, cIsFlying, ALL, 0, 0, NEVER}}},
  [pbSupLanded] = {3, {
      {pbSupReset, cLandingTimeout, cArmed, ANY, 0, 0, NEVER},
      {pbSupExceptFreeFall, cMotorsNotResponding, 0, ALL, 0, 0, NEVER},
      {pbSupFlying, cIsFlying, 0, ALL, 0, 0, NEVER}}},
  [pbSupReset] = {1, {{pbSupPreFlChecksNotPassed, 0, 0, ALWAYS, 0, 0, NEVER}}},
  [pbSupWarningLevelOut] = {3, {
      {pbSupExceptFreeFall, cWdtTimeout | cIsTumbled | cEmergencyStop | cDeckFault, 0, ANY, 0, 0,
       NEVER},
      {pbSupExceptFreeFall, cMotorsNotResponding, 0, ALL, 0, 0, NEVER},
      {pbSupFlying, 0, cWdtWarning | cWdtTimeout, ALL, 0, 0, NEVER}}},
  [pbSupExceptFreeFall] = {1, {{pbSupLocked, 0, 0, ALWAYS, 0, 0, NEVER}}},
  [pbSupLocked] = {1, {{pbSupLocked, 0, 0, NEVER, 0, 0, ALWAYS}}},
  [pbSupCrashed] = {2, {
      {pbSupPreFlChecksNotPassed, 0, cIsCrashed | cIsTumbled, ALL, 0, 0, NEVER},
      {pbSupLocked, cEmergencyStop, 0, ALL, 0, 0, NEVER}}},
};

static const char* const stateNames[pbSupNrOfStates] = {
    "Not initialized", "Pre-flight checks not passed", "Pre-flight checks passed", "Arming",
    "Ready to fly", "Flying", "Landed", "Reset", "Warning, level out", "Exception, free fall",
    "Locked", "Crashed",
};

static struct {
  pbSupervisorState_t state;
  bool canFly, isFlying, isTumbled, isArmed, isCrashed;
  uint16_t info;
  uint32_t tumbleStartTick, thrustTick, armingTick, landingTick, spinupTick;
  uint32_t estopWatchdogTick;
  bool estopRequested;
  uint32_t conditions;
} sup;

/* Params of the supervisor group, stabilizer.stop, and the logs (firmware defaults). */
static uint8_t paramEmergencyStop;
static uint8_t doInfoDump;
static uint16_t preflightTimeoutMs = 30000;
static uint16_t landingTimeoutMs = 3000;
static uint8_t tumbleCheckEnabled = 1;
static uint16_t spinupTimeoutMs = 2000;
static float crashDetectionGs = 0.0f;
static float accNorm;

static bool matches(uint32_t c, uint32_t bits, uint32_t negated, combiner_t comb) {
  switch (comb) {
    case ALWAYS: return true;
    case ALL: return (~c & bits) == 0 && (c & negated) == 0;
    case ANY: return (c & bits) != 0 || (~c & negated) != 0;
    case NEVER:
    default: return false;
  }
}

static bool tumbled(const pbSupervisorInput_t* in, uint32_t tick) {
  accNorm = sqrtf(in->acc[0] * in->acc[0] + in->acc[1] * in->acc[1] + in->acc[2] * in->acc[2]);
  if (crashDetectionGs > 0.0f && fabsf(accNorm - 1.0f) > crashDetectionGs) {
    DEBUG_PRINT("Crash detected @ %.2f Gs (max %.2f)\n", (double)accNorm, (double)crashDetectionGs);
    return true;
  }
  if (fabsf(in->acc[0]) < FREE_FALL_G && fabsf(in->acc[1]) < FREE_FALL_G &&
      fabsf(in->acc[2]) < FREE_FALL_G) {
    sup.tumbleStartTick = 0; /* free fall is a valid flight mode */
  }
  if (!(in->acc[2] < TILT_ACC_Z)) {
    sup.tumbleStartTick = 0;
    return false;
  }
  if (sup.tumbleStartTick == 0) {
    sup.tumbleStartTick = tick;
  }
  const uint32_t t = tick - sup.tumbleStartTick;
  return (in->acc[2] < UPSIDE_DOWN_ACC_Z && t > UPSIDE_DOWN_TIME_MS) || t > TILT_TIME_MS;
}

static uint32_t conditions(const pbSupervisorInput_t* in, uint32_t tick) {
  uint32_t c = cRpmAtArmingValid; /* no RPM feedback on a Crazyflie 2.1 */
  if (sup.isArmed) {
    c |= cArmed;
  }
  if (in->thrustOverIdle) {
    sup.thrustTick = tick;
  }
  if (sup.thrustTick != 0 && tick - sup.thrustTick < IS_FLYING_HYSTERESIS_MS) {
    c |= cIsFlying;
  }
  if (tumbled(in, tick) && tumbleCheckEnabled) {
    c |= cIsTumbled;
  }
  if (in->setpointAgeMs > WDT_STABILIZE_MS) {
    c |= cWdtWarning;
  }
  if (in->setpointAgeMs > WDT_SHUTDOWN_MS) {
    c |= cWdtTimeout;
  }
  if ((sup.estopWatchdogTick != 0 && tick >= sup.estopWatchdogTick + EMERGENCY_STOP_WATCHDOG_MS) ||
      sup.estopRequested || paramEmergencyStop) {
    c |= cEmergencyStop;
  }
  if (sup.isCrashed) {
    c |= cIsCrashed;
  }
  if (sup.state == pbSupReadyToFly && tick - sup.armingTick > preflightTimeoutMs) {
    c |= cPreflightTimeout;
  }
  if (sup.landingTick != 0 && tick - sup.landingTick > landingTimeoutMs) {
    c |= cLandingTimeout;
  }
  if (sup.state == pbSupArming && sup.spinupTick != 0 && tick - sup.spinupTick > spinupTimeoutMs) {
    c |= cSpinupTimeout;
  }
  return c;
}

static bool canArm(void) { return sup.state == pbSupPreFlChecksPassed; }

bool supervisorRequestArming(const bool doArm) {
  if (doArm == sup.isArmed) {
    return true;
  }
  if (doArm && !canArm()) {
    return false;
  }
  sup.isArmed = doArm;
  return true;
}

bool pbSupervisorRequestCrashRecovery(bool doRecovery) {
  if (doRecovery && !sup.isCrashed) {
    return true;
  }
  if (doRecovery && !sup.isTumbled) {
    sup.isCrashed = false;
    return true;
  }
  if (!doRecovery) {
    sup.isCrashed = true;
    return true;
  }
  return false;
}

static void afterTransition(pbSupervisorState_t from, uint32_t tick) {
  const pbSupervisorState_t to = sup.state;
  sup.spinupTick = to == pbSupArming ? tick : 0;
  if (to == pbSupReadyToFly) {
    sup.armingTick = tick;
  }
  if (to == pbSupLanded) {
    sup.landingTick = tick;
  }
  if (to == pbSupExceptFreeFall) {
    DEBUG_PRINT("free falling!\n");
  }
  if (to == pbSupLocked) {
    DEBUG_PRINT("Locked, reboot required\n");
  }
  if (to == pbSupCrashed) {
    DEBUG_PRINT("Crashed, recovery required\n");
    pbSupervisorRequestCrashRecovery(false);
  }
  if (to != pbSupArming && to != pbSupReadyToFly && to != pbSupFlying &&
      to != pbSupWarningLevelOut && to != pbSupLanded) {
    supervisorRequestArming(false);
  }
  if (to == pbSupPreFlChecksPassed) {
    supervisorRequestArming(true); /* auto-arming (CONFIG_MOTORS_REQUIRE_ARMING unset) */
  }
  (void)from;
}

void pbSupervisorUpdate(uint32_t tick, const pbSupervisorInput_t* in) {
  const uint32_t c = conditions(in, tick);
  const transitions_t* list = &table[sup.state];
  for (int i = 0; i < list->n; i++) {
    const transition_t* t = &list->t[i];
    if (matches(c, t->trig, t->negTrig, t->trigComb) &&
        !matches(c, t->block, t->negBlock, t->blockComb)) {
      if (t->to != sup.state) {
        const pbSupervisorState_t from = sup.state;
        sup.state = t->to;
        afterTransition(from, tick);
      }
      break;
    }
  }
  sup.conditions = c;
  sup.canFly = sup.state == pbSupReadyToFly || sup.state == pbSupFlying ||
               sup.state == pbSupWarningLevelOut || sup.state == pbSupLanded;
  sup.isFlying = sup.state == pbSupFlying || sup.state == pbSupWarningLevelOut;
  sup.isTumbled = (c & cIsTumbled) != 0;
  sup.info = (uint16_t)((canArm() ? 0x0001 : 0) | (sup.isArmed ? 0x0002 : 0) | 0x0004 |
                        (sup.canFly ? 0x0008 : 0) | (sup.isFlying ? 0x0010 : 0) |
                        (sup.isTumbled ? 0x0020 : 0) | (sup.state == pbSupLocked ? 0x0040 : 0) |
                        (sup.isCrashed ? 0x0080 : 0) |
                        (in->hlPlannerState >= 2 ? 0x0100 : 0) |
                        (in->hlTrajectoryFinished ? 0x0200 : 0) |
                        (in->hlPlannerState == 0 ? 0x0400 : 0));
  if (doInfoDump) {
    doInfoDump = 0;
    DEBUG_PRINT("Supervisor info ---\n");
    DEBUG_PRINT("State: %s\n", stateNames[sup.state]);
    DEBUG_PRINT("Conditions: (0x%lx)\n", (unsigned long)c);
  }
}

pbSupervisorState_t pbSupervisorState(void) { return sup.state; }
const char* pbSupervisorStateName(void) { return stateNames[sup.state]; }

bool pbSupervisorMotorsAllowed(void) {
  return sup.state == pbSupArming || sup.state == pbSupReadyToFly || sup.state == pbSupFlying ||
         sup.state == pbSupWarningLevelOut || sup.state == pbSupLanded;
}

bool pbSupervisorLevelOut(void) { return sup.state == pbSupWarningLevelOut; }
void pbSupervisorEmergencyStop(void) { sup.estopRequested = true; }
void pbSupervisorEmergencyStopWatchdog(uint32_t tick) { sup.estopWatchdogTick = tick ? tick : 1u; }

/* --- the firmware API of supervisor.h ------------------------------------------------- */
uint16_t supervisorGetInfoBitfield(void) { return sup.info; }
bool supervisorCanFly(void) { return sup.canFly; }
bool supervisorIsFlying(void) { return sup.isFlying; }
bool supervisorIsTumbled(void) { return sup.isTumbled; }
bool supervisorIsArmed() { return sup.isArmed; }
bool supervisorIsLocked() { return sup.state == pbSupLocked; }
bool supervisorIsCrashed() { return sup.isCrashed; }

LOG_GROUP_START(sys)
LOG_ADD_CORE(LOG_UINT8, canfly, &sup.canFly)
LOG_ADD_CORE(LOG_UINT8, isFlying, &sup.isFlying)
LOG_ADD_CORE(LOG_UINT8, isTumbled, &sup.isTumbled)
LOG_GROUP_STOP(sys)

PARAM_GROUP_START(stabilizer)
PARAM_ADD_CORE(PARAM_UINT8, stop, &paramEmergencyStop)
PARAM_GROUP_STOP(stabilizer)

LOG_GROUP_START(supervisor)
LOG_ADD(LOG_UINT16, info, &sup.info)
LOG_ADD(LOG_FLOAT, accNorm, &accNorm)
LOG_GROUP_STOP(supervisor)

PARAM_GROUP_START(supervisor)
PARAM_ADD(PARAM_UINT8, infdmp, &doInfoDump)
PARAM_ADD(PARAM_UINT16 | PARAM_PERSISTENT, prefltTimeout, &preflightTimeoutMs)
PARAM_ADD(PARAM_UINT16 | PARAM_PERSISTENT, landedTimeout, &landingTimeoutMs)
PARAM_ADD(PARAM_UINT8 | PARAM_PERSISTENT, tmblChckEn, &tumbleCheckEnabled)
PARAM_ADD(PARAM_UINT16 | PARAM_PERSISTENT, spinupTimeout, &spinupTimeoutMs)
PARAM_ADD(PARAM_FLOAT | PARAM_PERSISTENT, crashDetectGs, &crashDetectionGs)
PARAM_GROUP_STOP(supervisor)
