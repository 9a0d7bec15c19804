#pragma once
// MESSAGE PB_STATUS PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_STATUS 4


typedef struct __mavlink_pb_status_t {
 float curve_phase; /*< [rad] Own curve phase, [0, 2 pi].*/
 float u; /*< [rad/s] Turn rate being applied, + = CCW.*/
 float e_norm; /*< [m] |e|, distance from the contact point.*/
 uint16_t mission_id; /*<  Accepted mission (0 if none).*/
 uint16_t battery_mv; /*< [mV] Battery voltage.*/
 uint8_t state; /*<  Mission state.*/
 uint8_t fresh_peers; /*<  Peers younger than the peer timeout, 0..N.*/
 uint8_t beacon_loss; /*< [%] Beacons lost over the last second, 0..100.*/
 uint8_t last_error; /*<  Last error code: PB_LAW_STATUS, PB_APP_CHECK, PB_FAILSAFE or PB_APP_NOTE; 0 if none.*/
 uint8_t flags; /*<  Condition bits.*/
 uint8_t position; /*<  Position source (since v4): bits 0-1 the verdict (0 OK, 1 HOLD, 2 LOST), bits 2-7 why it is not OK (position_source.h PB_POS_WHY_* shifted left by 2).*/
} mavlink_pb_status_t;

#define MAVLINK_MSG_ID_PB_STATUS_LEN 22
#define MAVLINK_MSG_ID_PB_STATUS_MIN_LEN 22
#define MAVLINK_MSG_ID_4_LEN 22
#define MAVLINK_MSG_ID_4_MIN_LEN 22

#define MAVLINK_MSG_ID_PB_STATUS_CRC 136
#define MAVLINK_MSG_ID_4_CRC 136



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_STATUS { \
    4, \
    "PB_STATUS", \
    11, \
    {  { "curve_phase", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_status_t, curve_phase) }, \
         { "u", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_status_t, u) }, \
         { "e_norm", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_status_t, e_norm) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_pb_status_t, mission_id) }, \
         { "battery_mv", NULL, MAVLINK_TYPE_UINT16_T, 0, 14, offsetof(mavlink_pb_status_t, battery_mv) }, \
         { "state", NULL, MAVLINK_TYPE_UINT8_T, 0, 16, offsetof(mavlink_pb_status_t, state) }, \
         { "fresh_peers", NULL, MAVLINK_TYPE_UINT8_T, 0, 17, offsetof(mavlink_pb_status_t, fresh_peers) }, \
         { "beacon_loss", NULL, MAVLINK_TYPE_UINT8_T, 0, 18, offsetof(mavlink_pb_status_t, beacon_loss) }, \
         { "last_error", NULL, MAVLINK_TYPE_UINT8_T, 0, 19, offsetof(mavlink_pb_status_t, last_error) }, \
         { "flags", NULL, MAVLINK_TYPE_UINT8_T, 0, 20, offsetof(mavlink_pb_status_t, flags) }, \
         { "position", NULL, MAVLINK_TYPE_UINT8_T, 0, 21, offsetof(mavlink_pb_status_t, position) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_STATUS { \
    "PB_STATUS", \
    11, \
    {  { "curve_phase", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_status_t, curve_phase) }, \
         { "u", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_status_t, u) }, \
         { "e_norm", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_status_t, e_norm) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_pb_status_t, mission_id) }, \
         { "battery_mv", NULL, MAVLINK_TYPE_UINT16_T, 0, 14, offsetof(mavlink_pb_status_t, battery_mv) }, \
         { "state", NULL, MAVLINK_TYPE_UINT8_T, 0, 16, offsetof(mavlink_pb_status_t, state) }, \
         { "fresh_peers", NULL, MAVLINK_TYPE_UINT8_T, 0, 17, offsetof(mavlink_pb_status_t, fresh_peers) }, \
         { "beacon_loss", NULL, MAVLINK_TYPE_UINT8_T, 0, 18, offsetof(mavlink_pb_status_t, beacon_loss) }, \
         { "last_error", NULL, MAVLINK_TYPE_UINT8_T, 0, 19, offsetof(mavlink_pb_status_t, last_error) }, \
         { "flags", NULL, MAVLINK_TYPE_UINT8_T, 0, 20, offsetof(mavlink_pb_status_t, flags) }, \
         { "position", NULL, MAVLINK_TYPE_UINT8_T, 0, 21, offsetof(mavlink_pb_status_t, position) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_status message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param curve_phase [rad] Own curve phase, [0, 2 pi].
 * @param u [rad/s] Turn rate being applied, + = CCW.
 * @param e_norm [m] |e|, distance from the contact point.
 * @param mission_id  Accepted mission (0 if none).
 * @param battery_mv [mV] Battery voltage.
 * @param state  Mission state.
 * @param fresh_peers  Peers younger than the peer timeout, 0..N.
 * @param beacon_loss [%] Beacons lost over the last second, 0..100.
 * @param last_error  Last error code: PB_LAW_STATUS, PB_APP_CHECK, PB_FAILSAFE or PB_APP_NOTE; 0 if none.
 * @param flags  Condition bits.
 * @param position  Position source (since v4): bits 0-1 the verdict (0 OK, 1 HOLD, 2 LOST), bits 2-7 why it is not OK (position_source.h PB_POS_WHY_* shifted left by 2).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_status_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               float curve_phase, float u, float e_norm, uint16_t mission_id, uint16_t battery_mv, uint8_t state, uint8_t fresh_peers, uint8_t beacon_loss, uint8_t last_error, uint8_t flags, uint8_t position)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_STATUS_LEN];
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_float(buf, 4, u);
    _mav_put_float(buf, 8, e_norm);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, battery_mv);
    _mav_put_uint8_t(buf, 16, state);
    _mav_put_uint8_t(buf, 17, fresh_peers);
    _mav_put_uint8_t(buf, 18, beacon_loss);
    _mav_put_uint8_t(buf, 19, last_error);
    _mav_put_uint8_t(buf, 20, flags);
    _mav_put_uint8_t(buf, 21, position);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_STATUS_LEN);
