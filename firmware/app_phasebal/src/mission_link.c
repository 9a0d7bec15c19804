/**
 * @file mission_link.c
 * Wire handling of app_phasebal over pb_wire (mission_link.h).
 */
#include "mission_link.h"

#include <string.h>

void pbLinkInit(pbMissionLink_t* link, uint8_t sysId) {
  if (link == 0) {
    return;
  }
  memset(link, 0, sizeof(*link));
  pbWireSenderInit(&link->appTx, sysId);
  pbWireSenderInit(&link->beaconTx, sysId);
  pbWireConfigReset(&link->assembly);
}

void pbLinkSetAgent(pbMissionLink_t* link, int32_t agentIndex) {
  if (link == 0 || agentIndex < 0 || agentIndex > 253) {
    return;
  }
  link->appTx.sysId = (uint8_t)(agentIndex + 1);
  link->beaconTx.sysId = (uint8_t)(agentIndex + 1);
}

void pbLinkHandleGround(pbMissionLink_t* link, const uint8_t* data, size_t len, pbLinkEvent_t* ev) {
  if (ev == 0) {
    return;
  }
  memset(ev, 0, sizeof(*ev));
  if (link == 0 || data == 0) {
    return;
  }
  pbWireMessage_t msg;
  const int32_t reason = pbWireDecode(data, len, &msg);
  ev->wireReason = reason;
  ev->seq = msg.seq;
  if (reason == PB_WIRE_REASON_VERSION && msg.msgId == MAVLINK_MSG_ID_PB_COMMAND) {
    ev->kind = PB_LINK_EVENT_COMMAND_REFUSED;
    ev->missionId = msg.body.command.mission_id;
    ev->command = msg.body.command.command;
    ev->peerVersion = msg.body.command.protocol_version;
    return;
  }
  if (reason == PB_WIRE_REASON_VERSION && msg.msgId == MAVLINK_MSG_ID_PB_HELLO) {
    ev->kind = PB_LINK_EVENT_HELLO;
    ev->peerVersion = msg.body.hello.protocol_version;
    return;
  }
  if (reason == PB_WIRE_REASON_CRC || reason == PB_WIRE_REASON_VERSION ||
      reason == PB_WIRE_REASON_UNKNOWN_MESSAGE || reason == PB_WIRE_REASON_LENGTH) {
    /* The app channel is reliable: a frame refused for its layout comes from
     * a ground station built from another protocol definition. */
    ev->kind = PB_LINK_EVENT_FOREIGN;
    return;
  }
  if (reason != PB_WIRE_REASON_OK) {
    return;
  }
  switch (msg.msgId) {
    case MAVLINK_MSG_ID_PB_HELLO:
      ev->kind = PB_LINK_EVENT_HELLO;
      ev->peerVersion = msg.body.hello.protocol_version;
      break;
    case MAVLINK_MSG_ID_PB_COMMAND:
      ev->kind = PB_LINK_EVENT_COMMAND;
      ev->missionId = msg.body.command.mission_id;
      ev->command = msg.body.command.command;
      ev->peerVersion = msg.body.command.protocol_version;
      break;
    case MAVLINK_MSG_ID_PB_CFG_CURVE:
    case MAVLINK_MSG_ID_PB_CFG_LAW:
    case MAVLINK_MSG_ID_PB_CFG_FLIGHT:
    case MAVLINK_MSG_ID_PB_CFG_SAFETY:
    case MAVLINK_MSG_ID_PB_CFG_START:
    case MAVLINK_MSG_ID_PB_CFG_TIMING:
      (void)pbWireConfigAddPart(&link->assembly, &msg);
      break;
    case MAVLINK_MSG_ID_PB_CFG_COMMIT: {
      uint32_t crcHeld = 0;
      const int32_t result = pbWireConfigCommit(&link->assembly, &msg.body.cfgCommit, &ev->config, &crcHeld);
      ev->missionId = msg.body.cfgCommit.mission_id;
      ev->crc = crcHeld;
      ev->result = (uint8_t)result;
      if (result == PB_RESULT_OK) {
        ev->kind = PB_LINK_EVENT_CONFIG;
      } else {
        ev->kind = PB_LINK_EVENT_CONFIG_REFUSED;
        ev->detail = (result == PB_RESULT_CONFIG_INCOMPLETE) ? link->assembly.partsHeld : 0u;
      }
      break;
    }
    default:
      break;
  }
}

