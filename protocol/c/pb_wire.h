/**
 * @file pb_wire.h
 * The phasebal wire codec: one MAVLink v1 frame per radio packet, over the
 * message structs that mavgen generates from protocol/phasebal.xml.
 *
 * Frame (8 bytes of overhead, little-endian payload):
 *   0xFE | len | seq | sysid | compid | msgid | payload[len] | crc16 (lo, hi)
 * crc16 is CRC-16/MCRF4XX over bytes 1..5+len, then the message's CRC_EXTRA,
 * so a drone and a ground station built from different layouts of a message
 * reject each other's packets as PB_WIRE_REASON_CRC.
 *
 * The decoder copies the payload into the generated struct: its fields are
 * laid out by mavgen in wire order with no interior padding, and both the
 * Cortex-M4 and the host are little-endian (checked at compile time in
 * pb_wire.c). No mavlink_message_t (280 bytes) is ever built, so decoding is
 * re-entrant and stack-light: the P2P callback (syslink task) and the app
 * task can decode at the same time.
 *
 * Pure C, float only, no heap, no RTOS call: the same file runs on the drone
 * and, through ctypes, in the ground-station tests.
 */
#ifndef PB_WIRE_H
#define PB_WIRE_H

#include <stddef.h>
#include <stdint.h>

#include "phase_law.h"

/* mavgen's helpers take addresses of packed members in functions this codec
 * never calls; the warning is silenced for the generated headers only. */
#define MAVLINK_NO_CONVERSION_HELPERS
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Waddress-of-packed-member"
#include "phasebal/mavlink.h"
#pragma GCC diagnostic pop

/** MAVLink v1 start byte. */
#define PB_WIRE_STX 0xFEu
/** Header bytes before the payload (stx, len, seq, sysid, compid, msgid). */
#define PB_WIRE_HEADER_LEN 6u
/** Header plus CRC: bytes a frame adds to its payload. */
#define PB_WIRE_OVERHEAD 8u
/** App-channel packet limit (APPCHANNEL_MTU), bytes. */
#define PB_WIRE_APPCHANNEL_MTU 30u
/** Safe P2P packet data limit, bytes. */
#define PB_WIRE_P2P_MTU 57u
/** Largest frame of this protocol, bytes (fits every channel). */
#define PB_WIRE_MAX_FRAME (MAVLINK_MAX_DIALECT_PAYLOAD_SIZE + PB_WIRE_OVERHEAD)
/** MAVLink system id of the ground station; a drone uses agent index + 1. */
#define PB_WIRE_GROUND_SYSTEM_ID 255u
/** MAVLink component id of app_phasebal and of the ground station. */
#define PB_WIRE_COMPONENT_ID 1u
/** Configuration parts before a commit (curve, law, flight, safety, start, timing, positioning). */
#define PB_WIRE_CONFIG_PARTS 7
/** partsHeld value once every configuration part arrived. */
#define PB_WIRE_CONFIG_ALL_PARTS ((uint8_t)((1u << PB_WIRE_CONFIG_PARTS) - 1u))
/** Every defined PB_AGENT_FLAG bit. */
#define PB_WIRE_AGENT_FLAG_MASK                                                  \
  ((uint8_t)(PB_AGENT_FLAG_IN_TUBE | PB_AGENT_FLAG_SATURATED |                   \
             PB_AGENT_FLAG_MOCAP_FRESH | PB_AGENT_FLAG_BATTERY_LOW | PB_AGENT_FLAG_POSITION_OK))
/** PB_CFG_TIMING ranges, from phasebal.xml's PB_CFG_RANGE (whole ms, mm/s, s): take-off
 *  and landing durations (s), go-to-start speed (m/s), longest time in RUN (s). A quotient
 *  by 1000 is the float nearest the decimal (0.1 m/s is 0.1f). */
#define PB_WIRE_HL_DURATION_MIN_S ((float)PB_CFG_RANGE_HL_DURATION_MIN_MS / 1000.0f)
#define PB_WIRE_HL_DURATION_MAX_S ((float)PB_CFG_RANGE_HL_DURATION_MAX_MS / 1000.0f)
#define PB_WIRE_GOTO_SPEED_MIN ((float)PB_CFG_RANGE_GOTO_SPEED_MIN_MM_S / 1000.0f)
#define PB_WIRE_GOTO_SPEED_MAX ((float)PB_CFG_RANGE_GOTO_SPEED_MAX_MM_S / 1000.0f)
#define PB_WIRE_RUN_LIMIT_MIN_S ((float)PB_CFG_RANGE_RUN_LIMIT_MIN_S)
#define PB_WIRE_RUN_LIMIT_MAX_S ((float)PB_CFG_RANGE_RUN_LIMIT_MAX_S)
/** PB_CFG_POSITIONING ranges, from phasebal.xml's PB_CFG_POSITIONING_RANGE: std. dev. bound (mm),
 *  health timeout (ms), base stations. */
