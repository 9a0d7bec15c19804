/**
 * @file pb_wire.c
 * Framing, field checks and configuration reassembly of the phasebal wire
 * protocol (see pb_wire.h and protocol/README.md). The field rules here are
 * mirrored one for one in ground/phasebal/protocol/wire.py; the shared
 * vectors in protocol/vectors/ hold both to the same answers.
 */
#include "pb_wire.h"

#include <math.h>
#include <string.h>

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "pb_wire copies payloads into the generated structs: little-endian targets only"
#endif

_Static_assert(PB_WIRE_MAX_FRAME <= PB_WIRE_APPCHANNEL_MTU, "a message exceeds the app channel");
_Static_assert(PB_WIRE_APPCHANNEL_MTU <= PB_WIRE_P2P_MTU, "P2P limit below app channel limit");
_Static_assert(PB_MAX_AGENTS <= 255, "agent index must fit uint8_t");

/** 2 pi rounded up to float: the largest curve phase a sender may report, rad. */
#define PB_WIRE_TWO_PI 6.2831855f

/** What the framing needs to know about each message. */
typedef struct {
  uint8_t id;
  uint8_t len;       /**< payload bytes (fixed: MAVLink v1 does not trim) */
  uint8_t crcExtra;  /**< CRC_EXTRA: hash of the message's layout */
} pbWireMessageInfo_t;

