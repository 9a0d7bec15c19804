/**
 * @file mission_link.c
 * Wire handling of app_phasebal over pb_wire (mission_link.h).
 */
#include "mission_link.h"

#include <string.h>

#include "mission_fsm.h"
#include "pb_status.h"
#include "position_source.h"

/* One definition of every code that crosses the air (protocol/phasebal.xml):
 * the app's enums are tied to the generated ones here, value by value, so a
 * drone that disagrees with its own protocol definition does not compile.
 * tests/protocol/test_codes.py checks the other direction (every code of the
 * app's headers is in the XML, and every XML code has its app enum). */
#define PB_TIE(A, B) _Static_assert((int)(A) == (int)(B), #A " differs from " #B " (protocol/phasebal.xml)")
PB_TIE(PB_FSM_IDLE, PB_STATE_IDLE);
PB_TIE(PB_FSM_CONFIGURED, PB_STATE_CONFIGURED);
PB_TIE(PB_FSM_TAKEOFF, PB_STATE_TAKEOFF);
PB_TIE(PB_FSM_HOVER, PB_STATE_HOVER);
PB_TIE(PB_FSM_GOTO_START, PB_STATE_GOTO_START);
PB_TIE(PB_FSM_HOLD, PB_STATE_HOLD);
PB_TIE(PB_FSM_RUN, PB_STATE_RUN);
PB_TIE(PB_FSM_LANDING, PB_STATE_LANDING);
PB_TIE(PB_FSM_ABORT, PB_STATE_ABORT);
PB_TIE(PB_FSM_CMD_TAKEOFF, PB_CMD_TAKEOFF);
PB_TIE(PB_FSM_CMD_GO_TO_START, PB_CMD_GO_TO_START);
PB_TIE(PB_FSM_CMD_START, PB_CMD_START);
PB_TIE(PB_FSM_CMD_LAND, PB_CMD_LAND);
PB_TIE(PB_FSM_CMD_ABORT, PB_CMD_ABORT);
PB_TIE(PB_FSM_CMD_HEARTBEAT, PB_CMD_HEARTBEAT);
PB_TIE(PB_FSM_RESULT_OK, PB_RESULT_OK);
PB_TIE(PB_FSM_RESULT_NOT_CONFIGURED, PB_RESULT_NOT_CONFIGURED);
PB_TIE(PB_FSM_RESULT_WRONG_STATE, PB_RESULT_WRONG_STATE);
PB_TIE(PB_FSM_RESULT_UNSAFE, PB_RESULT_UNSAFE);
PB_TIE(PB_OK, PB_LAW_STATUS_OK);
PB_TIE(PB_ERR_CURVE_KIND, PB_LAW_STATUS_CURVE_KIND);
PB_TIE(PB_ERR_CURVE_DIRECTION, PB_LAW_STATUS_CURVE_DIRECTION);
PB_TIE(PB_ERR_CURVE_A, PB_LAW_STATUS_CURVE_A);
PB_TIE(PB_ERR_CURVE_B, PB_LAW_STATUS_CURVE_B);
PB_TIE(PB_ERR_CURVE_CENTER, PB_LAW_STATUS_CURVE_CENTER);
PB_TIE(PB_ERR_CURVE_ROTATION, PB_LAW_STATUS_CURVE_ROTATION);
PB_TIE(PB_ERR_KC, PB_LAW_STATUS_KC);
PB_TIE(PB_ERR_K, PB_LAW_STATUS_K);
PB_TIE(PB_ERR_DELTA, PB_LAW_STATUS_DELTA);
PB_TIE(PB_ERR_SPEED, PB_LAW_STATUS_SPEED);
PB_TIE(PB_ERR_U_MAX, PB_LAW_STATUS_U_MAX);
PB_TIE(PB_ERR_RATE, PB_LAW_STATUS_RATE);
PB_TIE(PB_ERR_N_AGENTS, PB_LAW_STATUS_N_AGENTS);
PB_TIE(PB_ERR_HARMONICS, PB_LAW_STATUS_HARMONICS);
PB_TIE(PB_ERR_PEER_TIMEOUT, PB_LAW_STATUS_PEER_TIMEOUT);
PB_TIE(PB_ERR_SAMPLED_CORRECTION, PB_LAW_STATUS_SAMPLED_CORRECTION);
PB_TIE(PB_ERR_RATE_LOW, PB_LAW_STATUS_RATE_LOW);
PB_TIE(PB_ERR_SPEED_LATENCY, PB_LAW_STATUS_SPEED_LATENCY);
PB_TIE(PB_ERR_NULL, PB_LAW_STATUS_NULL);
PB_TIE(PB_ERR_POSE, PB_LAW_STATUS_POSE);
PB_TIE(PB_ERR_MEMORY, PB_LAW_STATUS_MEMORY);
PB_TIE(PB_ERR_PEER_COUNT, PB_LAW_STATUS_PEER_COUNT);
PB_TIE(PB_ERR_NOT_CONFIGURED, PB_LAW_STATUS_NOT_CONFIGURED);
PB_TIE(PB_ERR_NON_FINITE, PB_LAW_STATUS_NON_FINITE);
PB_TIE(PB_APP_ERR_RATE, PB_APP_CHECK_RATE);
PB_TIE(PB_APP_ERR_AGENT_INDEX, PB_APP_CHECK_AGENT_INDEX);
PB_TIE(PB_APP_ERR_HEIGHT, PB_APP_CHECK_HEIGHT);
PB_TIE(PB_APP_ERR_HEADING_MODE, PB_APP_CHECK_HEADING_MODE);
PB_TIE(PB_APP_ERR_ARENA, PB_APP_CHECK_ARENA);
PB_TIE(PB_APP_ERR_START_ARENA, PB_APP_CHECK_START_ARENA);
PB_TIE(PB_APP_ERR_START_TUBE, PB_APP_CHECK_START_TUBE);
PB_TIE(PB_APP_ERR_LIMITS, PB_APP_CHECK_LIMITS);
PB_TIE(PB_APP_ERR_LAG, PB_APP_CHECK_LAG);
PB_TIE(PB_APP_ERR_POSITIONING, PB_APP_CHECK_POSITIONING);
PB_TIE(PB_APP_ERR_MOCAP, PB_FAILSAFE_MOCAP);
PB_TIE(PB_APP_ERR_HEARTBEAT, PB_FAILSAFE_HEARTBEAT);
PB_TIE(PB_APP_ERR_TUBE, PB_FAILSAFE_TUBE);
PB_TIE(PB_APP_ERR_ARENA_EXIT, PB_FAILSAFE_ARENA_EXIT);
PB_TIE(PB_APP_ERR_BATTERY, PB_FAILSAFE_BATTERY);
PB_TIE(PB_APP_ERR_ABORT, PB_FAILSAFE_ABORT);
PB_TIE(PB_APP_ERR_TUMBLED, PB_FAILSAFE_TUMBLED);
PB_TIE(PB_APP_ERR_LAW_STEP, PB_FAILSAFE_LAW_STEP);
PB_TIE(PB_APP_ERR_HL, PB_FAILSAFE_HL);
PB_TIE(PB_APP_ERR_RUN_TIME, PB_FAILSAFE_RUN_TIME);
PB_TIE(PB_APP_ERR_SETPOINT, PB_FAILSAFE_SETPOINT);
PB_TIE(PB_APP_ERR_CANNOT_FLY, PB_FAILSAFE_CANNOT_FLY);
PB_TIE(PB_APP_ERR_POSITION, PB_FAILSAFE_POSITION);
PB_TIE(PB_APP_ERR_ALONE, PB_FAILSAFE_ALONE);
PB_TIE(PB_APP_ERR_GROUND_LOST, PB_APP_NOTE_GROUND_LOST);
PB_TIE(PB_POS_SYSTEM_MOCAP, PB_POSITIONING_MOCAP);
PB_TIE(PB_POS_SYSTEM_LIGHTHOUSE, PB_POSITIONING_LIGHTHOUSE);
PB_TIE(PB_POS_SYSTEM_LOCO, PB_POSITIONING_LOCO);
PB_TIE(PB_FSM_GROUND_LINK_REQUIRED, PB_GROUND_LINK_REQUIRED);
PB_TIE(PB_FSM_GROUND_LINK_OPTIONAL, PB_GROUND_LINK_OPTIONAL);
PB_TIE(PB_POS_LOST, PB_WIRE_POSITION_VERDICT_MAX);
PB_TIE(PB_LH_MAX_BASE_STATIONS, PB_WIRE_MAX_BASE_STATIONS);
PB_TIE(PB_APP_ERR_PEER_SILENT, PB_APP_NOTE_PEER_SILENT);
PB_TIE(PB_APP_ERR_VERSION, PB_APP_NOTE_VERSION);
#undef PB_TIE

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
    case MAVLINK_MSG_ID_PB_CFG_POSITIONING:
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
  st.position = s->position;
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
