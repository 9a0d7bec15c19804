#pragma once
// MESSAGE PB_CFG_FLIGHT PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_CFG_FLIGHT 12


typedef struct __mavlink_pb_cfg_flight_t {
 float height; /*< [m] Flight height.*/
 float rate_hz; /*< [Hz] Control rate.*/
 float peer_timeout_s; /*< [s] Peers older than this leave the coupling sum.*/
 uint16_t mission_id; /*<  Mission this part belongs to (nonzero).*/
 uint8_t curve_kind; /*<  Curve kind.*/
 int8_t direction; /*<  Travel direction (pbDirection_t): +1 CCW, -1 CW.*/
 uint8_t n_agents; /*<  Swarm size N, 1..64.*/
 uint8_t agent_index; /*<  This drone's index, 0..N-1.*/
 int8_t harmonics; /*<  Coupling harmonics M, 0..32, or -1 for splay (floor(N/2)).*/
 uint8_t heading_mode; /*<  Heading realisation.*/
 uint8_t sampled_correction; /*<  1: evaluate the law half a period ahead; 0: plain.*/
} mavlink_pb_cfg_flight_t;

#define MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN 21
#define MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN 21
#define MAVLINK_MSG_ID_12_LEN 21
#define MAVLINK_MSG_ID_12_MIN_LEN 21

#define MAVLINK_MSG_ID_PB_CFG_FLIGHT_CRC 249
#define MAVLINK_MSG_ID_12_CRC 249



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_CFG_FLIGHT { \
    12, \
    "PB_CFG_FLIGHT", \
    11, \
    {  { "height", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_flight_t, height) }, \
         { "rate_hz", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_flight_t, rate_hz) }, \
         { "peer_timeout_s", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_flight_t, peer_timeout_s) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_pb_cfg_flight_t, mission_id) }, \
         { "curve_kind", NULL, MAVLINK_TYPE_UINT8_T, 0, 14, offsetof(mavlink_pb_cfg_flight_t, curve_kind) }, \
         { "direction", NULL, MAVLINK_TYPE_INT8_T, 0, 15, offsetof(mavlink_pb_cfg_flight_t, direction) }, \
         { "n_agents", NULL, MAVLINK_TYPE_UINT8_T, 0, 16, offsetof(mavlink_pb_cfg_flight_t, n_agents) }, \
         { "agent_index", NULL, MAVLINK_TYPE_UINT8_T, 0, 17, offsetof(mavlink_pb_cfg_flight_t, agent_index) }, \
         { "harmonics", NULL, MAVLINK_TYPE_INT8_T, 0, 18, offsetof(mavlink_pb_cfg_flight_t, harmonics) }, \
         { "heading_mode", NULL, MAVLINK_TYPE_UINT8_T, 0, 19, offsetof(mavlink_pb_cfg_flight_t, heading_mode) }, \
         { "sampled_correction", NULL, MAVLINK_TYPE_UINT8_T, 0, 20, offsetof(mavlink_pb_cfg_flight_t, sampled_correction) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_CFG_FLIGHT { \
    "PB_CFG_FLIGHT", \
    11, \
    {  { "height", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_flight_t, height) }, \
         { "rate_hz", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_flight_t, rate_hz) }, \
         { "peer_timeout_s", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_flight_t, peer_timeout_s) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_pb_cfg_flight_t, mission_id) }, \
         { "curve_kind", NULL, MAVLINK_TYPE_UINT8_T, 0, 14, offsetof(mavlink_pb_cfg_flight_t, curve_kind) }, \
         { "direction", NULL, MAVLINK_TYPE_INT8_T, 0, 15, offsetof(mavlink_pb_cfg_flight_t, direction) }, \
         { "n_agents", NULL, MAVLINK_TYPE_UINT8_T, 0, 16, offsetof(mavlink_pb_cfg_flight_t, n_agents) }, \
         { "agent_index", NULL, MAVLINK_TYPE_UINT8_T, 0, 17, offsetof(mavlink_pb_cfg_flight_t, agent_index) }, \
         { "harmonics", NULL, MAVLINK_TYPE_INT8_T, 0, 18, offsetof(mavlink_pb_cfg_flight_t, harmonics) }, \
         { "heading_mode", NULL, MAVLINK_TYPE_UINT8_T, 0, 19, offsetof(mavlink_pb_cfg_flight_t, heading_mode) }, \
         { "sampled_correction", NULL, MAVLINK_TYPE_UINT8_T, 0, 20, offsetof(mavlink_pb_cfg_flight_t, sampled_correction) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_cfg_flight message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param height [m] Flight height.
 * @param rate_hz [Hz] Control rate.
 * @param peer_timeout_s [s] Peers older than this leave the coupling sum.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param curve_kind  Curve kind.
 * @param direction  Travel direction (pbDirection_t): +1 CCW, -1 CW.
 * @param n_agents  Swarm size N, 1..64.
 * @param agent_index  This drone's index, 0..N-1.
 * @param harmonics  Coupling harmonics M, 0..32, or -1 for splay (floor(N/2)).
 * @param heading_mode  Heading realisation.
 * @param sampled_correction  1: evaluate the law half a period ahead; 0: plain.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_flight_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               float height, float rate_hz, float peer_timeout_s, uint16_t mission_id, uint8_t curve_kind, int8_t direction, uint8_t n_agents, uint8_t agent_index, int8_t harmonics, uint8_t heading_mode, uint8_t sampled_correction)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN];
    _mav_put_float(buf, 0, height);
    _mav_put_float(buf, 4, rate_hz);
    _mav_put_float(buf, 8, peer_timeout_s);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint8_t(buf, 14, curve_kind);
    _mav_put_int8_t(buf, 15, direction);
    _mav_put_uint8_t(buf, 16, n_agents);
    _mav_put_uint8_t(buf, 17, agent_index);
    _mav_put_int8_t(buf, 18, harmonics);
    _mav_put_uint8_t(buf, 19, heading_mode);
    _mav_put_uint8_t(buf, 20, sampled_correction);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN);