#define PB_WIRE_INFO(NAME) \
  { MAVLINK_MSG_ID_##NAME, MAVLINK_MSG_ID_##NAME##_LEN, MAVLINK_MSG_ID_##NAME##_CRC }

static const pbWireMessageInfo_t kMessages[] = {
    PB_WIRE_INFO(PB_HELLO),      PB_WIRE_INFO(PB_BEACON),     PB_WIRE_INFO(PB_COMMAND),
    PB_WIRE_INFO(PB_COMMAND_ACK), PB_WIRE_INFO(PB_STATUS),    PB_WIRE_INFO(PB_CFG_CURVE),
    PB_WIRE_INFO(PB_CFG_LAW),    PB_WIRE_INFO(PB_CFG_FLIGHT), PB_WIRE_INFO(PB_CFG_SAFETY),
    PB_WIRE_INFO(PB_CFG_START),  PB_WIRE_INFO(PB_CFG_TIMING), PB_WIRE_INFO(PB_CFG_POSITIONING),
    PB_WIRE_INFO(PB_CFG_COMMIT), PB_WIRE_INFO(PB_CONFIG_ACK),
};
#define PB_WIRE_N_MESSAGES ((int32_t)(sizeof(kMessages) / sizeof(kMessages[0])))

/* The decoder copies len bytes into the body union: it must be large enough. */
_Static_assert(sizeof(((pbWireMessage_t*)0)->body) >= MAVLINK_MAX_DIALECT_PAYLOAD_SIZE,
               "body union smaller than the largest payload");

static const pbWireMessageInfo_t* findMessage(uint8_t id) {
  for (int32_t i = 0; i < PB_WIRE_N_MESSAGES; i++) {
    if (kMessages[i].id == id) {
      return &kMessages[i];
    }
  }
  return NULL;
}

/** CRC-16/MCRF4XX of the frame bytes after the start byte, then CRC_EXTRA. */
static uint16_t frameCrc(const uint8_t* frame, uint8_t payloadLen, uint8_t crcExtra) {
  uint16_t crc = X25_INIT_CRC;
  for (uint32_t i = 1u; i < PB_WIRE_HEADER_LEN + (uint32_t)payloadLen; i++) {
    crc_accumulate(frame[i], &crc);
  }
  crc_accumulate(crcExtra, &crc);
  return crc;
}

/* ---- field rules -------------------------------------------------------- */

/** Outcome of a field rule: the reason and the field it names. */
typedef struct {
  int32_t reason;
  const char* field;
} pbWireVerdict_t;

static int32_t isFiniteFloat(float x) { return isfinite(x) ? 1 : 0; }

/* Each CHECK_* macro returns from the enclosing rule at the first failure,
 * so the field reported is the first offending one in declaration order. */
#define FAIL(REASON, NAME)             \
  do {                                 \
    verdict->reason = (REASON);        \
    verdict->field = (NAME);           \
    return;                            \
  } while (0)
#define CHECK_FINITE(M, F) \
  if (!isFiniteFloat((M)->F)) FAIL(PB_WIRE_REASON_NOT_FINITE, #F)
#define CHECK_RANGE(COND, F) \
  if (!(COND)) FAIL(PB_WIRE_REASON_RANGE, #F)
#define CHECK_VERSION(V, F) \
  if ((V) != PB_PROTOCOL_VERSION) FAIL(PB_WIRE_REASON_VERSION, #F)

static void checkHello(const mavlink_pb_hello_t* m, pbWireVerdict_t* verdict) {
  CHECK_VERSION(m->protocol_version, protocol_version);
  CHECK_RANGE(m->role == PB_ROLE_GROUND || m->role == PB_ROLE_DRONE, role);
  CHECK_RANGE(m->result < PB_RESULT_ENUM_END, result);
}

/* PB_STATE has a gap (8 is not a state): a range check would let it through. */
static int32_t stateKnown(uint8_t state) {
  switch (state) {
    case PB_STATE_IDLE:
    case PB_STATE_CONFIGURED:
    case PB_STATE_TAKEOFF:
    case PB_STATE_HOVER:
    case PB_STATE_GOTO_START:
    case PB_STATE_HOLD:
    case PB_STATE_RUN:
    case PB_STATE_LANDING:
    case PB_STATE_ABORT:
      return 1;
    default:
      return 0;
  }
}

/* sysId: the header's system id; a beacon's sender index must be sysId - 1. */
static void checkBeacon(const mavlink_pb_beacon_t* m, uint8_t sysId, pbWireVerdict_t* verdict) {
  CHECK_FINITE(m, curve_phase);
  CHECK_RANGE(m->curve_phase >= 0.0f && m->curve_phase <= PB_WIRE_TWO_PI, curve_phase);
  CHECK_RANGE(m->mission_id != 0u, mission_id);
  CHECK_RANGE(m->sender < PB_MAX_AGENTS && (uint32_t)m->sender + 1u == (uint32_t)sysId, sender);
  CHECK_RANGE(stateKnown(m->state), state);
  CHECK_RANGE((m->flags & (uint8_t)~PB_WIRE_AGENT_FLAG_MASK) == 0u, flags);
}

static void checkCommand(const mavlink_pb_command_t* m, pbWireVerdict_t* verdict) {
  CHECK_VERSION(m->protocol_version, protocol_version);
  CHECK_RANGE(m->command >= PB_CMD_TAKEOFF && m->command < PB_CMD_ENUM_END, command);
}

static void checkCommandAck(const mavlink_pb_command_ack_t* m, pbWireVerdict_t* verdict) {
  CHECK_RANGE(m->command >= PB_CMD_TAKEOFF && m->command < PB_CMD_ENUM_END, command);
  CHECK_RANGE(m->result < PB_RESULT_ENUM_END, result);
  CHECK_RANGE(stateKnown(m->state), state);
}

static void checkStatus(const mavlink_pb_status_t* m, pbWireVerdict_t* verdict) {
  CHECK_FINITE(m, curve_phase);
  CHECK_FINITE(m, u);
  CHECK_FINITE(m, e_norm);
  CHECK_RANGE(m->curve_phase >= 0.0f && m->curve_phase <= PB_WIRE_TWO_PI, curve_phase);
  CHECK_RANGE(m->e_norm >= 0.0f, e_norm);
  CHECK_RANGE(stateKnown(m->state), state);
  CHECK_RANGE(m->fresh_peers <= PB_MAX_AGENTS, fresh_peers);
  CHECK_RANGE(m->beacon_loss <= 100u, beacon_loss);
  CHECK_RANGE((m->flags & (uint8_t)~PB_WIRE_AGENT_FLAG_MASK) == 0u, flags);
  CHECK_RANGE((m->position & PB_WIRE_POSITION_VERDICT_MASK) <= PB_WIRE_POSITION_VERDICT_MAX, position);
}

static void checkCfgCurve(const mavlink_pb_cfg_curve_t* m, pbWireVerdict_t* verdict) {
  CHECK_FINITE(m, a);
  CHECK_FINITE(m, b);
  CHECK_FINITE(m, center_x);
  CHECK_FINITE(m, center_y);
  CHECK_FINITE(m, rotation);
  CHECK_RANGE(m->mission_id != 0u, mission_id);
}

static void checkCfgLaw(const mavlink_pb_cfg_law_t* m, pbWireVerdict_t* verdict) {
  CHECK_FINITE(m, kc);
  CHECK_FINITE(m, k);
  CHECK_FINITE(m, delta);
  CHECK_FINITE(m, speed);
  CHECK_FINITE(m, u_max);
  CHECK_RANGE(m->mission_id != 0u, mission_id);
}

static void checkCfgFlight(const mavlink_pb_cfg_flight_t* m, pbWireVerdict_t* verdict) {
  CHECK_FINITE(m, height);
  CHECK_FINITE(m, rate_hz);
  CHECK_FINITE(m, peer_timeout_s);
  CHECK_RANGE(m->mission_id != 0u, mission_id);
  CHECK_RANGE(m->curve_kind < PB_CURVE_KIND_ENUM_END, curve_kind);
  CHECK_RANGE(m->direction == PB_DIRECTION_CCW || m->direction == PB_DIRECTION_CW, direction);
  /* n_agents and harmonics size the drone's peer table and coupling sum. */
  CHECK_RANGE(m->n_agents >= 1u && m->n_agents <= PB_MAX_AGENTS, n_agents);
  CHECK_RANGE(m->agent_index < m->n_agents, agent_index);
  CHECK_RANGE(m->harmonics >= PB_HARMONICS_SPLAY && m->harmonics <= PB_MAX_HARMONICS, harmonics);
  CHECK_RANGE(m->heading_mode < PB_HEADING_MODE_ENUM_END, heading_mode);
  CHECK_RANGE(m->sampled_correction <= 1u, sampled_correction);
}

static void checkCfgSafety(const mavlink_pb_cfg_safety_t* m, pbWireVerdict_t* verdict) {
  CHECK_RANGE(m->arena_min_x < m->arena_max_x, arena_max_x);
  CHECK_RANGE(m->arena_min_y < m->arena_max_y, arena_max_y);
  CHECK_RANGE(m->arena_min_z < m->arena_max_z, arena_max_z);
  CHECK_RANGE(m->mission_id != 0u, mission_id);
  CHECK_RANGE(m->mocap_timeout_ms > 0u, mocap_timeout_ms);
  CHECK_RANGE(m->heartbeat_timeout_ms > 0u, heartbeat_timeout_ms);
}

static void checkCfgStart(const mavlink_pb_cfg_start_t* m, pbWireVerdict_t* verdict) {
  CHECK_FINITE(m, start_x);
  CHECK_FINITE(m, start_y);
  CHECK_FINITE(m, start_heading);
  CHECK_RANGE(m->mission_id != 0u, mission_id);
}

static void checkCfgTiming(const mavlink_pb_cfg_timing_t* m, pbWireVerdict_t* verdict) {
  CHECK_FINITE(m, takeoff_s);
  CHECK_FINITE(m, land_s);
  CHECK_FINITE(m, goto_speed);
  CHECK_FINITE(m, run_limit_s);
  CHECK_RANGE(m->takeoff_s >= PB_WIRE_HL_DURATION_MIN_S && m->takeoff_s <= PB_WIRE_HL_DURATION_MAX_S,
              takeoff_s);
  CHECK_RANGE(m->land_s >= PB_WIRE_HL_DURATION_MIN_S && m->land_s <= PB_WIRE_HL_DURATION_MAX_S, land_s);
  CHECK_RANGE(m->goto_speed >= PB_WIRE_GOTO_SPEED_MIN && m->goto_speed <= PB_WIRE_GOTO_SPEED_MAX,
              goto_speed);
  CHECK_RANGE(m->run_limit_s >= PB_WIRE_RUN_LIMIT_MIN_S && m->run_limit_s <= PB_WIRE_RUN_LIMIT_MAX_S,
              run_limit_s);
  CHECK_RANGE(m->mission_id != 0u, mission_id);
}

static void checkCfgPositioning(const mavlink_pb_cfg_positioning_t* m, pbWireVerdict_t* verdict) {
  CHECK_RANGE(m->std_max_mm <= PB_WIRE_POSITION_STD_MAX_MM, std_max_mm);
  CHECK_RANGE(m->health_timeout_ms >= 1u && m->health_timeout_ms <= PB_WIRE_HEALTH_TIMEOUT_MAX_MS,
              health_timeout_ms);
  CHECK_RANGE(m->mission_id != 0u, mission_id);
  CHECK_RANGE(m->system < PB_POSITIONING_ENUM_END, system);
  CHECK_RANGE(m->ground_link < PB_GROUND_LINK_ENUM_END, ground_link);
  CHECK_RANGE(m->min_base_stations <= PB_WIRE_MAX_BASE_STATIONS, min_base_stations);
}

static void checkCfgCommit(const mavlink_pb_cfg_commit_t* m, pbWireVerdict_t* verdict) {
  CHECK_RANGE(m->mission_id != 0u, mission_id);
}

static void checkConfigAck(const mavlink_pb_config_ack_t* m, pbWireVerdict_t* verdict) {
  CHECK_RANGE(m->result < PB_RESULT_ENUM_END, result);
}

/** Apply the field rules of msg->msgId to msg->body. */
static pbWireVerdict_t checkFields(const pbWireMessage_t* msg) {
  pbWireVerdict_t verdict = {PB_WIRE_REASON_OK, ""};
  switch (msg->msgId) {
    case MAVLINK_MSG_ID_PB_HELLO: checkHello(&msg->body.hello, &verdict); break;
    case MAVLINK_MSG_ID_PB_BEACON: checkBeacon(&msg->body.beacon, msg->sysId, &verdict); break;
    case MAVLINK_MSG_ID_PB_COMMAND: checkCommand(&msg->body.command, &verdict); break;
    case MAVLINK_MSG_ID_PB_COMMAND_ACK: checkCommandAck(&msg->body.commandAck, &verdict); break;
    case MAVLINK_MSG_ID_PB_STATUS: checkStatus(&msg->body.status, &verdict); break;
    case MAVLINK_MSG_ID_PB_CFG_CURVE: checkCfgCurve(&msg->body.cfgCurve, &verdict); break;
    case MAVLINK_MSG_ID_PB_CFG_LAW: checkCfgLaw(&msg->body.cfgLaw, &verdict); break;
    case MAVLINK_MSG_ID_PB_CFG_FLIGHT: checkCfgFlight(&msg->body.cfgFlight, &verdict); break;
    case MAVLINK_MSG_ID_PB_CFG_SAFETY: checkCfgSafety(&msg->body.cfgSafety, &verdict); break;
    case MAVLINK_MSG_ID_PB_CFG_START: checkCfgStart(&msg->body.cfgStart, &verdict); break;
    case MAVLINK_MSG_ID_PB_CFG_TIMING: checkCfgTiming(&msg->body.cfgTiming, &verdict); break;
    case MAVLINK_MSG_ID_PB_CFG_POSITIONING:
      checkCfgPositioning(&msg->body.cfgPositioning, &verdict);
      break;
    case MAVLINK_MSG_ID_PB_CFG_COMMIT: checkCfgCommit(&msg->body.cfgCommit, &verdict); break;
    case MAVLINK_MSG_ID_PB_CONFIG_ACK: checkConfigAck(&msg->body.configAck, &verdict); break;
    default:
      verdict.reason = PB_WIRE_REASON_UNKNOWN_MESSAGE;
      break;
  }
  return verdict;
}

/* ---- framing ------------------------------------------------------------ */

int32_t pbWireDecode(const uint8_t* buf, size_t len, pbWireMessage_t* out) {
  if (out == NULL) {
    return PB_WIRE_REASON_NULL;
  }
  memset(out, 0, sizeof(*out));
  out->field = "";
  if (buf == NULL) {
    return PB_WIRE_REASON_NULL;
  }
  if (len < PB_WIRE_OVERHEAD) {
    return PB_WIRE_REASON_LENGTH;
  }
  if (buf[0] != PB_WIRE_STX) {
    return PB_WIRE_REASON_FRAMING;
  }
  /* One frame per radio packet: the length byte must account for every byte. */
  const uint8_t payloadLen = buf[1];
  if ((size_t)payloadLen + PB_WIRE_OVERHEAD != len) {
    return PB_WIRE_REASON_LENGTH;
  }
  const pbWireMessageInfo_t* info = findMessage(buf[5]);
  if (info == NULL) {
    return PB_WIRE_REASON_UNKNOWN_MESSAGE;
  }
  if (payloadLen != info->len) {
    return PB_WIRE_REASON_LENGTH;
  }
  const uint16_t crc = frameCrc(buf, payloadLen, info->crcExtra);
  const size_t crcAt = PB_WIRE_HEADER_LEN + (size_t)payloadLen;
  if ((uint8_t)(crc & 0xFFu) != buf[crcAt] || (uint8_t)(crc >> 8) != buf[crcAt + 1u]) {
    return PB_WIRE_REASON_CRC;
  }
  out->seq = buf[2];
  out->sysId = buf[3];
  out->compId = buf[4];
  out->msgId = info->id;
  memcpy(&out->body, &buf[PB_WIRE_HEADER_LEN], payloadLen);
  const pbWireVerdict_t verdict = checkFields(out);
  out->field = verdict.field;
  return verdict.reason;
}

int32_t pbWireEncode(const pbWireMessage_t* msg, uint8_t* buf, size_t cap, size_t* len) {
  if (len != NULL) {
    *len = 0u;
  }
  if (msg == NULL || buf == NULL || len == NULL) {
    return PB_WIRE_REASON_NULL;
  }
  const pbWireMessageInfo_t* info = findMessage(msg->msgId);
  if (info == NULL) {
    return PB_WIRE_REASON_UNKNOWN_MESSAGE;
  }
  const size_t frameLen = (size_t)info->len + PB_WIRE_OVERHEAD;
  if (cap < frameLen) {
    return PB_WIRE_REASON_BUFFER;
  }
  /* The drone never sends what it would itself refuse. */
  const pbWireVerdict_t verdict = checkFields(msg);
  if (verdict.reason != PB_WIRE_REASON_OK) {
    return verdict.reason;
  }
  buf[0] = PB_WIRE_STX;
  buf[1] = info->len;
  buf[2] = msg->seq;
  buf[3] = msg->sysId;
  buf[4] = msg->compId;
  buf[5] = info->id;
  memcpy(&buf[PB_WIRE_HEADER_LEN], &msg->body, info->len);
  const uint16_t crc = frameCrc(buf, info->len, info->crcExtra);
  buf[PB_WIRE_HEADER_LEN + info->len] = (uint8_t)(crc & 0xFFu);
  buf[PB_WIRE_HEADER_LEN + info->len + 1u] = (uint8_t)(crc >> 8);
  *len = frameLen;
  return PB_WIRE_REASON_OK;
}

void pbWireSenderInit(pbWireSender_t* tx, uint8_t sysId) {
  if (tx == NULL) {
    return;
  }
  tx->sysId = sysId;
  tx->compId = PB_WIRE_COMPONENT_ID;
  tx->seq = 0u;
}

int32_t pbWireSend(pbWireSender_t* tx, pbWireMessage_t* msg, uint8_t* buf, size_t cap, size_t* len) {
  if (tx == NULL || msg == NULL) {
    if (len != NULL) {
      *len = 0u;
    }
    return PB_WIRE_REASON_NULL;
  }
  msg->sysId = tx->sysId;
  msg->compId = tx->compId;
  msg->seq = tx->seq;
  const int32_t reason = pbWireEncode(msg, buf, cap, len);
  if (reason == PB_WIRE_REASON_OK) {
    tx->seq = (uint8_t)(tx->seq + 1u);
  }
  return reason;
}

int32_t pbWireEncodeBeacon(pbWireSender_t* tx, const mavlink_pb_beacon_t* beacon, uint8_t* buf,
                           size_t cap, size_t* len) {
  pbWireMessage_t msg;
  memset(&msg, 0, sizeof(msg));
  if (beacon == NULL) {
    return pbWireSend(tx, NULL, buf, cap, len);
  }
  msg.msgId = MAVLINK_MSG_ID_PB_BEACON;
  msg.body.beacon = *beacon;
  return pbWireSend(tx, &msg, buf, cap, len);
}

int32_t pbWireEncodeStatus(pbWireSender_t* tx, const mavlink_pb_status_t* status, uint8_t* buf,
                           size_t cap, size_t* len) {
  pbWireMessage_t msg;
  memset(&msg, 0, sizeof(msg));
  if (status == NULL) {
    return pbWireSend(tx, NULL, buf, cap, len);
  }
  msg.msgId = MAVLINK_MSG_ID_PB_STATUS;
  msg.body.status = *status;
  return pbWireSend(tx, &msg, buf, cap, len);
}

int32_t pbWireEncodeCommandAck(pbWireSender_t* tx, const mavlink_pb_command_ack_t* ack,
                               uint8_t* buf, size_t cap, size_t* len) {
  pbWireMessage_t msg;
  memset(&msg, 0, sizeof(msg));
  if (ack == NULL) {
    return pbWireSend(tx, NULL, buf, cap, len);
  }
  msg.msgId = MAVLINK_MSG_ID_PB_COMMAND_ACK;
  msg.body.commandAck = *ack;
  return pbWireSend(tx, &msg, buf, cap, len);
}

int32_t pbWireEncodeConfigAck(pbWireSender_t* tx, const mavlink_pb_config_ack_t* ack, uint8_t* buf,
                              size_t cap, size_t* len) {
  pbWireMessage_t msg;
  memset(&msg, 0, sizeof(msg));
  if (ack == NULL) {
    return pbWireSend(tx, NULL, buf, cap, len);
  }
  msg.msgId = MAVLINK_MSG_ID_PB_CONFIG_ACK;
  msg.body.configAck = *ack;
  return pbWireSend(tx, &msg, buf, cap, len);
}

int32_t pbWireEncodeHelloReply(pbWireSender_t* tx, uint8_t groundVersion, uint8_t* buf, size_t cap,
                               size_t* len) {
  pbWireMessage_t msg;
  memset(&msg, 0, sizeof(msg));
  msg.msgId = MAVLINK_MSG_ID_PB_HELLO;
  msg.body.hello.protocol_version = PB_PROTOCOL_VERSION;
  msg.body.hello.peer_version = groundVersion;
  msg.body.hello.role = PB_ROLE_DRONE;
  msg.body.hello.result =
      groundVersion == PB_PROTOCOL_VERSION ? PB_RESULT_OK : PB_RESULT_VERSION_MISMATCH;
  return pbWireSend(tx, &msg, buf, cap, len);
}

/* ---- mission configuration ---------------------------------------------- */

uint32_t pbWireCrc32(const uint8_t* data, size_t len, uint32_t crc) {
  if (data == NULL) {
    return crc;
  }
  crc = ~crc;
  for (size_t i = 0u; i < len; i++) {
    crc ^= data[i];
    for (int32_t bit = 0; bit < 8; bit++) {
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
  }
  return ~crc;
}

void pbWireConfigReset(pbWireConfigAssembly_t* cfg) {
  if (cfg != NULL) {
    memset(cfg, 0, sizeof(*cfg));
  }
}

int32_t pbWireConfigAddPart(pbWireConfigAssembly_t* cfg, const pbWireMessage_t* msg) {
  if (cfg == NULL || msg == NULL) {
    return PB_WIRE_REASON_NULL;
  }
  uint16_t missionId;
  switch (msg->msgId) {
    case MAVLINK_MSG_ID_PB_CFG_CURVE: missionId = msg->body.cfgCurve.mission_id; break;
    case MAVLINK_MSG_ID_PB_CFG_LAW: missionId = msg->body.cfgLaw.mission_id; break;
    case MAVLINK_MSG_ID_PB_CFG_FLIGHT: missionId = msg->body.cfgFlight.mission_id; break;
    case MAVLINK_MSG_ID_PB_CFG_SAFETY: missionId = msg->body.cfgSafety.mission_id; break;
    case MAVLINK_MSG_ID_PB_CFG_START: missionId = msg->body.cfgStart.mission_id; break;
    case MAVLINK_MSG_ID_PB_CFG_TIMING: missionId = msg->body.cfgTiming.mission_id; break;
    case MAVLINK_MSG_ID_PB_CFG_POSITIONING: missionId = msg->body.cfgPositioning.mission_id; break;
    default: return PB_WIRE_REASON_UNKNOWN_MESSAGE;
  }
  if (missionId != cfg->missionId) {
    pbWireConfigReset(cfg);
    cfg->missionId = missionId;
  }
  switch (msg->msgId) {
    case MAVLINK_MSG_ID_PB_CFG_CURVE: cfg->curve = msg->body.cfgCurve; cfg->partsHeld |= 1u; break;
    case MAVLINK_MSG_ID_PB_CFG_LAW: cfg->law = msg->body.cfgLaw; cfg->partsHeld |= 2u; break;
    case MAVLINK_MSG_ID_PB_CFG_FLIGHT: cfg->flight = msg->body.cfgFlight; cfg->partsHeld |= 4u; break;
    case MAVLINK_MSG_ID_PB_CFG_SAFETY: cfg->safety = msg->body.cfgSafety; cfg->partsHeld |= 8u; break;
    case MAVLINK_MSG_ID_PB_CFG_START: cfg->start = msg->body.cfgStart; cfg->partsHeld |= 16u; break;
    case MAVLINK_MSG_ID_PB_CFG_TIMING: cfg->timing = msg->body.cfgTiming; cfg->partsHeld |= 32u; break;
    default: cfg->positioning = msg->body.cfgPositioning; cfg->partsHeld |= 64u; break;
  }
  return PB_WIRE_REASON_OK;
}

uint32_t pbWireConfigCrc(const pbWireConfigAssembly_t* cfg) {
  if (cfg == NULL) {
    return 0u;
  }
  /* Over the payload bytes exactly as they crossed the air (struct = payload). */
  uint32_t crc = pbWireCrc32((const uint8_t*)&cfg->curve, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN, 0u);
  crc = pbWireCrc32((const uint8_t*)&cfg->law, MAVLINK_MSG_ID_PB_CFG_LAW_LEN, crc);
  crc = pbWireCrc32((const uint8_t*)&cfg->flight, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN, crc);
  crc = pbWireCrc32((const uint8_t*)&cfg->safety, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN, crc);
  crc = pbWireCrc32((const uint8_t*)&cfg->start, MAVLINK_MSG_ID_PB_CFG_START_LEN, crc);
  crc = pbWireCrc32((const uint8_t*)&cfg->timing, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN, crc);
  return pbWireCrc32((const uint8_t*)&cfg->positioning, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN, crc);
}

int32_t pbWireConfigCommit(const pbWireConfigAssembly_t* cfg, const mavlink_pb_cfg_commit_t* commit,
                           pbMissionConfig_t* out, uint32_t* crcHeld) {
  if (crcHeld != NULL) {
    *crcHeld = 0u;
  }
  if (cfg == NULL || commit == NULL || out == NULL) {
    return PB_RESULT_CONFIG_INCOMPLETE;
  }
  if (cfg->partsHeld != 0u && commit->mission_id != cfg->missionId) {
    return PB_RESULT_WRONG_MISSION;
  }
  if (cfg->partsHeld != PB_WIRE_CONFIG_ALL_PARTS) {
    return PB_RESULT_CONFIG_INCOMPLETE;
  }
  const uint32_t crc = pbWireConfigCrc(cfg);
  if (crcHeld != NULL) {
    *crcHeld = crc;
  }
  if (crc != commit->config_crc) {
    return PB_RESULT_CONFIG_CHECKSUM;
  }
  memset(out, 0, sizeof(*out));
  out->missionId = cfg->missionId;
  out->configCrc = crc;
  out->law.curve.kind = (int32_t)cfg->flight.curve_kind;
  out->law.curve.direction = (int32_t)cfg->flight.direction;
  out->law.curve.a = cfg->curve.a;
  out->law.curve.b = cfg->curve.b;
  out->law.curve.centerX = cfg->curve.center_x;
  out->law.curve.centerY = cfg->curve.center_y;
  out->law.curve.rotation = cfg->curve.rotation;
  out->law.kc = cfg->law.kc;
  out->law.k = cfg->law.k;
  out->law.delta = cfg->law.delta;
  out->law.speed = cfg->law.speed;
  out->law.uMax = cfg->law.u_max;
  out->law.rateHz = cfg->flight.rate_hz;
  out->law.nAgents = (int32_t)cfg->flight.n_agents;
  out->law.harmonics = (int32_t)cfg->flight.harmonics;
  out->law.peerTimeoutS = cfg->flight.peer_timeout_s;
  out->law.sampledCorrection = (int32_t)cfg->flight.sampled_correction;
  out->height = cfg->flight.height;
  out->agentIndex = (int32_t)cfg->flight.agent_index;
  out->headingMode = (int32_t)cfg->flight.heading_mode;
  out->arenaMin[0] = (float)cfg->safety.arena_min_x * 0.001f;
  out->arenaMin[1] = (float)cfg->safety.arena_min_y * 0.001f;
  out->arenaMin[2] = (float)cfg->safety.arena_min_z * 0.001f;
  out->arenaMax[0] = (float)cfg->safety.arena_max_x * 0.001f;
  out->arenaMax[1] = (float)cfg->safety.arena_max_y * 0.001f;
  out->arenaMax[2] = (float)cfg->safety.arena_max_z * 0.001f;
  out->mocapTimeoutMs = cfg->safety.mocap_timeout_ms;
  out->heartbeatTimeoutMs = cfg->safety.heartbeat_timeout_ms;
  out->tubeMargin = (float)cfg->safety.tube_margin_mm * 0.001f;
  out->batteryMinV = (float)cfg->safety.battery_min_mv * 0.001f;
  out->startX = cfg->start.start_x;
  out->startY = cfg->start.start_y;
  out->startHeading = cfg->start.start_heading;
  out->takeoffDurationS = cfg->timing.takeoff_s;
  out->landDurationS = cfg->timing.land_s;
  out->gotoSpeed = cfg->timing.goto_speed;
  out->runLimitS = cfg->timing.run_limit_s;
  out->positioningSystem = (int32_t)cfg->positioning.system;
  out->groundLink = (int32_t)cfg->positioning.ground_link;
  out->positionStdMaxM = (float)cfg->positioning.std_max_mm * 0.001f;
  out->healthTimeoutMs = cfg->positioning.health_timeout_ms;
  out->minBaseStations = (int32_t)cfg->positioning.min_base_stations;
  return PB_RESULT_OK;
}

const char* pbWireReasonName(int32_t reason) {
  switch (reason) {
    case PB_WIRE_REASON_OK: return "OK";
    case PB_WIRE_REASON_LENGTH: return "LENGTH";
    case PB_WIRE_REASON_FRAMING: return "FRAMING";
    case PB_WIRE_REASON_CRC: return "CRC";
    case PB_WIRE_REASON_UNKNOWN_MESSAGE: return "UNKNOWN_MESSAGE";
    case PB_WIRE_REASON_VERSION: return "VERSION";
    case PB_WIRE_REASON_RANGE: return "RANGE";
    case PB_WIRE_REASON_NOT_FINITE: return "NOT_FINITE";
    case PB_WIRE_REASON_BUFFER: return "BUFFER";
    case PB_WIRE_REASON_NULL: return "NULL";
    default: return "?";
  }
}
