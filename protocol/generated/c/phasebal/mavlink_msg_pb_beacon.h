#pragma once
// MESSAGE PB_BEACON PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_BEACON 1


typedef struct __mavlink_pb_beacon_t {
 float curve_phase; /*< [rad] Sender's curve phase at its measured pose, [0, 2 pi].*/
 uint16_t mission_id; /*<  Mission the sender flies; beacons of other missions are ignored.*/
 uint8_t sender; /*<  Sender's agent index, 0..N-1; equals the header's system id - 1.*/
 uint8_t state; /*<  Sender's mission state.*/
 uint8_t flags; /*<  Sender's condition bits.*/
} mavlink_pb_beacon_t;

#define MAVLINK_MSG_ID_PB_BEACON_LEN 9
#define MAVLINK_MSG_ID_PB_BEACON_MIN_LEN 9
#define MAVLINK_MSG_ID_1_LEN 9
#define MAVLINK_MSG_ID_1_MIN_LEN 9

#define MAVLINK_MSG_ID_PB_BEACON_CRC 96
#define MAVLINK_MSG_ID_1_CRC 96



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_BEACON { \
    1, \
    "PB_BEACON", \
    5, \
    {  { "curve_phase", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_beacon_t, curve_phase) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_pb_beacon_t, mission_id) }, \
         { "sender", NULL, MAVLINK_TYPE_UINT8_T, 0, 6, offsetof(mavlink_pb_beacon_t, sender) }, \
         { "state", NULL, MAVLINK_TYPE_UINT8_T, 0, 7, offsetof(mavlink_pb_beacon_t, state) }, \
         { "flags", NULL, MAVLINK_TYPE_UINT8_T, 0, 8, offsetof(mavlink_pb_beacon_t, flags) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_BEACON { \
    "PB_BEACON", \
    5, \
    {  { "curve_phase", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_beacon_t, curve_phase) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_pb_beacon_t, mission_id) }, \
         { "sender", NULL, MAVLINK_TYPE_UINT8_T, 0, 6, offsetof(mavlink_pb_beacon_t, sender) }, \
         { "state", NULL, MAVLINK_TYPE_UINT8_T, 0, 7, offsetof(mavlink_pb_beacon_t, state) }, \
         { "flags", NULL, MAVLINK_TYPE_UINT8_T, 0, 8, offsetof(mavlink_pb_beacon_t, flags) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_beacon message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param curve_phase [rad] Sender's curve phase at its measured pose, [0, 2 pi].
 * @param mission_id  Mission the sender flies; beacons of other missions are ignored.
 * @param sender  Sender's agent index, 0..N-1; equals the header's system id - 1.
 * @param state  Sender's mission state.
 * @param flags  Sender's condition bits.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_beacon_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               float curve_phase, uint16_t mission_id, uint8_t sender, uint8_t state, uint8_t flags)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_BEACON_LEN];
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, sender);
    _mav_put_uint8_t(buf, 7, state);
    _mav_put_uint8_t(buf, 8, flags);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_BEACON_LEN);
#else
    mavlink_pb_beacon_t packet;
    packet.curve_phase = curve_phase;
    packet.mission_id = mission_id;
    packet.sender = sender;
    packet.state = state;
    packet.flags = flags;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_BEACON_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_BEACON;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_BEACON_MIN_LEN, MAVLINK_MSG_ID_PB_BEACON_LEN, MAVLINK_MSG_ID_PB_BEACON_CRC);
}

