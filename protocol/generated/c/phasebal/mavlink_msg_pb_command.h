#pragma once
// MESSAGE PB_COMMAND PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_COMMAND 2


typedef struct __mavlink_pb_command_t {
 uint16_t mission_id; /*<  Mission the command is for.*/
 uint8_t command; /*<  What to do.*/
 uint8_t protocol_version; /*<  Ground's PB_PROTOCOL_VERSION.*/
} mavlink_pb_command_t;

#define MAVLINK_MSG_ID_PB_COMMAND_LEN 4
#define MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN 4
#define MAVLINK_MSG_ID_2_LEN 4
#define MAVLINK_MSG_ID_2_MIN_LEN 4

#define MAVLINK_MSG_ID_PB_COMMAND_CRC 180
#define MAVLINK_MSG_ID_2_CRC 180



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_COMMAND { \
    2, \
    "PB_COMMAND", \
    3, \
    {  { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 0, offsetof(mavlink_pb_command_t, mission_id) }, \
         { "command", NULL, MAVLINK_TYPE_UINT8_T, 0, 2, offsetof(mavlink_pb_command_t, command) }, \
         { "protocol_version", NULL, MAVLINK_TYPE_UINT8_T, 0, 3, offsetof(mavlink_pb_command_t, protocol_version) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_COMMAND { \
    "PB_COMMAND", \
    3, \
    {  { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 0, offsetof(mavlink_pb_command_t, mission_id) }, \
         { "command", NULL, MAVLINK_TYPE_UINT8_T, 0, 2, offsetof(mavlink_pb_command_t, command) }, \
         { "protocol_version", NULL, MAVLINK_TYPE_UINT8_T, 0, 3, offsetof(mavlink_pb_command_t, protocol_version) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_command message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param mission_id  Mission the command is for.
 * @param command  What to do.
 * @param protocol_version  Ground's PB_PROTOCOL_VERSION.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_command_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint16_t mission_id, uint8_t command, uint8_t protocol_version)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_COMMAND_LEN];
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, protocol_version);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_COMMAND_LEN);
#else
    mavlink_pb_command_t packet;
    packet.mission_id = mission_id;
    packet.command = command;
    packet.protocol_version = protocol_version;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_COMMAND_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_COMMAND;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_LEN, MAVLINK_MSG_ID_PB_COMMAND_CRC);
}

/**
 * @brief Pack a pb_command message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param mission_id  Mission the command is for.
 * @param command  What to do.
 * @param protocol_version  Ground's PB_PROTOCOL_VERSION.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_command_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint16_t mission_id, uint8_t command, uint8_t protocol_version)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_COMMAND_LEN];
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, protocol_version);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_COMMAND_LEN);
#else
    mavlink_pb_command_t packet;
    packet.mission_id = mission_id;
    packet.command = command;
    packet.protocol_version = protocol_version;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_COMMAND_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_COMMAND;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_LEN, MAVLINK_MSG_ID_PB_COMMAND_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_LEN);
#endif
}

/**
 * @brief Pack a pb_command message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param mission_id  Mission the command is for.
 * @param command  What to do.
 * @param protocol_version  Ground's PB_PROTOCOL_VERSION.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_command_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint16_t mission_id,uint8_t command,uint8_t protocol_version)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_COMMAND_LEN];
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, protocol_version);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_COMMAND_LEN);
#else
    mavlink_pb_command_t packet;
    packet.mission_id = mission_id;
    packet.command = command;
    packet.protocol_version = protocol_version;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_COMMAND_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_COMMAND;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_LEN, MAVLINK_MSG_ID_PB_COMMAND_CRC);
}

/**
 * @brief Encode a pb_command struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_command C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_command_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_command_t* pb_command)
{
    return mavlink_msg_pb_command_pack(system_id, component_id, msg, pb_command->mission_id, pb_command->command, pb_command->protocol_version);
}

/**
 * @brief Encode a pb_command struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_command C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_command_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_command_t* pb_command)
{
    return mavlink_msg_pb_command_pack_chan(system_id, component_id, chan, msg, pb_command->mission_id, pb_command->command, pb_command->protocol_version);
}

/**
 * @brief Encode a pb_command struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_command C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_command_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_command_t* pb_command)
{
    return mavlink_msg_pb_command_pack_status(system_id, component_id, _status, msg,  pb_command->mission_id, pb_command->command, pb_command->protocol_version);
}

/**
 * @brief Send a pb_command message
 * @param chan MAVLink channel to send the message
 *
 * @param mission_id  Mission the command is for.
 * @param command  What to do.
 * @param protocol_version  Ground's PB_PROTOCOL_VERSION.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_command_send(mavlink_channel_t chan, uint16_t mission_id, uint8_t command, uint8_t protocol_version)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_COMMAND_LEN];
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, protocol_version);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND, buf, MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_LEN, MAVLINK_MSG_ID_PB_COMMAND_CRC);
#else
    mavlink_pb_command_t packet;
    packet.mission_id = mission_id;
    packet.command = command;
    packet.protocol_version = protocol_version;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND, (const char *)&packet, MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_LEN, MAVLINK_MSG_ID_PB_COMMAND_CRC);
#endif
}

/**
 * @brief Send a pb_command message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_command_send_struct(mavlink_channel_t chan, const mavlink_pb_command_t* pb_command)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_command_send(chan, pb_command->mission_id, pb_command->command, pb_command->protocol_version);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND, (const char *)pb_command, MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_LEN, MAVLINK_MSG_ID_PB_COMMAND_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_COMMAND_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_command_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint16_t mission_id, uint8_t command, uint8_t protocol_version)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, protocol_version);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND, buf, MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_LEN, MAVLINK_MSG_ID_PB_COMMAND_CRC);
#else
    mavlink_pb_command_t *packet = (mavlink_pb_command_t *)msgbuf;
    packet->mission_id = mission_id;
    packet->command = command;
    packet->protocol_version = protocol_version;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND, (const char *)packet, MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_LEN, MAVLINK_MSG_ID_PB_COMMAND_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_COMMAND UNPACKING


/**
 * @brief Get field mission_id from pb_command message
 *
 * @return  Mission the command is for.
 */
static inline uint16_t mavlink_msg_pb_command_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  0);
}

/**
 * @brief Get field command from pb_command message
 *
 * @return  What to do.
 */
static inline uint8_t mavlink_msg_pb_command_get_command(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  2);
}

/**
 * @brief Get field protocol_version from pb_command message
 *
 * @return  Ground's PB_PROTOCOL_VERSION.
 */
static inline uint8_t mavlink_msg_pb_command_get_protocol_version(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  3);
}

/**
 * @brief Decode a pb_command message into a struct
 *
 * @param msg The message to decode
 * @param pb_command C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_command_decode(const mavlink_message_t* msg, mavlink_pb_command_t* pb_command)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_command->mission_id = mavlink_msg_pb_command_get_mission_id(msg);
    pb_command->command = mavlink_msg_pb_command_get_command(msg);
    pb_command->protocol_version = mavlink_msg_pb_command_get_protocol_version(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_COMMAND_LEN? msg->len : MAVLINK_MSG_ID_PB_COMMAND_LEN;
        memset(pb_command, 0, MAVLINK_MSG_ID_PB_COMMAND_LEN);
    memcpy(pb_command, _MAV_PAYLOAD(msg), len);
#endif
}
