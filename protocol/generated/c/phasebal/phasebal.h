/** @file
 *  @brief MAVLink comm protocol generated from phasebal.xml
 *  @see http://mavlink.org
 */
#pragma once
#ifndef MAVLINK_PHASEBAL_H
#define MAVLINK_PHASEBAL_H

#ifndef MAVLINK_H
    #error Wrong include order: MAVLINK_PHASEBAL.H MUST NOT BE DIRECTLY USED. Include mavlink.h from the same directory instead or set ALL AND EVERY defines from MAVLINK.H manually accordingly, including the #define MAVLINK_H call.
#endif

#define MAVLINK_PHASEBAL_XML_HASH -5805046578640846279

#ifdef __cplusplus
extern "C" {
#endif

// MESSAGE LENGTHS AND CRCS

#ifndef MAVLINK_MESSAGE_LENGTHS
#define MAVLINK_MESSAGE_LENGTHS {4, 9, 4, 7, 22, 0, 0, 0, 0, 0, 22, 22, 21, 22, 14, 6, 8, 18, 9, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}
#endif

#ifndef MAVLINK_MESSAGE_CRCS
#define MAVLINK_MESSAGE_CRCS {14, 96, 180, 228, 136, 0, 0, 0, 0, 0, 111, 12, 249, 141, 56, 80, 200, 194, 246, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}
#endif

#include "../protocol.h"

#define MAVLINK_ENABLED_PHASEBAL

// ENUM DEFINITIONS


/** @brief Protocol version carried by PB_HELLO and PB_COMMAND. */
#ifndef HAVE_ENUM_PB_PROTOCOL
#define HAVE_ENUM_PB_PROTOCOL
typedef enum PB_PROTOCOL
{
   PB_PROTOCOL_VERSION=4, /* Version of this definition; drone and ground must agree. v2 added PB_CFG_TIMING; v3 the run limit, the beacon's sender rule, the app's error codes and the app's state names; v4 the positioning part (Lighthouse, Loco) and the ground-link policy, the position byte of PB_STATUS. | */
   PB_PROTOCOL_ENUM_END=5, /*  | */
} PB_PROTOCOL;
#endif

/** @brief Who sent a PB_HELLO. */
#ifndef HAVE_ENUM_PB_ROLE
#define HAVE_ENUM_PB_ROLE
typedef enum PB_ROLE
{
   PB_ROLE_GROUND=1, /* Ground station. | */
   PB_ROLE_DRONE=2, /* Crazyflie running app_phasebal. | */
   PB_ROLE_ENUM_END=3, /*  | */
} PB_ROLE;
#endif

/** @brief Mission state of one drone (the app's state machine, mission_fsm.h; one name everywhere: wire, telemetry, docs). */
#ifndef HAVE_ENUM_PB_STATE
#define HAVE_ENUM_PB_STATE
typedef enum PB_STATE
{
   PB_STATE_IDLE=0, /* On the ground, no accepted mission (also after every landing). | */
   PB_STATE_CONFIGURED=1, /* On the ground, mission accepted. | */
   PB_STATE_TAKEOFF=2, /* High-level take-off to the mission height. | */
   PB_STATE_HOVER=3, /* Holding position at height after the take-off. | */
   PB_STATE_GOTO_START=4, /* High-level go-to the start pose. | */
   PB_STATE_HOLD=5, /* Holding the start pose, ready to start. | */
   PB_STATE_RUN=6, /* Phase law running. | */
   PB_STATE_LANDING=7, /* High-level landing on command. | */
   PB_STATE_ABORT=9, /* Failsafe landing, or motors stopped by the supervisor; see last_error. | */
   PB_STATE_ENUM_END=10, /*  | */
} PB_STATE;
#endif

/** @brief Condition bits in PB_BEACON and PB_STATUS. */
#ifndef HAVE_ENUM_PB_AGENT_FLAG
#define HAVE_ENUM_PB_AGENT_FLAG
typedef enum PB_AGENT_FLAG
{
   PB_AGENT_FLAG_IN_TUBE=1, /* |e| below delta. | */
   PB_AGENT_FLAG_SATURATED=2, /* Turn rate limited at u_max. | */
   PB_AGENT_FLAG_MOCAP_FRESH=4, /* Last MoCap pose younger than the MoCap timeout. | */
   PB_AGENT_FLAG_BATTERY_LOW=8, /* Battery below the mission threshold. | */
   PB_AGENT_FLAG_POSITION_OK=16, /* The position source's verdict is OK (any positioning system; since v4). | */
   PB_AGENT_FLAG_ENUM_END=17, /*  | */
} PB_AGENT_FLAG;
#endif

/** @brief Commands of PB_COMMAND; each is answered by PB_COMMAND_ACK. */
#ifndef HAVE_ENUM_PB_CMD
#define HAVE_ENUM_PB_CMD
typedef enum PB_CMD
{
   PB_CMD_TAKEOFF=1, /* Take off to the mission height. | */
   PB_CMD_GO_TO_START=2, /* Fly to this agent's start pose. | */
   PB_CMD_START=3, /* Start the phase law. | */
   PB_CMD_LAND=4, /* Land (stop streaming, HL land, relax priority). | */
   PB_CMD_ABORT=5, /* Abort: failsafe landing now, from any state. | */
   PB_CMD_HEARTBEAT=6, /* Ground link alive; resets the heartbeat timeout. | */
   PB_CMD_ENUM_END=7, /*  | */
} PB_CMD;
#endif

/** @brief Result codes of PB_COMMAND_ACK, PB_CONFIG_ACK and PB_HELLO. */
#ifndef HAVE_ENUM_PB_RESULT
#define HAVE_ENUM_PB_RESULT
typedef enum PB_RESULT
{
   PB_RESULT_OK=0, /* Accepted. | */
   PB_RESULT_VERSION_MISMATCH=1, /* Protocol versions differ (both are in PB_HELLO). | */
   PB_RESULT_WRONG_MISSION=2, /* mission_id is not the accepted mission. | */
   PB_RESULT_CONFIG_INCOMPLETE=3, /* Commit before every configuration part arrived. | */
   PB_RESULT_CONFIG_CHECKSUM=4, /* Configuration CRC-32 differs from the commit's. | */
   PB_RESULT_CONFIG_INVALID=5, /* The drone refused the configuration; detail is the PB_LAW_STATUS or PB_APP_CHECK code. | */
   PB_RESULT_NOT_CONFIGURED=6, /* Command needs an accepted mission. | */
   PB_RESULT_WRONG_STATE=7, /* Command not allowed in the current state. | */
   PB_RESULT_UNSAFE=8, /* A safety check refused it (battery, MoCap, arena, supervisor); detail is the PB_FAILSAFE code. | */
   PB_RESULT_ENUM_END=9, /*  | */
} PB_RESULT;
#endif

/** @brief Status codes of the control core (pbStatus_t, pb_status.h): a refused configuration's detail, or the last error. Each names a mission key or a step input. */
#ifndef HAVE_ENUM_PB_LAW_STATUS
#define HAVE_ENUM_PB_LAW_STATUS
typedef enum PB_LAW_STATUS
{
   PB_LAW_STATUS_OK=0, /* No error. | */
   PB_LAW_STATUS_CURVE_KIND=1, /* curve.kind: unknown curve kind. | */
   PB_LAW_STATUS_CURVE_DIRECTION=2, /* curve.direction: unknown direction. | */
   PB_LAW_STATUS_CURVE_A=3, /* curve.a: semi-axis a not finite, not positive, or b/a outside 0.1..10. | */
   PB_LAW_STATUS_CURVE_B=4, /* curve.b: semi-axis b not finite, not positive, b/a outside 0.1..10, or not a for a circle. | */
   PB_LAW_STATUS_CURVE_CENTER=5, /* curve.center: not finite or more than 1000 m from the origin. | */
   PB_LAW_STATUS_CURVE_ROTATION=6, /* curve.rotation_deg: not finite or above 1000 rad in magnitude. | */
   PB_LAW_STATUS_KC=7, /* law.Kc: barrier gain not finite or not positive. | */
   PB_LAW_STATUS_K=8, /* law.K: coupling gain not finite. | */
   PB_LAW_STATUS_DELTA=9, /* law.delta: tube half-width not finite or not positive. | */
   PB_LAW_STATUS_SPEED=10, /* law.speed: not finite or not positive. | */
   PB_LAW_STATUS_U_MAX=11, /* law.u_max: not finite or below speed times the largest curvature. | */
   PB_LAW_STATUS_RATE=12, /* law.rate_hz: not finite, not positive or above 1000 Hz. | */
   PB_LAW_STATUS_N_AGENTS=13, /* agents: swarm size outside 1..64. | */
   PB_LAW_STATUS_HARMONICS=14, /* law.harmonics: neither splay nor 0..32. | */
   PB_LAW_STATUS_PEER_TIMEOUT=15, /* law.peer_timeout_s: not finite or not positive. | */
   PB_LAW_STATUS_SAMPLED_CORRECTION=16, /* law.sampled_correction: neither 0 nor 1. | */
   PB_LAW_STATUS_RATE_LOW=17, /* law.rate_hz: too low for this ellipse, speed and delta (the sampling residual would exceed 0.1 % of delta). | */
   PB_LAW_STATUS_SPEED_LATENCY=18, /* law.speed: too fast for this ellipse and delta (25 ms of measurement latency would move e by more than 10 % of delta). | */
   PB_LAW_STATUS_NULL=32, /* A required pointer argument was NULL. | */
   PB_LAW_STATUS_POSE=33, /* Step input: pose not finite or beyond 10000. | */
   PB_LAW_STATUS_MEMORY=34, /* Step input: the law's memory of commanded turn rates is not 0..32 finite entries. | */
   PB_LAW_STATUS_PEER_COUNT=35, /* Step input: peer count outside 0..64. | */
   PB_LAW_STATUS_NOT_CONFIGURED=36, /* The law has no valid configuration yet. | */
   PB_LAW_STATUS_NON_FINITE=37, /* The step computed a non-finite or out-of-range turn rate, phase or zeta; nothing was applied. | */
   PB_LAW_STATUS_ENUM_END=38, /*  | */
} PB_LAW_STATUS;
#endif

/** @brief The app's own configuration checks (last_error, and detail of CONFIG_INVALID): the mission was refused on the ground, nothing flew. */
#ifndef HAVE_ENUM_PB_APP_CHECK
#define HAVE_ENUM_PB_APP_CHECK
typedef enum PB_APP_CHECK
{
   PB_APP_CHECK_RATE=64, /* law.rate_hz not one the app runs: 1000/k Hz for a whole k of 2..20 (the app steps on whole 1 ms ticks, at most 20 ms apart). | */
   PB_APP_CHECK_AGENT_INDEX=65, /* Agent index not below the swarm size. | */
   PB_APP_CHECK_HEIGHT=66, /* flight.height_m outside the arena box or below 0.2 m. | */
   PB_APP_CHECK_HEADING_MODE=67, /* law.heading_mode neither yaw nor virtual. | */
   PB_APP_CHECK_ARENA=68, /* safety.arena_min/arena_max: box empty or not finite. | */
   PB_APP_CHECK_START_ARENA=69, /* Start position outside the arena box. | */
   PB_APP_CHECK_START_TUBE=70, /* Start pose not inside the tube (|e| < delta). | */
   PB_APP_CHECK_LIMITS=71, /* A timeout, margin, battery or time limit not finite or not positive. | */
   PB_APP_CHECK_LAG=72, /* phasebal.velLag or phasebal.yawLag outside [0, 1] s (a stored value from before the check): write a valid value. | */
   PB_APP_CHECK_POSITIONING=73, /* positioning.*: system or ground link unknown, std_max_m not in (0, 10] m, health_timeout_s not in (0, 60] s, or min_base_stations not 1..16 (Lighthouse). | */
   PB_APP_CHECK_ENUM_END=74, /*  | */
} PB_APP_CHECK;
#endif

/** @brief Failsafes: the drone leaves the mission by itself and lands (state ABORT), with this code as last_error. A drone whose supervisor stopped the motors (tumbled, locked) is not asked to land. */
#ifndef HAVE_ENUM_PB_FAILSAFE
#define HAVE_ENUM_PB_FAILSAFE
typedef enum PB_FAILSAFE
{
   PB_FAILSAFE_MOCAP=80, /* MoCap pose older than safety.mocap_timeout_s (in RUN: first a hover hold) and then older than twice that: lands. | */
   PB_FAILSAFE_HEARTBEAT=81, /* Ground heartbeat older than safety.heartbeat_timeout_s: lands. | */
   PB_FAILSAFE_TUBE=82, /* In RUN, |e| of the current step at or beyond delta + safety.tube_margin_m: lands. | */
   PB_FAILSAFE_ARENA_EXIT=83, /* Estimate outside the arena box: lands. | */
   PB_FAILSAFE_BATTERY=84, /* Battery: filtered voltage below safety.battery_min_v for 2 s, or the firmware's low-battery state: lands (and refuses take-off). | */
   PB_FAILSAFE_ABORT=85, /* Abort command (PB_CMD_ABORT or the param phasebal.abort): lands from any state. | */
   PB_FAILSAFE_TUMBLED=87, /* The supervisor reports the drone tumbled: motors stopped by the firmware. | */
   PB_FAILSAFE_LAW_STEP=89, /* The law refused a step input (the console names it): lands. | */
   PB_FAILSAFE_HL=90, /* The high-level commander refused a call: a refused take-off stays on the ground, a refused go-to lands. | */
   PB_FAILSAFE_RUN_TIME=91, /* Longer in RUN than the mission's run limit (flight.maneuver_s plus a margin), as when the ground died with heartbeats off: lands. | */
   PB_FAILSAFE_SETPOINT=92, /* A setpoint was not finite or out of range: it is not sent; lands from the last good one. | */
   PB_FAILSAFE_CANNOT_FLY=93, /* The supervisor does not let the drone fly (locked, crashed, not armed): motors stopped by the firmware; refuses take-off. | */
   PB_FAILSAFE_POSITION=94, /* Lighthouse or Loco position lost: the estimator's position std. dev. above twice positioning.std_max_m, or the system's health bad for twice positioning.health_timeout_s (in RUN first a hover hold): lands. Also refuses take-off while the position is not ready. | */
   PB_FAILSAFE_ALONE=95, /* With safety.ground_link = optional, in RUN without the ground and a peer silent: nobody watches and the swarm is no longer whole: lands. | */
   PB_FAILSAFE_ENUM_END=96, /*  | */
} PB_FAILSAFE;
#endif

/** @brief Notes in last_error that do not land the drone. */
#ifndef HAVE_ENUM_PB_APP_NOTE
#define HAVE_ENUM_PB_APP_NOTE
typedef enum PB_APP_NOTE
{
   PB_APP_NOTE_PEER_SILENT=86, /* A peer fell silent: it leaves the coupling sum after law.peer_timeout_s; the drone keeps flying its curve. | */
   PB_APP_NOTE_VERSION=88, /* A message of another protocol version was refused. | */
   PB_APP_NOTE_GROUND_LOST=96, /* With safety.ground_link = optional, the ground heartbeat was lost in RUN: the drone flies on while its position, its peers and its run limit allow. | */
   PB_APP_NOTE_ENUM_END=97, /*  | */
} PB_APP_NOTE;
#endif

/** @brief Why a decoder rejected a packet (C pbWireDecode and Python decode alike). */
#ifndef HAVE_ENUM_PB_WIRE_REASON
#define HAVE_ENUM_PB_WIRE_REASON
typedef enum PB_WIRE_REASON
{
   PB_WIRE_REASON_OK=0, /* Valid packet. | */
   PB_WIRE_REASON_LENGTH=1, /* Packet length differs from the message's fixed length. | */
   PB_WIRE_REASON_FRAMING=2, /* Start byte is not MAVLink v1 (0xFE). | */
   PB_WIRE_REASON_CRC=3, /* CRC-16/MCRF4XX with CRC_EXTRA mismatch. | */
   PB_WIRE_REASON_UNKNOWN_MESSAGE=4, /* Message id not in this protocol. | */
   PB_WIRE_REASON_VERSION=5, /* protocol_version differs from ours. | */
   PB_WIRE_REASON_RANGE=6, /* A field is outside its range or enum. | */
   PB_WIRE_REASON_NOT_FINITE=7, /* A float field is NaN or infinite. | */
   PB_WIRE_REASON_BUFFER=8, /* Output buffer too small (encoders). | */
   PB_WIRE_REASON_NULL=9, /* Null pointer argument (C only). | */
   PB_WIRE_REASON_ENUM_END=10, /*  | */
} PB_WIRE_REASON;
#endif

/** @brief Curve kinds (pbCurveKind_t). */
#ifndef HAVE_ENUM_PB_CURVE_KIND
#define HAVE_ENUM_PB_CURVE_KIND
typedef enum PB_CURVE_KIND
{
   PB_CURVE_KIND_CIRCLE=0, /* Circle of radius a (b = a). | */
   PB_CURVE_KIND_ELLIPSE=1, /* Ellipse with semi-axes a, b. | */
   PB_CURVE_KIND_ENUM_END=2, /*  | */
} PB_CURVE_KIND;
#endif

/** @brief How the drone knows its position (positioning.system; since v4). */
#ifndef HAVE_ENUM_PB_POSITIONING
#define HAVE_ENUM_PB_POSITIONING
typedef enum PB_POSITIONING
{
   PB_POSITIONING_MOCAP=0, /* External poses from motion capture, streamed by the ground. | */
   PB_POSITIONING_LIGHTHOUSE=1, /* Lighthouse deck and base stations: estimated onboard. | */
   PB_POSITIONING_LOCO=2, /* Loco deck and UWB anchors: estimated onboard. | */
   PB_POSITIONING_ENUM_END=3, /*  | */
} PB_POSITIONING;
#endif

/** @brief What losing the ground heartbeat means (safety.ground_link; since v4). */
#ifndef HAVE_ENUM_PB_GROUND_LINK
#define HAVE_ENUM_PB_GROUND_LINK
typedef enum PB_GROUND_LINK
{
   PB_GROUND_LINK_REQUIRED=0, /* Land (PB_FAILSAFE_HEARTBEAT). | */
   PB_GROUND_LINK_OPTIONAL=1, /* In RUN fly on while position, peers and run limit allow; elsewhere land. | */
   PB_GROUND_LINK_ENUM_END=2, /*  | */
} PB_GROUND_LINK;
#endif

/** @brief How the drone realises the unicycle heading. */
#ifndef HAVE_ENUM_PB_HEADING_MODE
#define HAVE_ENUM_PB_HEADING_MODE
typedef enum PB_HEADING_MODE
{
   PB_HEADING_MODE_YAW=0, /* Body-frame velocity plus yaw rate (PID controller). | */
   PB_HEADING_MODE_VIRTUAL=1, /* Virtual heading integrated onboard, world-frame velocity. | */
   PB_HEADING_MODE_ENUM_END=2, /*  | */
} PB_HEADING_MODE;
#endif

/** @brief The ranges a configuration is checked against, in whole units (ms, mm/s, s): the one definition that pb_wire.h, the Python codec and the mission loader take theirs from. */
#ifndef HAVE_ENUM_PB_CFG_RANGE
#define HAVE_ENUM_PB_CFG_RANGE
typedef enum PB_CFG_RANGE
{
   PB_CFG_RANGE_RUN_LIMIT_MIN_S=1, /* PB_CFG_TIMING run_limit_s: shortest limit on the time in RUN, in s. | */
   PB_CFG_RANGE_GOTO_SPEED_MIN_MM_S=100, /* PB_CFG_TIMING goto_speed: slowest go-to-start, in mm/s. | */
   PB_CFG_RANGE_HL_DURATION_MIN_MS=500, /* PB_CFG_TIMING takeoff_s and land_s: shortest high-level take-off or landing, in ms. | */
   PB_CFG_RANGE_GOTO_SPEED_MAX_MM_S=2000, /* PB_CFG_TIMING goto_speed: fastest go-to-start, in mm/s. | */
   PB_CFG_RANGE_RUN_LIMIT_MAX_S=3600, /* PB_CFG_TIMING run_limit_s: longest limit on the time in RUN, in s. | */
   PB_CFG_RANGE_HL_DURATION_MAX_MS=10000, /* PB_CFG_TIMING takeoff_s and land_s: longest high-level take-off or landing, in ms. | */
   PB_CFG_RANGE_ENUM_END=10001, /*  | */
} PB_CFG_RANGE;
#endif

/** @brief PB_CFG_POSITIONING's upper bounds (whole mm, ms, base stations), the one definition pb_wire.h, the Python codec and the mission loader take theirs from (a separate enum: MAVLink enum values are unique). */
#ifndef HAVE_ENUM_PB_CFG_POSITIONING_RANGE
#define HAVE_ENUM_PB_CFG_POSITIONING_RANGE
typedef enum PB_CFG_POSITIONING_RANGE
{
   PB_CFG_POSITIONING_RANGE_BASE_STATIONS_MAX=16, /* min_base_stations: most Lighthouse base stations a mission may require (the deck's 16 channels). | */
   PB_CFG_POSITIONING_RANGE_STD_MAX_MM=10000, /* std_max_mm: largest estimator std. dev. bound, in mm. | */
   PB_CFG_POSITIONING_RANGE_HEALTH_TIMEOUT_MAX_MS=60000, /* health_timeout_ms: longest positioning-health timeout, in ms. | */
   PB_CFG_POSITIONING_RANGE_ENUM_END=60001, /*  | */
} PB_CFG_POSITIONING_RANGE;
#endif

// MAVLINK VERSION

#ifndef MAVLINK_VERSION
#define MAVLINK_VERSION 1
#endif

#if (MAVLINK_VERSION == 0)
#undef MAVLINK_VERSION
#define MAVLINK_VERSION 1
#endif

// MESSAGE DEFINITIONS
#include "./mavlink_msg_pb_hello.h"
#include "./mavlink_msg_pb_beacon.h"
#include "./mavlink_msg_pb_command.h"
#include "./mavlink_msg_pb_command_ack.h"
#include "./mavlink_msg_pb_status.h"
#include "./mavlink_msg_pb_cfg_curve.h"
#include "./mavlink_msg_pb_cfg_law.h"
#include "./mavlink_msg_pb_cfg_flight.h"
#include "./mavlink_msg_pb_cfg_safety.h"
#include "./mavlink_msg_pb_cfg_start.h"
#include "./mavlink_msg_pb_cfg_timing.h"
#include "./mavlink_msg_pb_cfg_positioning.h"
#include "./mavlink_msg_pb_cfg_commit.h"
#include "./mavlink_msg_pb_config_ack.h"

// base include



#if MAVLINK_PHASEBAL_XML_HASH == MAVLINK_PRIMARY_XML_HASH
# define MAVLINK_MESSAGE_INFO {MAVLINK_MESSAGE_INFO_PB_HELLO, MAVLINK_MESSAGE_INFO_PB_BEACON, MAVLINK_MESSAGE_INFO_PB_COMMAND, MAVLINK_MESSAGE_INFO_PB_COMMAND_ACK, MAVLINK_MESSAGE_INFO_PB_STATUS, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, MAVLINK_MESSAGE_INFO_PB_CFG_CURVE, MAVLINK_MESSAGE_INFO_PB_CFG_LAW, MAVLINK_MESSAGE_INFO_PB_CFG_FLIGHT, MAVLINK_MESSAGE_INFO_PB_CFG_SAFETY, MAVLINK_MESSAGE_INFO_PB_CFG_START, MAVLINK_MESSAGE_INFO_PB_CFG_COMMIT, MAVLINK_MESSAGE_INFO_PB_CONFIG_ACK, MAVLINK_MESSAGE_INFO_PB_CFG_TIMING, MAVLINK_MESSAGE_INFO_PB_CFG_POSITIONING, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}, {"EMPTY",0,{{"","",MAVLINK_TYPE_CHAR,0,0,0}}}}
# define MAVLINK_MESSAGE_NAMES {{ "PB_BEACON", 1 }, { "PB_CFG_COMMIT", 15 }, { "PB_CFG_CURVE", 10 }, { "PB_CFG_FLIGHT", 12 }, { "PB_CFG_LAW", 11 }, { "PB_CFG_POSITIONING", 18 }, { "PB_CFG_SAFETY", 13 }, { "PB_CFG_START", 14 }, { "PB_CFG_TIMING", 17 }, { "PB_COMMAND", 2 }, { "PB_COMMAND_ACK", 3 }, { "PB_CONFIG_ACK", 16 }, { "PB_HELLO", 0 }, { "PB_STATUS", 4 }}
# if MAVLINK_COMMAND_24BIT
#  include "../mavlink_get_info.h"
# endif
#endif

#ifdef __cplusplus
}
#endif // __cplusplus
#endif // MAVLINK_PHASEBAL_H
