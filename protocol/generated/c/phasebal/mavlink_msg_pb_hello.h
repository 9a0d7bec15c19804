#pragma once
// MESSAGE PB_HELLO PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_HELLO 0


typedef struct __mavlink_pb_hello_t {
 uint8_t protocol_version; /*<  Sender's PB_PROTOCOL_VERSION.*/
 uint8_t peer_version; /*<  Version last heard from the other side, 0 if none.*/
 uint8_t role; /*<  Sender's role.*/
 uint8_t result; /*<  OK or VERSION_MISMATCH (drone's answer); OK from the ground.*/
} mavlink_pb_hello_t;

#define MAVLINK_MSG_ID_PB_HELLO_LEN 4
#define MAVLINK_MSG_ID_PB_HELLO_MIN_LEN 4
#define MAVLINK_MSG_ID_0_LEN 4
#define MAVLINK_MSG_ID_0_MIN_LEN 4

#define MAVLINK_MSG_ID_PB_HELLO_CRC 14
#define MAVLINK_MSG_ID_0_CRC 14



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_HELLO { \
    0, \
    "PB_HELLO", \
    4, \
    {  { "protocol_version", NULL, MAVLINK_TYPE_UINT8_T, 0, 0, offsetof(mavlink_pb_hello_t, protocol_version) }, \
         { "peer_version", NULL, MAVLINK_TYPE_UINT8_T, 0, 1, offsetof(mavlink_pb_hello_t, peer_version) }, \
         { "role", NULL, MAVLINK_TYPE_UINT8_T, 0, 2, offsetof(mavlink_pb_hello_t, role) }, \
         { "result", NULL, MAVLINK_TYPE_UINT8_T, 0, 3, offsetof(mavlink_pb_hello_t, result) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_HELLO { \
    "PB_HELLO", \
    4, \
    {  { "protocol_version", NULL, MAVLINK_TYPE_UINT8_T, 0, 0, offsetof(mavlink_pb_hello_t, protocol_version) }, \
         { "peer_version", NULL, MAVLINK_TYPE_UINT8_T, 0, 1, offsetof(mavlink_pb_hello_t, peer_version) }, \
         { "role", NULL, MAVLINK_TYPE_UINT8_T, 0, 2, offsetof(mavlink_pb_hello_t, role) }, \
         { "result", NULL, MAVLINK_TYPE_UINT8_T, 0, 3, offsetof(mavlink_pb_hello_t, result) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_hello message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param protocol_version  Sender's PB_PROTOCOL_VERSION.
 * @param peer_version  Version last heard from the other side, 0 if none.
 * @param role  Sender's role.
 * @param result  OK or VERSION_MISMATCH (drone's answer); OK from the ground.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_hello_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint8_t protocol_version, uint8_t peer_version, uint8_t role, uint8_t result)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_HELLO_LEN];
    _mav_put_uint8_t(buf, 0, protocol_version);
    _mav_put_uint8_t(buf, 1, peer_version);
    _mav_put_uint8_t(buf, 2, role);
    _mav_put_uint8_t(buf, 3, result);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_HELLO_LEN);
#else
    mavlink_pb_hello_t packet;
    packet.protocol_version = protocol_version;
    packet.peer_version = peer_version;
    packet.role = role;
    packet.result = result;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_HELLO_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_HELLO;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_HELLO_MIN_LEN, MAVLINK_MSG_ID_PB_HELLO_LEN, MAVLINK_MSG_ID_PB_HELLO_CRC);
}

/**
 * @brief Pack a pb_hello message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param protocol_version  Sender's PB_PROTOCOL_VERSION.
 * @param peer_version  Version last heard from the other side, 0 if none.
 * @param role  Sender's role.
 * @param result  OK or VERSION_MISMATCH (drone's answer); OK from the ground.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_hello_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint8_t protocol_version, uint8_t peer_version, uint8_t role, uint8_t result)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_HELLO_LEN];
    _mav_put_uint8_t(buf, 0, protocol_version);
    _mav_put_uint8_t(buf, 1, peer_version);
    _mav_put_uint8_t(buf, 2, role);
    _mav_put_uint8_t(buf, 3, result);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_HELLO_LEN);
#else
    mavlink_pb_hello_t packet;
    packet.protocol_version = protocol_version;
    packet.peer_version = peer_version;
    packet.role = role;
    packet.result = result;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_HELLO_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_HELLO;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_HELLO_MIN_LEN, MAVLINK_MSG_ID_PB_HELLO_LEN, MAVLINK_MSG_ID_PB_HELLO_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_HELLO_MIN_LEN, MAVLINK_MSG_ID_PB_HELLO_LEN);
#endif
}

/**
 * @brief Pack a pb_hello message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param protocol_version  Sender's PB_PROTOCOL_VERSION.
 * @param peer_version  Version last heard from the other side, 0 if none.
 * @param role  Sender's role.
 * @param result  OK or VERSION_MISMATCH (drone's answer); OK from the ground.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_hello_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint8_t protocol_version,uint8_t peer_version,uint8_t role,uint8_t result)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_HELLO_LEN];
    _mav_put_uint8_t(buf, 0, protocol_version);
    _mav_put_uint8_t(buf, 1, peer_version);
    _mav_put_uint8_t(buf, 2, role);
    _mav_put_uint8_t(buf, 3, result);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_HELLO_LEN);
#else
    mavlink_pb_hello_t packet;
    packet.protocol_version = protocol_version;
    packet.peer_version = peer_version;
    packet.role = role;
    packet.result = result;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_HELLO_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_HELLO;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_HELLO_MIN_LEN, MAVLINK_MSG_ID_PB_HELLO_LEN, MAVLINK_MSG_ID_PB_HELLO_CRC);
}

/**
 * @brief Encode a pb_hello struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_hello C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_hello_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_hello_t* pb_hello)
{
    return mavlink_msg_pb_hello_pack(system_id, component_id, msg, pb_hello->protocol_version, pb_hello->peer_version, pb_hello->role, pb_hello->result);
}

/**
 * @brief Encode a pb_hello struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_hello C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_hello_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_hello_t* pb_hello)
{
    return mavlink_msg_pb_hello_pack_chan(system_id, component_id, chan, msg, pb_hello->protocol_version, pb_hello->peer_version, pb_hello->role, pb_hello->result);
}

/**
 * @brief Encode a pb_hello struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_hello C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_hello_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_hello_t* pb_hello)
{
    return mavlink_msg_pb_hello_pack_status(system_id, component_id, _status, msg,  pb_hello->protocol_version, pb_hello->peer_version, pb_hello->role, pb_hello->result);
}

/**
 * @brief Send a pb_hello message
 * @param chan MAVLink channel to send the message
 *
 * @param protocol_version  Sender's PB_PROTOCOL_VERSION.
 * @param peer_version  Version last heard from the other side, 0 if none.
 * @param role  Sender's role.
 * @param result  OK or VERSION_MISMATCH (drone's answer); OK from the ground.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_hello_send(mavlink_channel_t chan, uint8_t protocol_version, uint8_t peer_version, uint8_t role, uint8_t result)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_HELLO_LEN];
    _mav_put_uint8_t(buf, 0, protocol_version);
    _mav_put_uint8_t(buf, 1, peer_version);
    _mav_put_uint8_t(buf, 2, role);
    _mav_put_uint8_t(buf, 3, result);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_HELLO, buf, MAVLINK_MSG_ID_PB_HELLO_MIN_LEN, MAVLINK_MSG_ID_PB_HELLO_LEN, MAVLINK_MSG_ID_PB_HELLO_CRC);
#else
    mavlink_pb_hello_t packet;
    packet.protocol_version = protocol_version;
    packet.peer_version = peer_version;
    packet.role = role;
    packet.result = result;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_HELLO, (const char *)&packet, MAVLINK_MSG_ID_PB_HELLO_MIN_LEN, MAVLINK_MSG_ID_PB_HELLO_LEN, MAVLINK_MSG_ID_PB_HELLO_CRC);
#endif
}

/**
 * @brief Send a pb_hello message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_hello_send_struct(mavlink_channel_t chan, const mavlink_pb_hello_t* pb_hello)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_hello_send(chan, pb_hello->protocol_version, pb_hello->peer_version, pb_hello->role, pb_hello->result);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_HELLO, (const char *)pb_hello, MAVLINK_MSG_ID_PB_HELLO_MIN_LEN, MAVLINK_MSG_ID_PB_HELLO_LEN, MAVLINK_MSG_ID_PB_HELLO_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_HELLO_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_hello_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint8_t protocol_version, uint8_t peer_version, uint8_t role, uint8_t result)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint8_t(buf, 0, protocol_version);
    _mav_put_uint8_t(buf, 1, peer_version);
    _mav_put_uint8_t(buf, 2, role);
    _mav_put_uint8_t(buf, 3, result);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_HELLO, buf, MAVLINK_MSG_ID_PB_HELLO_MIN_LEN, MAVLINK_MSG_ID_PB_HELLO_LEN, MAVLINK_MSG_ID_PB_HELLO_CRC);
#else
    mavlink_pb_hello_t *packet = (mavlink_pb_hello_t *)msgbuf;
    packet->protocol_version = protocol_version;
    packet->peer_version = peer_version;
    packet->role = role;
    packet->result = result;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_HELLO, (const char *)packet, MAVLINK_MSG_ID_PB_HELLO_MIN_LEN, MAVLINK_MSG_ID_PB_HELLO_LEN, MAVLINK_MSG_ID_PB_HELLO_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_HELLO UNPACKING


/**
 * @brief Get field protocol_version from pb_hello message
 *
 * @return  Sender's PB_PROTOCOL_VERSION.
 */
static inline uint8_t mavlink_msg_pb_hello_get_protocol_version(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  0);
}

/**
 * @brief Get field peer_version from pb_hello message
 *
 * @return  Version last heard from the other side, 0 if none.
 */
static inline uint8_t mavlink_msg_pb_hello_get_peer_version(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  1);
}

/**
 * @brief Get field role from pb_hello message
 *
 * @return  Sender's role.
 */
static inline uint8_t mavlink_msg_pb_hello_get_role(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  2);
}

/**
 * @brief Get field result from pb_hello message
 *
 * @return  OK or VERSION_MISMATCH (drone's answer); OK from the ground.
 */
static inline uint8_t mavlink_msg_pb_hello_get_result(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  3);
}

/**
 * @brief Decode a pb_hello message into a struct
 *
 * @param msg The message to decode
 * @param pb_hello C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_hello_decode(const mavlink_message_t* msg, mavlink_pb_hello_t* pb_hello)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_hello->protocol_version = mavlink_msg_pb_hello_get_protocol_version(msg);
    pb_hello->peer_version = mavlink_msg_pb_hello_get_peer_version(msg);
    pb_hello->role = mavlink_msg_pb_hello_get_role(msg);
    pb_hello->result = mavlink_msg_pb_hello_get_result(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_HELLO_LEN? msg->len : MAVLINK_MSG_ID_PB_HELLO_LEN;
        memset(pb_hello, 0, MAVLINK_MSG_ID_PB_HELLO_LEN);
    memcpy(pb_hello, _MAV_PAYLOAD(msg), len);
#endif
}