#else
    mavlink_pb_cfg_flight_t packet;
    packet.height = height;
    packet.rate_hz = rate_hz;
    packet.peer_timeout_s = peer_timeout_s;
    packet.mission_id = mission_id;
    packet.curve_kind = curve_kind;
    packet.direction = direction;
    packet.n_agents = n_agents;
    packet.agent_index = agent_index;
    packet.harmonics = harmonics;
    packet.heading_mode = heading_mode;
    packet.sampled_correction = sampled_correction;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_FLIGHT;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_CRC);
}

/**
 * @brief Pack a pb_cfg_flight message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param height [m] Flight height.
 * @param rate_hz [Hz] Control rate.
 * @param peer_timeout_s [s] Peers older than this leave the coupling sum.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param curve_kind  Curve kind.
 * @param direction  Travel direction (pbDirection_t): +1 CCW, -1 CW.
 * @param n_agents  Swarm size N, 1..64.
 * @param agent_index  This drone's index, 0..N-1.
 * @param harmonics  Coupling harmonics M, 0..32, or -1 for splay (floor(N/2)).
 * @param heading_mode  Heading realisation.
 * @param sampled_correction  1: evaluate the law half a period ahead; 0: plain.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_flight_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               float height, float rate_hz, float peer_timeout_s, uint16_t mission_id, uint8_t curve_kind, int8_t direction, uint8_t n_agents, uint8_t agent_index, int8_t harmonics, uint8_t heading_mode, uint8_t sampled_correction)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN];
    _mav_put_float(buf, 0, height);
    _mav_put_float(buf, 4, rate_hz);
    _mav_put_float(buf, 8, peer_timeout_s);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint8_t(buf, 14, curve_kind);
    _mav_put_int8_t(buf, 15, direction);
    _mav_put_uint8_t(buf, 16, n_agents);
    _mav_put_uint8_t(buf, 17, agent_index);
    _mav_put_int8_t(buf, 18, harmonics);
    _mav_put_uint8_t(buf, 19, heading_mode);
    _mav_put_uint8_t(buf, 20, sampled_correction);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN);
#else
    mavlink_pb_cfg_flight_t packet;
    packet.height = height;
    packet.rate_hz = rate_hz;
    packet.peer_timeout_s = peer_timeout_s;
    packet.mission_id = mission_id;
    packet.curve_kind = curve_kind;
    packet.direction = direction;
    packet.n_agents = n_agents;
    packet.agent_index = agent_index;
    packet.harmonics = harmonics;
    packet.heading_mode = heading_mode;
    packet.sampled_correction = sampled_correction;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_FLIGHT;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN);
#endif
}

/**
 * @brief Pack a pb_cfg_flight message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param height [m] Flight height.
 * @param rate_hz [Hz] Control rate.
 * @param peer_timeout_s [s] Peers older than this leave the coupling sum.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param curve_kind  Curve kind.
 * @param direction  Travel direction (pbDirection_t): +1 CCW, -1 CW.
 * @param n_agents  Swarm size N, 1..64.
 * @param agent_index  This drone's index, 0..N-1.
 * @param harmonics  Coupling harmonics M, 0..32, or -1 for splay (floor(N/2)).
 * @param heading_mode  Heading realisation.
 * @param sampled_correction  1: evaluate the law half a period ahead; 0: plain.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_flight_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   float height,float rate_hz,float peer_timeout_s,uint16_t mission_id,uint8_t curve_kind,int8_t direction,uint8_t n_agents,uint8_t agent_index,int8_t harmonics,uint8_t heading_mode,uint8_t sampled_correction)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN];
    _mav_put_float(buf, 0, height);
    _mav_put_float(buf, 4, rate_hz);
    _mav_put_float(buf, 8, peer_timeout_s);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint8_t(buf, 14, curve_kind);
    _mav_put_int8_t(buf, 15, direction);
    _mav_put_uint8_t(buf, 16, n_agents);
    _mav_put_uint8_t(buf, 17, agent_index);
    _mav_put_int8_t(buf, 18, harmonics);
    _mav_put_uint8_t(buf, 19, heading_mode);
    _mav_put_uint8_t(buf, 20, sampled_correction);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN);
#else
    mavlink_pb_cfg_flight_t packet;
    packet.height = height;
    packet.rate_hz = rate_hz;
    packet.peer_timeout_s = peer_timeout_s;
    packet.mission_id = mission_id;
    packet.curve_kind = curve_kind;
    packet.direction = direction;
    packet.n_agents = n_agents;
    packet.agent_index = agent_index;
    packet.harmonics = harmonics;
    packet.heading_mode = heading_mode;
    packet.sampled_correction = sampled_correction;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_FLIGHT;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_CRC);
}

/**
 * @brief Encode a pb_cfg_flight struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_flight C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_flight_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_cfg_flight_t* pb_cfg_flight)
{
    return mavlink_msg_pb_cfg_flight_pack(system_id, component_id, msg, pb_cfg_flight->height, pb_cfg_flight->rate_hz, pb_cfg_flight->peer_timeout_s, pb_cfg_flight->mission_id, pb_cfg_flight->curve_kind, pb_cfg_flight->direction, pb_cfg_flight->n_agents, pb_cfg_flight->agent_index, pb_cfg_flight->harmonics, pb_cfg_flight->heading_mode, pb_cfg_flight->sampled_correction);
}

/**
 * @brief Encode a pb_cfg_flight struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_flight C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_flight_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_cfg_flight_t* pb_cfg_flight)
{
    return mavlink_msg_pb_cfg_flight_pack_chan(system_id, component_id, chan, msg, pb_cfg_flight->height, pb_cfg_flight->rate_hz, pb_cfg_flight->peer_timeout_s, pb_cfg_flight->mission_id, pb_cfg_flight->curve_kind, pb_cfg_flight->direction, pb_cfg_flight->n_agents, pb_cfg_flight->agent_index, pb_cfg_flight->harmonics, pb_cfg_flight->heading_mode, pb_cfg_flight->sampled_correction);
}

/**
 * @brief Encode a pb_cfg_flight struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_flight C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_flight_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_cfg_flight_t* pb_cfg_flight)
{
    return mavlink_msg_pb_cfg_flight_pack_status(system_id, component_id, _status, msg,  pb_cfg_flight->height, pb_cfg_flight->rate_hz, pb_cfg_flight->peer_timeout_s, pb_cfg_flight->mission_id, pb_cfg_flight->curve_kind, pb_cfg_flight->direction, pb_cfg_flight->n_agents, pb_cfg_flight->agent_index, pb_cfg_flight->harmonics, pb_cfg_flight->heading_mode, pb_cfg_flight->sampled_correction);
}

/**
 * @brief Send a pb_cfg_flight message
 * @param chan MAVLink channel to send the message
 *
 * @param height [m] Flight height.
 * @param rate_hz [Hz] Control rate.
 * @param peer_timeout_s [s] Peers older than this leave the coupling sum.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param curve_kind  Curve kind.
 * @param direction  Travel direction (pbDirection_t): +1 CCW, -1 CW.
 * @param n_agents  Swarm size N, 1..64.
 * @param agent_index  This drone's index, 0..N-1.
 * @param harmonics  Coupling harmonics M, 0..32, or -1 for splay (floor(N/2)).
 * @param heading_mode  Heading realisation.
 * @param sampled_correction  1: evaluate the law half a period ahead; 0: plain.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_cfg_flight_send(mavlink_channel_t chan, float height, float rate_hz, float peer_timeout_s, uint16_t mission_id, uint8_t curve_kind, int8_t direction, uint8_t n_agents, uint8_t agent_index, int8_t harmonics, uint8_t heading_mode, uint8_t sampled_correction)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN];
    _mav_put_float(buf, 0, height);
    _mav_put_float(buf, 4, rate_hz);
    _mav_put_float(buf, 8, peer_timeout_s);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint8_t(buf, 14, curve_kind);
    _mav_put_int8_t(buf, 15, direction);
    _mav_put_uint8_t(buf, 16, n_agents);
    _mav_put_uint8_t(buf, 17, agent_index);
    _mav_put_int8_t(buf, 18, harmonics);
    _mav_put_uint8_t(buf, 19, heading_mode);
    _mav_put_uint8_t(buf, 20, sampled_correction);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_FLIGHT, buf, MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_CRC);
#else
    mavlink_pb_cfg_flight_t packet;
    packet.height = height;
    packet.rate_hz = rate_hz;
    packet.peer_timeout_s = peer_timeout_s;
    packet.mission_id = mission_id;
    packet.curve_kind = curve_kind;
    packet.direction = direction;
    packet.n_agents = n_agents;
    packet.agent_index = agent_index;
    packet.harmonics = harmonics;
    packet.heading_mode = heading_mode;
    packet.sampled_correction = sampled_correction;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_FLIGHT, (const char *)&packet, MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_CRC);
#endif
}

/**
 * @brief Send a pb_cfg_flight message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_cfg_flight_send_struct(mavlink_channel_t chan, const mavlink_pb_cfg_flight_t* pb_cfg_flight)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_cfg_flight_send(chan, pb_cfg_flight->height, pb_cfg_flight->rate_hz, pb_cfg_flight->peer_timeout_s, pb_cfg_flight->mission_id, pb_cfg_flight->curve_kind, pb_cfg_flight->direction, pb_cfg_flight->n_agents, pb_cfg_flight->agent_index, pb_cfg_flight->harmonics, pb_cfg_flight->heading_mode, pb_cfg_flight->sampled_correction);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_FLIGHT, (const char *)pb_cfg_flight, MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_cfg_flight_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  float height, float rate_hz, float peer_timeout_s, uint16_t mission_id, uint8_t curve_kind, int8_t direction, uint8_t n_agents, uint8_t agent_index, int8_t harmonics, uint8_t heading_mode, uint8_t sampled_correction)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_float(buf, 0, height);
    _mav_put_float(buf, 4, rate_hz);
    _mav_put_float(buf, 8, peer_timeout_s);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint8_t(buf, 14, curve_kind);
    _mav_put_int8_t(buf, 15, direction);
    _mav_put_uint8_t(buf, 16, n_agents);
    _mav_put_uint8_t(buf, 17, agent_index);
    _mav_put_int8_t(buf, 18, harmonics);
    _mav_put_uint8_t(buf, 19, heading_mode);
    _mav_put_uint8_t(buf, 20, sampled_correction);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_FLIGHT, buf, MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_CRC);
#else
    mavlink_pb_cfg_flight_t *packet = (mavlink_pb_cfg_flight_t *)msgbuf;
    packet->height = height;
    packet->rate_hz = rate_hz;
    packet->peer_timeout_s = peer_timeout_s;
    packet->mission_id = mission_id;
    packet->curve_kind = curve_kind;
    packet->direction = direction;
    packet->n_agents = n_agents;
    packet->agent_index = agent_index;
    packet->harmonics = harmonics;
    packet->heading_mode = heading_mode;
    packet->sampled_correction = sampled_correction;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_FLIGHT, (const char *)packet, MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN, MAVLINK_MSG_ID_PB_CFG_FLIGHT_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_CFG_FLIGHT UNPACKING


/**
 * @brief Get field height from pb_cfg_flight message
 *
 * @return [m] Flight height.
 */
