#pragma once
// MESSAGE PB_CONFIG_ACK PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_CONFIG_ACK 16


typedef struct __mavlink_pb_config_ack_t {
 uint32_t config_crc; /*<  CRC-32 the drone computed over the parts it holds.*/
 uint16_t mission_id; /*<  Mission committed.*/
 uint8_t result; /*<  OK, CONFIG_INCOMPLETE, CONFIG_CHECKSUM, WRONG_MISSION or CONFIG_INVALID.*/
 uint8_t detail; /*<  PB_LAW_STATUS or PB_APP_CHECK code for CONFIG_INVALID, bitmask of parts held for CONFIG_INCOMPLETE.*/
} mavlink_pb_config_ack_t;

#define MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN 8
#define MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN 8
#define MAVLINK_MSG_ID_16_LEN 8
#define MAVLINK_MSG_ID_16_MIN_LEN 8

#define MAVLINK_MSG_ID_PB_CONFIG_ACK_CRC 200
#define MAVLINK_MSG_ID_16_CRC 200



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_CONFIG_ACK { \
    16, \
    "PB_CONFIG_ACK", \
    4, \
    {  { "config_crc", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_pb_config_ack_t, config_crc) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_pb_config_ack_t, mission_id) }, \
         { "result", NULL, MAVLINK_TYPE_UINT8_T, 0, 6, offsetof(mavlink_pb_config_ack_t, result) }, \
         { "detail", NULL, MAVLINK_TYPE_UINT8_T, 0, 7, offsetof(mavlink_pb_config_ack_t, detail) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_CONFIG_ACK { \
    "PB_CONFIG_ACK", \
    4, \
    {  { "config_crc", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_pb_config_ack_t, config_crc) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_pb_config_ack_t, mission_id) }, \
         { "result", NULL, MAVLINK_TYPE_UINT8_T, 0, 6, offsetof(mavlink_pb_config_ack_t, result) }, \
         { "detail", NULL, MAVLINK_TYPE_UINT8_T, 0, 7, offsetof(mavlink_pb_config_ack_t, detail) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_config_ack message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param config_crc  CRC-32 the drone computed over the parts it holds.
 * @param mission_id  Mission committed.
 * @param result  OK, CONFIG_INCOMPLETE, CONFIG_CHECKSUM, WRONG_MISSION or CONFIG_INVALID.
 * @param detail  PB_LAW_STATUS or PB_APP_CHECK code for CONFIG_INVALID, bitmask of parts held for CONFIG_INCOMPLETE.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_config_ack_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint32_t config_crc, uint16_t mission_id, uint8_t result, uint8_t detail)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN];
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, result);
    _mav_put_uint8_t(buf, 7, detail);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN);
#else
    mavlink_pb_config_ack_t packet;
    packet.config_crc = config_crc;
    packet.mission_id = mission_id;
    packet.result = result;
    packet.detail = detail;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CONFIG_ACK;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_CRC);
}