#else
    mavlink_pb_status_t packet;
    packet.curve_phase = curve_phase;
    packet.u = u;
    packet.e_norm = e_norm;
    packet.mission_id = mission_id;
    packet.battery_mv = battery_mv;
    packet.state = state;
    packet.fresh_peers = fresh_peers;
    packet.beacon_loss = beacon_loss;
    packet.last_error = last_error;
    packet.flags = flags;
    packet.position = position;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_STATUS_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_STATUS;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_STATUS_MIN_LEN, MAVLINK_MSG_ID_PB_STATUS_LEN, MAVLINK_MSG_ID_PB_STATUS_CRC);
}

/**
 * @brief Pack a pb_status message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param curve_phase [rad] Own curve phase, [0, 2 pi].
 * @param u [rad/s] Turn rate being applied, + = CCW.
 * @param e_norm [m] |e|, distance from the contact point.
 * @param mission_id  Accepted mission (0 if none).
 * @param battery_mv [mV] Battery voltage.
 * @param state  Mission state.
 * @param fresh_peers  Peers younger than the peer timeout, 0..N.
 * @param beacon_loss [%] Beacons lost over the last second, 0..100.
 * @param last_error  Last error code: PB_LAW_STATUS, PB_APP_CHECK, PB_FAILSAFE or PB_APP_NOTE; 0 if none.
 * @param flags  Condition bits.
 * @param position  Position source (since v4): bits 0-1 the verdict (0 OK, 1 HOLD, 2 LOST), bits 2-7 why it is not OK (position_source.h PB_POS_WHY_* shifted left by 2).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_status_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               float curve_phase, float u, float e_norm, uint16_t mission_id, uint16_t battery_mv, uint8_t state, uint8_t fresh_peers, uint8_t beacon_loss, uint8_t last_error, uint8_t flags, uint8_t position)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_STATUS_LEN];
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_float(buf, 4, u);
    _mav_put_float(buf, 8, e_norm);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, battery_mv);
    _mav_put_uint8_t(buf, 16, state);
    _mav_put_uint8_t(buf, 17, fresh_peers);
    _mav_put_uint8_t(buf, 18, beacon_loss);
    _mav_put_uint8_t(buf, 19, last_error);
    _mav_put_uint8_t(buf, 20, flags);
    _mav_put_uint8_t(buf, 21, position);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_STATUS_LEN);
#else
    mavlink_pb_status_t packet;
    packet.curve_phase = curve_phase;
    packet.u = u;
    packet.e_norm = e_norm;
    packet.mission_id = mission_id;
    packet.battery_mv = battery_mv;
    packet.state = state;
    packet.fresh_peers = fresh_peers;
    packet.beacon_loss = beacon_loss;
    packet.last_error = last_error;
    packet.flags = flags;
    packet.position = position;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_STATUS_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_STATUS;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_STATUS_MIN_LEN, MAVLINK_MSG_ID_PB_STATUS_LEN, MAVLINK_MSG_ID_PB_STATUS_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_STATUS_MIN_LEN, MAVLINK_MSG_ID_PB_STATUS_LEN);
#endif
}

/**
 * @brief Pack a pb_status message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param curve_phase [rad] Own curve phase, [0, 2 pi].
 * @param u [rad/s] Turn rate being applied, + = CCW.
 * @param e_norm [m] |e|, distance from the contact point.
 * @param mission_id  Accepted mission (0 if none).
 * @param battery_mv [mV] Battery voltage.
 * @param state  Mission state.
 * @param fresh_peers  Peers younger than the peer timeout, 0..N.
 * @param beacon_loss [%] Beacons lost over the last second, 0..100.
 * @param last_error  Last error code: PB_LAW_STATUS, PB_APP_CHECK, PB_FAILSAFE or PB_APP_NOTE; 0 if none.
 * @param flags  Condition bits.
 * @param position  Position source (since v4): bits 0-1 the verdict (0 OK, 1 HOLD, 2 LOST), bits 2-7 why it is not OK (position_source.h PB_POS_WHY_* shifted left by 2).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_status_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   float curve_phase,float u,float e_norm,uint16_t mission_id,uint16_t battery_mv,uint8_t state,uint8_t fresh_peers,uint8_t beacon_loss,uint8_t last_error,uint8_t flags,uint8_t position)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_STATUS_LEN];
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_float(buf, 4, u);
    _mav_put_float(buf, 8, e_norm);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, battery_mv);
    _mav_put_uint8_t(buf, 16, state);
    _mav_put_uint8_t(buf, 17, fresh_peers);
    _mav_put_uint8_t(buf, 18, beacon_loss);
    _mav_put_uint8_t(buf, 19, last_error);
    _mav_put_uint8_t(buf, 20, flags);
    _mav_put_uint8_t(buf, 21, position);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_STATUS_LEN);
#else
    mavlink_pb_status_t packet;
    packet.curve_phase = curve_phase;
    packet.u = u;
    packet.e_norm = e_norm;
    packet.mission_id = mission_id;
    packet.battery_mv = battery_mv;
    packet.state = state;
    packet.fresh_peers = fresh_peers;
    packet.beacon_loss = beacon_loss;
    packet.last_error = last_error;
    packet.flags = flags;
    packet.position = position;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_STATUS_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_STATUS;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_STATUS_MIN_LEN, MAVLINK_MSG_ID_PB_STATUS_LEN, MAVLINK_MSG_ID_PB_STATUS_CRC);
}

/**
 * @brief Encode a pb_status struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_status C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_status_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_status_t* pb_status)
{
    return mavlink_msg_pb_status_pack(system_id, component_id, msg, pb_status->curve_phase, pb_status->u, pb_status->e_norm, pb_status->mission_id, pb_status->battery_mv, pb_status->state, pb_status->fresh_peers, pb_status->beacon_loss, pb_status->last_error, pb_status->flags, pb_status->position);
}

/**
 * @brief Encode a pb_status struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_status C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_status_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_status_t* pb_status)
{
    return mavlink_msg_pb_status_pack_chan(system_id, component_id, chan, msg, pb_status->curve_phase, pb_status->u, pb_status->e_norm, pb_status->mission_id, pb_status->battery_mv, pb_status->state, pb_status->fresh_peers, pb_status->beacon_loss, pb_status->last_error, pb_status->flags, pb_status->position);
}

/**
 * @brief Encode a pb_status struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_status C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_status_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_status_t* pb_status)
{
    return mavlink_msg_pb_status_pack_status(system_id, component_id, _status, msg,  pb_status->curve_phase, pb_status->u, pb_status->e_norm, pb_status->mission_id, pb_status->battery_mv, pb_status->state, pb_status->fresh_peers, pb_status->beacon_loss, pb_status->last_error, pb_status->flags, pb_status->position);
}

/**
 * @brief Send a pb_status message
 * @param chan MAVLink channel to send the message
 *
 * @param curve_phase [rad] Own curve phase, [0, 2 pi].
 * @param u [rad/s] Turn rate being applied, + = CCW.
 * @param e_norm [m] |e|, distance from the contact point.
 * @param mission_id  Accepted mission (0 if none).
 * @param battery_mv [mV] Battery voltage.
 * @param state  Mission state.
 * @param fresh_peers  Peers younger than the peer timeout, 0..N.
 * @param beacon_loss [%] Beacons lost over the last second, 0..100.
 * @param last_error  Last error code: PB_LAW_STATUS, PB_APP_CHECK, PB_FAILSAFE or PB_APP_NOTE; 0 if none.
 * @param flags  Condition bits.
 * @param position  Position source (since v4): bits 0-1 the verdict (0 OK, 1 HOLD, 2 LOST), bits 2-7 why it is not OK (position_source.h PB_POS_WHY_* shifted left by 2).
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_status_send(mavlink_channel_t chan, float curve_phase, float u, float e_norm, uint16_t mission_id, uint16_t battery_mv, uint8_t state, uint8_t fresh_peers, uint8_t beacon_loss, uint8_t last_error, uint8_t flags, uint8_t position)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_STATUS_LEN];
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_float(buf, 4, u);
    _mav_put_float(buf, 8, e_norm);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, battery_mv);
    _mav_put_uint8_t(buf, 16, state);
    _mav_put_uint8_t(buf, 17, fresh_peers);
    _mav_put_uint8_t(buf, 18, beacon_loss);
    _mav_put_uint8_t(buf, 19, last_error);
    _mav_put_uint8_t(buf, 20, flags);
    _mav_put_uint8_t(buf, 21, position);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_STATUS, buf, MAVLINK_MSG_ID_PB_STATUS_MIN_LEN, MAVLINK_MSG_ID_PB_STATUS_LEN, MAVLINK_MSG_ID_PB_STATUS_CRC);
#else
    mavlink_pb_status_t packet;
    packet.curve_phase = curve_phase;
    packet.u = u;
    packet.e_norm = e_norm;
    packet.mission_id = mission_id;
    packet.battery_mv = battery_mv;
    packet.state = state;
    packet.fresh_peers = fresh_peers;
    packet.beacon_loss = beacon_loss;
    packet.last_error = last_error;
    packet.flags = flags;
    packet.position = position;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_STATUS, (const char *)&packet, MAVLINK_MSG_ID_PB_STATUS_MIN_LEN, MAVLINK_MSG_ID_PB_STATUS_LEN, MAVLINK_MSG_ID_PB_STATUS_CRC);
#endif
}

/**
 * @brief Send a pb_status message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_status_send_struct(mavlink_channel_t chan, const mavlink_pb_status_t* pb_status)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_status_send(chan, pb_status->curve_phase, pb_status->u, pb_status->e_norm, pb_status->mission_id, pb_status->battery_mv, pb_status->state, pb_status->fresh_peers, pb_status->beacon_loss, pb_status->last_error, pb_status->flags, pb_status->position);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_STATUS, (const char *)pb_status, MAVLINK_MSG_ID_PB_STATUS_MIN_LEN, MAVLINK_MSG_ID_PB_STATUS_LEN, MAVLINK_MSG_ID_PB_STATUS_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_STATUS_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_status_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  float curve_phase, float u, float e_norm, uint16_t mission_id, uint16_t battery_mv, uint8_t state, uint8_t fresh_peers, uint8_t beacon_loss, uint8_t last_error, uint8_t flags, uint8_t position)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_float(buf, 4, u);
    _mav_put_float(buf, 8, e_norm);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, battery_mv);
    _mav_put_uint8_t(buf, 16, state);
    _mav_put_uint8_t(buf, 17, fresh_peers);
    _mav_put_uint8_t(buf, 18, beacon_loss);
    _mav_put_uint8_t(buf, 19, last_error);
    _mav_put_uint8_t(buf, 20, flags);
    _mav_put_uint8_t(buf, 21, position);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_STATUS, buf, MAVLINK_MSG_ID_PB_STATUS_MIN_LEN, MAVLINK_MSG_ID_PB_STATUS_LEN, MAVLINK_MSG_ID_PB_STATUS_CRC);
#else
    mavlink_pb_status_t *packet = (mavlink_pb_status_t *)msgbuf;
    packet->curve_phase = curve_phase;
    packet->u = u;
    packet->e_norm = e_norm;
    packet->mission_id = mission_id;
    packet->battery_mv = battery_mv;
    packet->state = state;
    packet->fresh_peers = fresh_peers;
    packet->beacon_loss = beacon_loss;
    packet->last_error = last_error;
    packet->flags = flags;
    packet->position = position;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_STATUS, (const char *)packet, MAVLINK_MSG_ID_PB_STATUS_MIN_LEN, MAVLINK_MSG_ID_PB_STATUS_LEN, MAVLINK_MSG_ID_PB_STATUS_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_STATUS UNPACKING


/**
 * @brief Get field curve_phase from pb_status message
 *
 * @return [rad] Own curve phase, [0, 2 pi].
 */
