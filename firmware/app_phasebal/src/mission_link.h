/**
 * @file mission_link.h
 * The app's one module that touches the wire protocol (protocol/c/pb_wire).
 * Everything else in the app sees decoded structs: a mission configuration
 * (pbMissionConfig_t, reassembled from its six parts and CRC-checked), a
 * command, a beacon. Frames out (acks, status, beacons, hello replies) are
 * built here too, each stamped with its stream's sequence number.
 */
#ifndef MISSION_LINK_H
#define MISSION_LINK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "pb_wire.h"

/** Largest frame this module builds, bytes (fits the app channel and P2P). */
#define PB_LINK_MAX_FRAME PB_WIRE_APPCHANNEL_MTU

typedef enum {
  PB_LINK_EVENT_NONE = 0,       /**< nothing for the app (a config part was held, or junk) */
  PB_LINK_EVENT_HELLO,          /**< ground hello; reply with pbLinkEncodeHelloReply */
  PB_LINK_EVENT_COMMAND,        /**< command of our protocol version */
  PB_LINK_EVENT_COMMAND_REFUSED,/**< command of another protocol version (ack VERSION_MISMATCH) */
  PB_LINK_EVENT_CONFIG,         /**< commit matched: config holds the mission */
  PB_LINK_EVENT_CONFIG_REFUSED, /**< commit refused: result/detail/crc for the CONFIG_ACK */
  PB_LINK_EVENT_FOREIGN,        /**< a frame refused as CRC/VERSION: another protocol layout */
} pbLinkEventKind_t;

typedef struct {
  int32_t kind;            /**< pbLinkEventKind_t */
  uint16_t missionId;
  uint8_t command;         /**< PB_CMD_* */
  uint8_t seq;             /**< sequence number of the frame (for the ack) */
  uint8_t peerVersion;     /**< protocol version the ground sent (HELLO, COMMAND) */
  uint8_t result;          /**< PB_RESULT for CONFIG_REFUSED */
  uint8_t detail;          /**< parts-held mask for CONFIG_INCOMPLETE */
  uint32_t crc;            /**< CRC-32 of the held parts */
  int32_t wireReason;      /**< PB_WIRE_REASON of the decode */
  pbMissionConfig_t config;/**< valid for PB_LINK_EVENT_CONFIG */
} pbLinkEvent_t;

/** A decoded phase beacon. */
typedef struct {
  float phase;             /**< rad */
  uint16_t missionId;
  uint8_t sender;          /**< agent index */
  uint8_t state;           /**< PB_STATE */
  uint8_t flags;           /**< PB_AGENT_FLAG */
  uint8_t seq;             /**< beacon sequence number */
} pbLinkBeacon_t;

/** Telemetry for a PB_STATUS frame. */
typedef struct {
  float phase, u, eNorm;
  uint16_t missionId;
  uint16_t batteryMv;
  uint8_t state, freshPeers, beaconLoss, lastError, flags;
  uint8_t position;        /**< verdict | why << 2 (PB_STATUS position) */
} pbLinkStatus_t;

typedef struct {
  pbWireSender_t appTx;           /**< app-channel stream */
  pbWireSender_t beaconTx;        /**< P2P stream (sequence counts beacons) */
  pbWireConfigAssembly_t assembly;
} pbMissionLink_t;

/** Set up the streams for agent index agentIndex (sysId = index + 1; 0 before configuration). */
void pbLinkInit(pbMissionLink_t* link, uint8_t sysId);

/** Re-stamp the streams after a configuration assigned the agent index. */
void pbLinkSetAgent(pbMissionLink_t* link, int32_t agentIndex);

/** Decode one app-channel packet from the ground into an event. */
void pbLinkHandleGround(pbMissionLink_t* link, const uint8_t* data, size_t len, pbLinkEvent_t* ev);

/** Decode one P2P packet's data as a beacon. @return true if it is a valid beacon. */
bool pbLinkDecodeBeacon(const uint8_t* data, size_t len, pbLinkBeacon_t* out);

/** Frame builders: write into buf (PB_LINK_MAX_FRAME bytes), return the length (0 on error). */
size_t pbLinkEncodeBeacon(pbMissionLink_t* link, const pbLinkBeacon_t* beacon, uint8_t* buf);
size_t pbLinkEncodeStatus(pbMissionLink_t* link, const pbLinkStatus_t* status, uint8_t* buf);
size_t pbLinkEncodeCommandAck(pbMissionLink_t* link, uint16_t missionId, uint8_t command, uint8_t result,
                              uint8_t detail, uint8_t state, uint8_t commandSeq, uint8_t* buf);
size_t pbLinkEncodeConfigAck(pbMissionLink_t* link, uint32_t crc, uint16_t missionId, uint8_t result,
                             uint8_t detail, uint8_t* buf);
size_t pbLinkEncodeHelloReply(pbMissionLink_t* link, uint8_t groundVersion, uint8_t* buf);

#endif /* MISSION_LINK_H */