/**
 * @brief Pack a pb_config_ack message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param config_crc  CRC-32 the drone computed over the parts it holds.
 * @param mission_id  Mission committed.
 * @param result  OK, CONFIG_INCOMPLETE, CONFIG_CHECKSUM, WRONG_MISSION or CONFIG_INVALID.
 * @param detail  PB_LAW_STATUS or PB_APP_CHECK code for CONFIG_INVALID, bitmask of parts held for CONFIG_INCOMPLETE.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_config_ack_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint32_t config_crc, uint16_t mission_id, uint8_t result, uint8_t detail)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN];
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, result);
    _mav_put_uint8_t(buf, 7, detail);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN);
#else
    mavlink_pb_config_ack_t packet;
    packet.config_crc = config_crc;
    packet.mission_id = mission_id;
    packet.result = result;
    packet.detail = detail;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CONFIG_ACK;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN);
#endif
}

/**
 * @brief Pack a pb_config_ack message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param config_crc  CRC-32 the drone computed over the parts it holds.
 * @param mission_id  Mission committed.
 * @param result  OK, CONFIG_INCOMPLETE, CONFIG_CHECKSUM, WRONG_MISSION or CONFIG_INVALID.
 * @param detail  PB_LAW_STATUS or PB_APP_CHECK code for CONFIG_INVALID, bitmask of parts held for CONFIG_INCOMPLETE.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_config_ack_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint32_t config_crc,uint16_t mission_id,uint8_t result,uint8_t detail)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN];
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, result);
    _mav_put_uint8_t(buf, 7, detail);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN);
#else
    mavlink_pb_config_ack_t packet;
    packet.config_crc = config_crc;
    packet.mission_id = mission_id;
    packet.result = result;
    packet.detail = detail;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CONFIG_ACK;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_CRC);
}

/**
 * @brief Encode a pb_config_ack struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_config_ack C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_config_ack_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_config_ack_t* pb_config_ack)
{
    return mavlink_msg_pb_config_ack_pack(system_id, component_id, msg, pb_config_ack->config_crc, pb_config_ack->mission_id, pb_config_ack->result, pb_config_ack->detail);
}

/**
 * @brief Encode a pb_config_ack struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_config_ack C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_config_ack_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_config_ack_t* pb_config_ack)
{
    return mavlink_msg_pb_config_ack_pack_chan(system_id, component_id, chan, msg, pb_config_ack->config_crc, pb_config_ack->mission_id, pb_config_ack->result, pb_config_ack->detail);
}

/**
 * @brief Encode a pb_config_ack struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_config_ack C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_config_ack_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_config_ack_t* pb_config_ack)
{
    return mavlink_msg_pb_config_ack_pack_status(system_id, component_id, _status, msg,  pb_config_ack->config_crc, pb_config_ack->mission_id, pb_config_ack->result, pb_config_ack->detail);
}

/**
 * @brief Send a pb_config_ack message
 * @param chan MAVLink channel to send the message
 *
 * @param config_crc  CRC-32 the drone computed over the parts it holds.
 * @param mission_id  Mission committed.
 * @param result  OK, CONFIG_INCOMPLETE, CONFIG_CHECKSUM, WRONG_MISSION or CONFIG_INVALID.
 * @param detail  PB_LAW_STATUS or PB_APP_CHECK code for CONFIG_INVALID, bitmask of parts held for CONFIG_INCOMPLETE.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_config_ack_send(mavlink_channel_t chan, uint32_t config_crc, uint16_t mission_id, uint8_t result, uint8_t detail)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN];
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, result);
    _mav_put_uint8_t(buf, 7, detail);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CONFIG_ACK, buf, MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_CRC);
#else
    mavlink_pb_config_ack_t packet;
    packet.config_crc = config_crc;
    packet.mission_id = mission_id;
    packet.result = result;
    packet.detail = detail;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CONFIG_ACK, (const char *)&packet, MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_CRC);
#endif
}

/**
 * @brief Send a pb_config_ack message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_config_ack_send_struct(mavlink_channel_t chan, const mavlink_pb_config_ack_t* pb_config_ack)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_config_ack_send(chan, pb_config_ack->config_crc, pb_config_ack->mission_id, pb_config_ack->result, pb_config_ack->detail);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CONFIG_ACK, (const char *)pb_config_ack, MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_config_ack_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint32_t config_crc, uint16_t mission_id, uint8_t result, uint8_t detail)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, result);
    _mav_put_uint8_t(buf, 7, detail);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CONFIG_ACK, buf, MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_CRC);
#else
    mavlink_pb_config_ack_t *packet = (mavlink_pb_config_ack_t *)msgbuf;
    packet->config_crc = config_crc;
    packet->mission_id = mission_id;
    packet->result = result;
    packet->detail = detail;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CONFIG_ACK, (const char *)packet, MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN, MAVLINK_MSG_ID_PB_CONFIG_ACK_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_CONFIG_ACK UNPACKING


/**
 * @brief Get field config_crc from pb_config_ack message
 *
 * @return  CRC-32 the drone computed over the parts it holds.
 */
static inline uint32_t mavlink_msg_pb_config_ack_get_config_crc(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  0);
}

/**
 * @brief Get field mission_id from pb_config_ack message
 *
 * @return  Mission committed.
 */
static inline uint16_t mavlink_msg_pb_config_ack_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  4);
}

/**
 * @brief Get field result from pb_config_ack message
 *
 * @return  OK, CONFIG_INCOMPLETE, CONFIG_CHECKSUM, WRONG_MISSION or CONFIG_INVALID.
 */
static inline uint8_t mavlink_msg_pb_config_ack_get_result(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  6);
}

/**
 * @brief Get field detail from pb_config_ack message
 *
 * @return  PB_LAW_STATUS or PB_APP_CHECK code for CONFIG_INVALID, bitmask of parts held for CONFIG_INCOMPLETE.
 */
static inline uint8_t mavlink_msg_pb_config_ack_get_detail(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  7);
}

/**
 * @brief Decode a pb_config_ack message into a struct
 *
 * @param msg The message to decode
 * @param pb_config_ack C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_config_ack_decode(const mavlink_message_t* msg, mavlink_pb_config_ack_t* pb_config_ack)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_config_ack->config_crc = mavlink_msg_pb_config_ack_get_config_crc(msg);
    pb_config_ack->mission_id = mavlink_msg_pb_config_ack_get_mission_id(msg);
    pb_config_ack->result = mavlink_msg_pb_config_ack_get_result(msg);
    pb_config_ack->detail = mavlink_msg_pb_config_ack_get_detail(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN? msg->len : MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN;
        memset(pb_config_ack, 0, MAVLINK_MSG_ID_PB_CONFIG_ACK_LEN);
    memcpy(pb_config_ack, _MAV_PAYLOAD(msg), len);
#endif
}