static inline float mavlink_msg_pb_status_get_curve_phase(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  0);
}

/**
 * @brief Get field u from pb_status message
 *
 * @return [rad/s] Turn rate being applied, + = CCW.
 */
static inline float mavlink_msg_pb_status_get_u(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  4);
}

/**
 * @brief Get field e_norm from pb_status message
 *
 * @return [m] |e|, distance from the contact point.
 */
static inline float mavlink_msg_pb_status_get_e_norm(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  8);
}

/**
 * @brief Get field mission_id from pb_status message
 *
 * @return  Accepted mission (0 if none).
 */
static inline uint16_t mavlink_msg_pb_status_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  12);
}

/**
 * @brief Get field battery_mv from pb_status message
 *
 * @return [mV] Battery voltage.
 */
static inline uint16_t mavlink_msg_pb_status_get_battery_mv(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  14);
}

/**
 * @brief Get field state from pb_status message
 *
 * @return  Mission state.
 */
static inline uint8_t mavlink_msg_pb_status_get_state(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  16);
}

/**
 * @brief Get field fresh_peers from pb_status message
 *
 * @return  Peers younger than the peer timeout, 0..N.
 */
static inline uint8_t mavlink_msg_pb_status_get_fresh_peers(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  17);
}

/**
 * @brief Get field beacon_loss from pb_status message
 *
 * @return [%] Beacons lost over the last second, 0..100.
 */