/**
 * @brief Pack a pb_beacon message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param curve_phase [rad] Sender's curve phase at its measured pose, [0, 2 pi].
 * @param mission_id  Mission the sender flies; beacons of other missions are ignored.
 * @param sender  Sender's agent index, 0..N-1; equals the header's system id - 1.
 * @param state  Sender's mission state.
 * @param flags  Sender's condition bits.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_beacon_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               float curve_phase, uint16_t mission_id, uint8_t sender, uint8_t state, uint8_t flags)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_BEACON_LEN];
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, sender);
    _mav_put_uint8_t(buf, 7, state);
    _mav_put_uint8_t(buf, 8, flags);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_BEACON_LEN);
#else
    mavlink_pb_beacon_t packet;
    packet.curve_phase = curve_phase;
    packet.mission_id = mission_id;
    packet.sender = sender;
    packet.state = state;
    packet.flags = flags;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_BEACON_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_BEACON;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_BEACON_MIN_LEN, MAVLINK_MSG_ID_PB_BEACON_LEN, MAVLINK_MSG_ID_PB_BEACON_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_BEACON_MIN_LEN, MAVLINK_MSG_ID_PB_BEACON_LEN);
#endif
}

/**
 * @brief Pack a pb_beacon message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param curve_phase [rad] Sender's curve phase at its measured pose, [0, 2 pi].
 * @param mission_id  Mission the sender flies; beacons of other missions are ignored.
 * @param sender  Sender's agent index, 0..N-1; equals the header's system id - 1.
 * @param state  Sender's mission state.
 * @param flags  Sender's condition bits.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_beacon_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   float curve_phase,uint16_t mission_id,uint8_t sender,uint8_t state,uint8_t flags)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_BEACON_LEN];
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, sender);
    _mav_put_uint8_t(buf, 7, state);
    _mav_put_uint8_t(buf, 8, flags);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_BEACON_LEN);
#else
    mavlink_pb_beacon_t packet;
    packet.curve_phase = curve_phase;
    packet.mission_id = mission_id;
    packet.sender = sender;
    packet.state = state;
    packet.flags = flags;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_BEACON_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_BEACON;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_BEACON_MIN_LEN, MAVLINK_MSG_ID_PB_BEACON_LEN, MAVLINK_MSG_ID_PB_BEACON_CRC);
}

/**
 * @brief Encode a pb_beacon struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_beacon C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_beacon_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_beacon_t* pb_beacon)
{
    return mavlink_msg_pb_beacon_pack(system_id, component_id, msg, pb_beacon->curve_phase, pb_beacon->mission_id, pb_beacon->sender, pb_beacon->state, pb_beacon->flags);
}

/**
 * @brief Encode a pb_beacon struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_beacon C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_beacon_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_beacon_t* pb_beacon)
{
    return mavlink_msg_pb_beacon_pack_chan(system_id, component_id, chan, msg, pb_beacon->curve_phase, pb_beacon->mission_id, pb_beacon->sender, pb_beacon->state, pb_beacon->flags);
}

/**
 * @brief Encode a pb_beacon struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_beacon C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_beacon_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_beacon_t* pb_beacon)
{
    return mavlink_msg_pb_beacon_pack_status(system_id, component_id, _status, msg,  pb_beacon->curve_phase, pb_beacon->mission_id, pb_beacon->sender, pb_beacon->state, pb_beacon->flags);
}

/**
 * @brief Send a pb_beacon message
 * @param chan MAVLink channel to send the message
 *
 * @param curve_phase [rad] Sender's curve phase at its measured pose, [0, 2 pi].
 * @param mission_id  Mission the sender flies; beacons of other missions are ignored.
 * @param sender  Sender's agent index, 0..N-1; equals the header's system id - 1.
 * @param state  Sender's mission state.
 * @param flags  Sender's condition bits.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_beacon_send(mavlink_channel_t chan, float curve_phase, uint16_t mission_id, uint8_t sender, uint8_t state, uint8_t flags)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_BEACON_LEN];
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, sender);
    _mav_put_uint8_t(buf, 7, state);
    _mav_put_uint8_t(buf, 8, flags);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_BEACON, buf, MAVLINK_MSG_ID_PB_BEACON_MIN_LEN, MAVLINK_MSG_ID_PB_BEACON_LEN, MAVLINK_MSG_ID_PB_BEACON_CRC);
#else
    mavlink_pb_beacon_t packet;
    packet.curve_phase = curve_phase;
    packet.mission_id = mission_id;
    packet.sender = sender;
    packet.state = state;
    packet.flags = flags;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_BEACON, (const char *)&packet, MAVLINK_MSG_ID_PB_BEACON_MIN_LEN, MAVLINK_MSG_ID_PB_BEACON_LEN, MAVLINK_MSG_ID_PB_BEACON_CRC);
#endif
}

/**
 * @brief Send a pb_beacon message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_beacon_send_struct(mavlink_channel_t chan, const mavlink_pb_beacon_t* pb_beacon)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_beacon_send(chan, pb_beacon->curve_phase, pb_beacon->mission_id, pb_beacon->sender, pb_beacon->state, pb_beacon->flags);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_BEACON, (const char *)pb_beacon, MAVLINK_MSG_ID_PB_BEACON_MIN_LEN, MAVLINK_MSG_ID_PB_BEACON_LEN, MAVLINK_MSG_ID_PB_BEACON_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_BEACON_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_beacon_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  float curve_phase, uint16_t mission_id, uint8_t sender, uint8_t state, uint8_t flags)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_float(buf, 0, curve_phase);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, sender);
    _mav_put_uint8_t(buf, 7, state);
    _mav_put_uint8_t(buf, 8, flags);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_BEACON, buf, MAVLINK_MSG_ID_PB_BEACON_MIN_LEN, MAVLINK_MSG_ID_PB_BEACON_LEN, MAVLINK_MSG_ID_PB_BEACON_CRC);
#else
    mavlink_pb_beacon_t *packet = (mavlink_pb_beacon_t *)msgbuf;
    packet->curve_phase = curve_phase;
    packet->mission_id = mission_id;
    packet->sender = sender;
    packet->state = state;
    packet->flags = flags;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_BEACON, (const char *)packet, MAVLINK_MSG_ID_PB_BEACON_MIN_LEN, MAVLINK_MSG_ID_PB_BEACON_LEN, MAVLINK_MSG_ID_PB_BEACON_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_BEACON UNPACKING


/**
 * @brief Get field curve_phase from pb_beacon message
 *
 * @return [rad] Sender's curve phase at its measured pose, [0, 2 pi].
 */