static inline float mavlink_msg_pb_cfg_flight_get_height(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  0);
}

/**
 * @brief Get field rate_hz from pb_cfg_flight message
 *
 * @return [Hz] Control rate.
 */
static inline float mavlink_msg_pb_cfg_flight_get_rate_hz(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  4);
}

/**
 * @brief Get field peer_timeout_s from pb_cfg_flight message
 *
 * @return [s] Peers older than this leave the coupling sum.
 */
static inline float mavlink_msg_pb_cfg_flight_get_peer_timeout_s(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  8);
}

/**
 * @brief Get field mission_id from pb_cfg_flight message
 *
 * @return  Mission this part belongs to (nonzero).
 */
static inline uint16_t mavlink_msg_pb_cfg_flight_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  12);
}

/**
 * @brief Get field curve_kind from pb_cfg_flight message
 *
 * @return  Curve kind.
 */
static inline uint8_t mavlink_msg_pb_cfg_flight_get_curve_kind(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  14);
}

/**
 * @brief Get field direction from pb_cfg_flight message
 *
 * @return  Travel direction (pbDirection_t): +1 CCW, -1 CW.
 */
static inline int8_t mavlink_msg_pb_cfg_flight_get_direction(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int8_t(msg,  15);
}

/**
 * @brief Get field n_agents from pb_cfg_flight message
 *
 * @return  Swarm size N, 1..64.
 */