#define PB_WIRE_POSITION_STD_MAX_MM ((uint32_t)PB_CFG_POSITIONING_RANGE_STD_MAX_MM)
#define PB_WIRE_HEALTH_TIMEOUT_MAX_MS ((uint32_t)PB_CFG_POSITIONING_RANGE_HEALTH_TIMEOUT_MAX_MS)
#define PB_WIRE_MAX_BASE_STATIONS ((uint32_t)PB_CFG_POSITIONING_RANGE_BASE_STATIONS_MAX)
/** PB_STATUS position byte: the verdict in bits 0-1 (at most 2), the why bits above. */
#define PB_WIRE_POSITION_VERDICT_MASK 0x03u
#define PB_WIRE_POSITION_VERDICT_MAX 2u
#define PB_WIRE_POSITION_WHY_SHIFT 2u

/** Any one message of the protocol, decoded. */
typedef struct {
  /** Offending field when a decode/encode is refused for RANGE, NOT_FINITE or VERSION; "" otherwise. */
  const char* field;
  uint8_t msgId;   /**< MAVLINK_MSG_ID_PB_*: which member of body is valid */
  uint8_t seq;     /**< MAVLink sequence number of the sender's stream */
  uint8_t sysId;   /**< sender: agent index + 1, or PB_WIRE_GROUND_SYSTEM_ID */
  uint8_t compId;  /**< PB_WIRE_COMPONENT_ID */
  union {
    mavlink_pb_hello_t hello;
    mavlink_pb_beacon_t beacon;
    mavlink_pb_command_t command;
    mavlink_pb_command_ack_t commandAck;
    mavlink_pb_status_t status;
    mavlink_pb_cfg_curve_t cfgCurve;
    mavlink_pb_cfg_law_t cfgLaw;
    mavlink_pb_cfg_flight_t cfgFlight;
    mavlink_pb_cfg_safety_t cfgSafety;
    mavlink_pb_cfg_start_t cfgStart;
    mavlink_pb_cfg_timing_t cfgTiming;
    mavlink_pb_cfg_positioning_t cfgPositioning;
    mavlink_pb_cfg_commit_t cfgCommit;
    mavlink_pb_config_ack_t configAck;
  } body;
} pbWireMessage_t;

/** One outgoing stream: the header a sender stamps and its running sequence number. */
typedef struct {
  uint8_t sysId;
  uint8_t compId;
  uint8_t seq;  /**< sequence number of the next frame; wraps at 256 */
} pbWireSender_t;

/** Configuration parts being collected for one mission (static, one per drone). */
typedef struct {
  uint16_t missionId;  /**< mission being assembled; 0 = none */
  uint8_t partsHeld;   /**< bit i set: part i held (curve, law, flight, safety, start, timing, positioning) */
  mavlink_pb_cfg_curve_t curve;
  mavlink_pb_cfg_law_t law;
  mavlink_pb_cfg_flight_t flight;
  mavlink_pb_cfg_safety_t safety;
  mavlink_pb_cfg_start_t start;
  mavlink_pb_cfg_timing_t timing;
  mavlink_pb_cfg_positioning_t positioning;
} pbWireConfigAssembly_t;

/** A complete, checksum-verified mission configuration in the app's units. */
typedef struct {
  uint16_t missionId;
  uint32_t configCrc;          /**< CRC-32 of the parts, as committed */
  pbLawConfig_t law;           /**< for pbLawInit (which checks the physics) */
  float height;                /**< m, flight height */
  int32_t agentIndex;          /**< this drone, 0..N-1 */
  int32_t headingMode;         /**< PB_HEADING_MODE */
  float arenaMin[3];           /**< m, arena box minimum x, y, z (world) */
  float arenaMax[3];           /**< m, arena box maximum x, y, z (world) */
  uint32_t mocapTimeoutMs;     /**< ms, failsafe when the last MoCap pose is older */
  uint32_t heartbeatTimeoutMs; /**< ms, failsafe when the last heartbeat is older */
  float tubeMargin;            /**< m beyond delta, failsafe in RUN at |e| >= delta + tubeMargin */
  float batteryMinV;           /**< V, refuse takeoff below this voltage */
  float startX;                /**< m, start pose (world) */
  float startY;                /**< m */
  float startHeading;          /**< rad, CCW from the world x axis */
  float takeoffDurationS;      /**< s, HL take-off duration (0.5..10) */
  float landDurationS;         /**< s, HL landing duration (0.5..10) */
  float gotoSpeed;             /**< m/s, go-to-start speed (0.1..2.0) */
  float runLimitS;             /**< s, longest time in RUN (1..3600) */
  int32_t positioningSystem;   /**< PB_POSITIONING */
  int32_t groundLink;          /**< PB_GROUND_LINK */
  float positionStdMaxM;       /**< m, Lighthouse/Loco hover bound (0 with MoCap) */
  uint32_t healthTimeoutMs;    /**< ms, Lighthouse/Loco health timeout */
  int32_t minBaseStations;     /**< Lighthouse: active base stations needed */
} pbMissionConfig_t;