static inline float mavlink_msg_pb_beacon_get_curve_phase(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  0);
}

/**
 * @brief Get field mission_id from pb_beacon message
 *
 * @return  Mission the sender flies; beacons of other missions are ignored.
 */
static inline uint16_t mavlink_msg_pb_beacon_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  4);
}

/**
 * @brief Get field sender from pb_beacon message
 *
 * @return  Sender's agent index, 0..N-1; equals the header's system id - 1.
 */
static inline uint8_t mavlink_msg_pb_beacon_get_sender(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  6);
}

/**
 * @brief Get field state from pb_beacon message
 *
 * @return  Sender's mission state.
 */
static inline uint8_t mavlink_msg_pb_beacon_get_state(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  7);
}

/**
 * @brief Get field flags from pb_beacon message
 *
 * @return  Sender's condition bits.
 */
static inline uint8_t mavlink_msg_pb_beacon_get_flags(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  8);
}

/**
 * @brief Decode a pb_beacon message into a struct
 *
 * @param msg The message to decode
 * @param pb_beacon C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_beacon_decode(const mavlink_message_t* msg, mavlink_pb_beacon_t* pb_beacon)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_beacon->curve_phase = mavlink_msg_pb_beacon_get_curve_phase(msg);
    pb_beacon->mission_id = mavlink_msg_pb_beacon_get_mission_id(msg);
    pb_beacon->sender = mavlink_msg_pb_beacon_get_sender(msg);
    pb_beacon->state = mavlink_msg_pb_beacon_get_state(msg);
    pb_beacon->flags = mavlink_msg_pb_beacon_get_flags(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_BEACON_LEN? msg->len : MAVLINK_MSG_ID_PB_BEACON_LEN;
        memset(pb_beacon, 0, MAVLINK_MSG_ID_PB_BEACON_LEN);
    memcpy(pb_beacon, _MAV_PAYLOAD(msg), len);
#endif
}