static inline uint8_t mavlink_msg_pb_cfg_flight_get_n_agents(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  16);
}

/**
 * @brief Get field agent_index from pb_cfg_flight message
 *
 * @return  This drone's index, 0..N-1.
 */
static inline uint8_t mavlink_msg_pb_cfg_flight_get_agent_index(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  17);
}

/**
 * @brief Get field harmonics from pb_cfg_flight message
 *
 * @return  Coupling harmonics M, 0..32, or -1 for splay (floor(N/2)).
 */
static inline int8_t mavlink_msg_pb_cfg_flight_get_harmonics(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int8_t(msg,  18);
}

/**
 * @brief Get field heading_mode from pb_cfg_flight message
 *
 * @return  Heading realisation.
 */
static inline uint8_t mavlink_msg_pb_cfg_flight_get_heading_mode(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  19);
}

/**
 * @brief Get field sampled_correction from pb_cfg_flight message
 *
 * @return  1: evaluate the law half a period ahead; 0: plain.
 */
static inline uint8_t mavlink_msg_pb_cfg_flight_get_sampled_correction(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  20);
}

/**
 * @brief Decode a pb_cfg_flight message into a struct
 *
 * @param msg The message to decode
 * @param pb_cfg_flight C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_cfg_flight_decode(const mavlink_message_t* msg, mavlink_pb_cfg_flight_t* pb_cfg_flight)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_cfg_flight->height = mavlink_msg_pb_cfg_flight_get_height(msg);
    pb_cfg_flight->rate_hz = mavlink_msg_pb_cfg_flight_get_rate_hz(msg);
    pb_cfg_flight->peer_timeout_s = mavlink_msg_pb_cfg_flight_get_peer_timeout_s(msg);
    pb_cfg_flight->mission_id = mavlink_msg_pb_cfg_flight_get_mission_id(msg);
    pb_cfg_flight->curve_kind = mavlink_msg_pb_cfg_flight_get_curve_kind(msg);
    pb_cfg_flight->direction = mavlink_msg_pb_cfg_flight_get_direction(msg);
    pb_cfg_flight->n_agents = mavlink_msg_pb_cfg_flight_get_n_agents(msg);
    pb_cfg_flight->agent_index = mavlink_msg_pb_cfg_flight_get_agent_index(msg);
    pb_cfg_flight->harmonics = mavlink_msg_pb_cfg_flight_get_harmonics(msg);
    pb_cfg_flight->heading_mode = mavlink_msg_pb_cfg_flight_get_heading_mode(msg);
    pb_cfg_flight->sampled_correction = mavlink_msg_pb_cfg_flight_get_sampled_correction(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN? msg->len : MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN;
        memset(pb_cfg_flight, 0, MAVLINK_MSG_ID_PB_CFG_FLIGHT_LEN);
    memcpy(pb_cfg_flight, _MAV_PAYLOAD(msg), len);
#endif
}