/**
 * Decode one frame of exactly len bytes.
 * @return PB_WIRE_REASON_OK, or the reason it was refused. On VERSION, RANGE
 *         and NOT_FINITE, *out holds the decoded fields and out->field names
 *         the offending one (so a version mismatch can be answered with both
 *         versions); on other reasons *out is zeroed.
 */
int32_t pbWireDecode(const uint8_t* buf, size_t len, pbWireMessage_t* out);

/**
 * Frame msg (header fields and body) into buf after checking its fields
 * exactly as the decoder does.
 * @param cap  bytes available in buf
 * @param len  bytes written (0 on error)
 * @return PB_WIRE_REASON_OK, BUFFER, UNKNOWN_MESSAGE, VERSION, RANGE or NOT_FINITE.
 */
int32_t pbWireEncode(const pbWireMessage_t* msg, uint8_t* buf, size_t cap, size_t* len);

/** Start an outgoing stream for MAVLink system id sysId (agent index + 1 on a drone). */
void pbWireSenderInit(pbWireSender_t* tx, uint8_t sysId);

/**
 * Stamp msg with the stream's header (sysId, compId, seq) and encode it; the
 * sequence number advances only on success.
 * @return as pbWireEncode.
 */
int32_t pbWireSend(pbWireSender_t* tx, pbWireMessage_t* msg, uint8_t* buf, size_t cap, size_t* len);

/** Phase beacon frame (P2P), stamped by tx. @return as pbWireEncode. */
int32_t pbWireEncodeBeacon(pbWireSender_t* tx, const mavlink_pb_beacon_t* beacon, uint8_t* buf,
                           size_t cap, size_t* len);

/** Status frame (app channel), stamped by tx. @return as pbWireEncode. */
int32_t pbWireEncodeStatus(pbWireSender_t* tx, const mavlink_pb_status_t* status, uint8_t* buf,
                           size_t cap, size_t* len);

/** Command acknowledgement frame (app channel). @return as pbWireEncode. */
int32_t pbWireEncodeCommandAck(pbWireSender_t* tx, const mavlink_pb_command_ack_t* ack,
                               uint8_t* buf, size_t cap, size_t* len);

/** Configuration acknowledgement frame (app channel). @return as pbWireEncode. */
int32_t pbWireEncodeConfigAck(pbWireSender_t* tx, const mavlink_pb_config_ack_t* ack, uint8_t* buf,
                              size_t cap, size_t* len);

/** Drone's answer to a ground PB_HELLO (result OK or VERSION_MISMATCH). @return as pbWireEncode. */
int32_t pbWireEncodeHelloReply(pbWireSender_t* tx, uint8_t groundVersion, uint8_t* buf, size_t cap,
                               size_t* len);

/** CRC-32 (zlib, reflected 0xEDB88320) of len bytes, continuing from crc (0 to start). */
uint32_t pbWireCrc32(const uint8_t* data, size_t len, uint32_t crc);

/** Forget every held configuration part. */
void pbWireConfigReset(pbWireConfigAssembly_t* cfg);

/**
 * Hold one decoded configuration part. A part of another mission discards
 * the parts held, so that two uploads are never mixed.
 * @return PB_WIRE_REASON_OK, NULL, or UNKNOWN_MESSAGE if msg is not a PB_CFG_* part.
 */
int32_t pbWireConfigAddPart(pbWireConfigAssembly_t* cfg, const pbWireMessage_t* msg);

/** CRC-32 over the seven held part payloads in part order (what PB_CFG_COMMIT carries). */
uint32_t pbWireConfigCrc(const pbWireConfigAssembly_t* cfg);

/**
 * Check a commit against the held parts and, if it matches, build the
 * mission configuration.
 * @param crcHeld  CRC-32 of the held parts (0 when incomplete), for PB_CONFIG_ACK
 * @return PB_RESULT_OK with *out filled; WRONG_MISSION, CONFIG_INCOMPLETE or
 *         CONFIG_CHECKSUM with *out untouched.
 */
int32_t pbWireConfigCommit(const pbWireConfigAssembly_t* cfg, const mavlink_pb_cfg_commit_t* commit,
                           pbMissionConfig_t* out, uint32_t* crcHeld);

/** Name of a PB_WIRE_REASON ("?" if unknown). */
const char* pbWireReasonName(int32_t reason);

#endif /* PB_WIRE_H */