bool pbLinkDecodeBeacon(const uint8_t* data, size_t len, pbLinkBeacon_t* out) {
  if (data == 0 || out == 0) {
    return false;
  }
  pbWireMessage_t msg;
  if (pbWireDecode(data, len, &msg) != PB_WIRE_REASON_OK || msg.msgId != MAVLINK_MSG_ID_PB_BEACON) {
    return false;
  }
  out->phase = msg.body.beacon.curve_phase;
  out->missionId = msg.body.beacon.mission_id;
  out->sender = msg.body.beacon.sender;
  out->state = msg.body.beacon.state;
  out->flags = msg.body.beacon.flags;
  out->seq = msg.seq;
  return true;
}

static size_t finish(int32_t reason, size_t len) {
  return reason == PB_WIRE_REASON_OK ? len : 0u;
}

size_t pbLinkEncodeBeacon(pbMissionLink_t* link, const pbLinkBeacon_t* b, uint8_t* buf) {
  if (link == 0 || b == 0 || buf == 0) {
    return 0;
  }
  mavlink_pb_beacon_t beacon;
  memset(&beacon, 0, sizeof(beacon));
  beacon.curve_phase = b->phase;
  beacon.mission_id = b->missionId;
  beacon.sender = b->sender;
  beacon.state = b->state;
  beacon.flags = b->flags;
  size_t len = 0;
  const int32_t reason = pbWireEncodeBeacon(&link->beaconTx, &beacon, buf, PB_LINK_MAX_FRAME, &len);
  return finish(reason, len);
}

size_t pbLinkEncodeStatus(pbMissionLink_t* link, const pbLinkStatus_t* s, uint8_t* buf) {
  if (link == 0 || s == 0 || buf == 0) {
    return 0;
  }
  mavlink_pb_status_t st;
  memset(&st, 0, sizeof(st));
  st.curve_phase = s->phase;
  st.u = s->u;
  st.e_norm = s->eNorm;
  st.mission_id = s->missionId;
  st.battery_mv = s->batteryMv;
  st.state = s->state;
  st.fresh_peers = s->freshPeers;
  st.beacon_loss = s->beaconLoss;
  st.last_error = s->lastError;
  st.flags = s->flags;
  size_t len = 0;
  const int32_t reason = pbWireEncodeStatus(&link->appTx, &st, buf, PB_LINK_MAX_FRAME, &len);
  return finish(reason, len);
}

size_t pbLinkEncodeCommandAck(pbMissionLink_t* link, uint16_t missionId, uint8_t command, uint8_t result,
                              uint8_t detail, uint8_t state, uint8_t commandSeq, uint8_t* buf) {
  if (link == 0 || buf == 0) {
    return 0;
  }
  mavlink_pb_command_ack_t ack;
  memset(&ack, 0, sizeof(ack));
  ack.mission_id = missionId;
  ack.command = command;
  ack.result = result;
  ack.detail = detail;
  ack.state = state;
  ack.command_seq = commandSeq;
  size_t len = 0;
  const int32_t reason = pbWireEncodeCommandAck(&link->appTx, &ack, buf, PB_LINK_MAX_FRAME, &len);
  return finish(reason, len);
}

size_t pbLinkEncodeConfigAck(pbMissionLink_t* link, uint32_t crc, uint16_t missionId, uint8_t result,
                             uint8_t detail, uint8_t* buf) {
  if (link == 0 || buf == 0) {
    return 0;
  }
  mavlink_pb_config_ack_t ack;
  memset(&ack, 0, sizeof(ack));
  ack.config_crc = crc;
  ack.mission_id = missionId;
  ack.result = result;
  ack.detail = detail;
  size_t len = 0;
  const int32_t reason = pbWireEncodeConfigAck(&link->appTx, &ack, buf, PB_LINK_MAX_FRAME, &len);
  return finish(reason, len);
}

size_t pbLinkEncodeHelloReply(pbMissionLink_t* link, uint8_t groundVersion, uint8_t* buf) {
  if (link == 0 || buf == 0) {
    return 0;
  }
  size_t len = 0;
  const int32_t reason = pbWireEncodeHelloReply(&link->appTx, groundVersion, buf, PB_LINK_MAX_FRAME, &len);
  return finish(reason, len);
}