static inline uint8_t mavlink_msg_pb_status_get_beacon_loss(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  18);
}

/**
 * @brief Get field last_error from pb_status message
 *
 * @return  Last error code: PB_LAW_STATUS, PB_APP_CHECK, PB_FAILSAFE or PB_APP_NOTE; 0 if none.
 */
static inline uint8_t mavlink_msg_pb_status_get_last_error(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  19);
}

/**
 * @brief Get field flags from pb_status message
 *
 * @return  Condition bits.
 */
static inline uint8_t mavlink_msg_pb_status_get_flags(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  20);
}

/**
 * @brief Get field position from pb_status message
 *
 * @return  Position source (since v4): bits 0-1 the verdict (0 OK, 1 HOLD, 2 LOST), bits 2-7 why it is not OK (position_source.h PB_POS_WHY_* shifted left by 2).
 */
static inline uint8_t mavlink_msg_pb_status_get_position(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  21);
}

/**
 * @brief Decode a pb_status message into a struct
 *
 * @param msg The message to decode
 * @param pb_status C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_status_decode(const mavlink_message_t* msg, mavlink_pb_status_t* pb_status)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_status->curve_phase = mavlink_msg_pb_status_get_curve_phase(msg);
    pb_status->u = mavlink_msg_pb_status_get_u(msg);
    pb_status->e_norm = mavlink_msg_pb_status_get_e_norm(msg);
    pb_status->mission_id = mavlink_msg_pb_status_get_mission_id(msg);
    pb_status->battery_mv = mavlink_msg_pb_status_get_battery_mv(msg);
    pb_status->state = mavlink_msg_pb_status_get_state(msg);
    pb_status->fresh_peers = mavlink_msg_pb_status_get_fresh_peers(msg);
    pb_status->beacon_loss = mavlink_msg_pb_status_get_beacon_loss(msg);
    pb_status->last_error = mavlink_msg_pb_status_get_last_error(msg);
    pb_status->flags = mavlink_msg_pb_status_get_flags(msg);
    pb_status->position = mavlink_msg_pb_status_get_position(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_STATUS_LEN? msg->len : MAVLINK_MSG_ID_PB_STATUS_LEN;
        memset(pb_status, 0, MAVLINK_MSG_ID_PB_STATUS_LEN);
    memcpy(pb_status, _MAV_PAYLOAD(msg), len);
#endif
}
