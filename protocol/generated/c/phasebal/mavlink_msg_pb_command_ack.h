#pragma once
// MESSAGE PB_COMMAND_ACK PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_COMMAND_ACK 3


typedef struct __mavlink_pb_command_ack_t {
 uint16_t mission_id; /*<  Drone's accepted mission (0 if none).*/
 uint8_t command; /*<  Command being answered.*/
 uint8_t result; /*<  Outcome.*/
 uint8_t detail; /*<  Result detail (PB_LAW_STATUS or PB_APP_CHECK for CONFIG_INVALID, PB_FAILSAFE reason for UNSAFE), 0 otherwise.*/
 uint8_t state; /*<  Drone state after the command.*/
 uint8_t command_seq; /*<  MAVLink sequence number of the command packet answered.*/
} mavlink_pb_command_ack_t;

#define MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN 7
#define MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN 7
#define MAVLINK_MSG_ID_3_LEN 7
#define MAVLINK_MSG_ID_3_MIN_LEN 7

#define MAVLINK_MSG_ID_PB_COMMAND_ACK_CRC 228
#define MAVLINK_MSG_ID_3_CRC 228



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_COMMAND_ACK { \
    3, \
    "PB_COMMAND_ACK", \
    6, \
    {  { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 0, offsetof(mavlink_pb_command_ack_t, mission_id) }, \
         { "command", NULL, MAVLINK_TYPE_UINT8_T, 0, 2, offsetof(mavlink_pb_command_ack_t, command) }, \
         { "result", NULL, MAVLINK_TYPE_UINT8_T, 0, 3, offsetof(mavlink_pb_command_ack_t, result) }, \
         { "detail", NULL, MAVLINK_TYPE_UINT8_T, 0, 4, offsetof(mavlink_pb_command_ack_t, detail) }, \
         { "state", NULL, MAVLINK_TYPE_UINT8_T, 0, 5, offsetof(mavlink_pb_command_ack_t, state) }, \
         { "command_seq", NULL, MAVLINK_TYPE_UINT8_T, 0, 6, offsetof(mavlink_pb_command_ack_t, command_seq) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_COMMAND_ACK { \
    "PB_COMMAND_ACK", \
    6, \
    {  { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 0, offsetof(mavlink_pb_command_ack_t, mission_id) }, \
         { "command", NULL, MAVLINK_TYPE_UINT8_T, 0, 2, offsetof(mavlink_pb_command_ack_t, command) }, \
         { "result", NULL, MAVLINK_TYPE_UINT8_T, 0, 3, offsetof(mavlink_pb_command_ack_t, result) }, \
         { "detail", NULL, MAVLINK_TYPE_UINT8_T, 0, 4, offsetof(mavlink_pb_command_ack_t, detail) }, \
         { "state", NULL, MAVLINK_TYPE_UINT8_T, 0, 5, offsetof(mavlink_pb_command_ack_t, state) }, \
         { "command_seq", NULL, MAVLINK_TYPE_UINT8_T, 0, 6, offsetof(mavlink_pb_command_ack_t, command_seq) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_command_ack message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param mission_id  Drone's accepted mission (0 if none).
 * @param command  Command being answered.
 * @param result  Outcome.
 * @param detail  Result detail (PB_LAW_STATUS or PB_APP_CHECK for CONFIG_INVALID, PB_FAILSAFE reason for UNSAFE), 0 otherwise.
 * @param state  Drone state after the command.
 * @param command_seq  MAVLink sequence number of the command packet answered.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_command_ack_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint16_t mission_id, uint8_t command, uint8_t result, uint8_t detail, uint8_t state, uint8_t command_seq)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN];
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, result);
    _mav_put_uint8_t(buf, 4, detail);
    _mav_put_uint8_t(buf, 5, state);
    _mav_put_uint8_t(buf, 6, command_seq);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN);
#else
    mavlink_pb_command_ack_t packet;
    packet.mission_id = mission_id;
    packet.command = command;
    packet.result = result;
    packet.detail = detail;
    packet.state = state;
    packet.command_seq = command_seq;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_COMMAND_ACK;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_CRC);
}

/**
 * @brief Pack a pb_command_ack message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param mission_id  Drone's accepted mission (0 if none).
 * @param command  Command being answered.
 * @param result  Outcome.
 * @param detail  Result detail (PB_LAW_STATUS or PB_APP_CHECK for CONFIG_INVALID, PB_FAILSAFE reason for UNSAFE), 0 otherwise.
 * @param state  Drone state after the command.
 * @param command_seq  MAVLink sequence number of the command packet answered.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_command_ack_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint16_t mission_id, uint8_t command, uint8_t result, uint8_t detail, uint8_t state, uint8_t command_seq)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN];
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, result);
    _mav_put_uint8_t(buf, 4, detail);
    _mav_put_uint8_t(buf, 5, state);
    _mav_put_uint8_t(buf, 6, command_seq);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN);
#else
    mavlink_pb_command_ack_t packet;
    packet.mission_id = mission_id;
    packet.command = command;
    packet.result = result;
    packet.detail = detail;
    packet.state = state;
    packet.command_seq = command_seq;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_COMMAND_ACK;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN);
#endif
}

/**
 * @brief Pack a pb_command_ack message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param mission_id  Drone's accepted mission (0 if none).
 * @param command  Command being answered.
 * @param result  Outcome.
 * @param detail  Result detail (PB_LAW_STATUS or PB_APP_CHECK for CONFIG_INVALID, PB_FAILSAFE reason for UNSAFE), 0 otherwise.
 * @param state  Drone state after the command.
 * @param command_seq  MAVLink sequence number of the command packet answered.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_command_ack_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint16_t mission_id,uint8_t command,uint8_t result,uint8_t detail,uint8_t state,uint8_t command_seq)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN];
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, result);
    _mav_put_uint8_t(buf, 4, detail);
    _mav_put_uint8_t(buf, 5, state);
    _mav_put_uint8_t(buf, 6, command_seq);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN);
#else
    mavlink_pb_command_ack_t packet;
    packet.mission_id = mission_id;
    packet.command = command;
    packet.result = result;
    packet.detail = detail;
    packet.state = state;
    packet.command_seq = command_seq;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_COMMAND_ACK;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_CRC);
}

/**
 * @brief Encode a pb_command_ack struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_command_ack C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_command_ack_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_command_ack_t* pb_command_ack)
{
    return mavlink_msg_pb_command_ack_pack(system_id, component_id, msg, pb_command_ack->mission_id, pb_command_ack->command, pb_command_ack->result, pb_command_ack->detail, pb_command_ack->state, pb_command_ack->command_seq);
}

/**
 * @brief Encode a pb_command_ack struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_command_ack C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_command_ack_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_command_ack_t* pb_command_ack)
{
    return mavlink_msg_pb_command_ack_pack_chan(system_id, component_id, chan, msg, pb_command_ack->mission_id, pb_command_ack->command, pb_command_ack->result, pb_command_ack->detail, pb_command_ack->state, pb_command_ack->command_seq);
}

/**
 * @brief Encode a pb_command_ack struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_command_ack C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_command_ack_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_command_ack_t* pb_command_ack)
{
    return mavlink_msg_pb_command_ack_pack_status(system_id, component_id, _status, msg,  pb_command_ack->mission_id, pb_command_ack->command, pb_command_ack->result, pb_command_ack->detail, pb_command_ack->state, pb_command_ack->command_seq);
}

/**
 * @brief Send a pb_command_ack message
 * @param chan MAVLink channel to send the message
 *
 * @param mission_id  Drone's accepted mission (0 if none).
 * @param command  Command being answered.
 * @param result  Outcome.
 * @param detail  Result detail (PB_LAW_STATUS or PB_APP_CHECK for CONFIG_INVALID, PB_FAILSAFE reason for UNSAFE), 0 otherwise.
 * @param state  Drone state after the command.
 * @param command_seq  MAVLink sequence number of the command packet answered.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_command_ack_send(mavlink_channel_t chan, uint16_t mission_id, uint8_t command, uint8_t result, uint8_t detail, uint8_t state, uint8_t command_seq)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN];
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, result);
    _mav_put_uint8_t(buf, 4, detail);
    _mav_put_uint8_t(buf, 5, state);
    _mav_put_uint8_t(buf, 6, command_seq);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND_ACK, buf, MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_CRC);
#else
    mavlink_pb_command_ack_t packet;
    packet.mission_id = mission_id;
    packet.command = command;
    packet.result = result;
    packet.detail = detail;
    packet.state = state;
    packet.command_seq = command_seq;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND_ACK, (const char *)&packet, MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_CRC);
#endif
}

/**
 * @brief Send a pb_command_ack message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_command_ack_send_struct(mavlink_channel_t chan, const mavlink_pb_command_ack_t* pb_command_ack)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_command_ack_send(chan, pb_command_ack->mission_id, pb_command_ack->command, pb_command_ack->result, pb_command_ack->detail, pb_command_ack->state, pb_command_ack->command_seq);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND_ACK, (const char *)pb_command_ack, MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_command_ack_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint16_t mission_id, uint8_t command, uint8_t result, uint8_t detail, uint8_t state, uint8_t command_seq)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint16_t(buf, 0, mission_id);
    _mav_put_uint8_t(buf, 2, command);
    _mav_put_uint8_t(buf, 3, result);
    _mav_put_uint8_t(buf, 4, detail);
    _mav_put_uint8_t(buf, 5, state);
    _mav_put_uint8_t(buf, 6, command_seq);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND_ACK, buf, MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_CRC);
#else
    mavlink_pb_command_ack_t *packet = (mavlink_pb_command_ack_t *)msgbuf;
    packet->mission_id = mission_id;
    packet->command = command;
    packet->result = result;
    packet->detail = detail;
    packet->state = state;
    packet->command_seq = command_seq;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_COMMAND_ACK, (const char *)packet, MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN, MAVLINK_MSG_ID_PB_COMMAND_ACK_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_COMMAND_ACK UNPACKING


/**
 * @brief Get field mission_id from pb_command_ack message
 *
 * @return  Drone's accepted mission (0 if none).
 */
static inline uint16_t mavlink_msg_pb_command_ack_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  0);
}

/**
 * @brief Get field command from pb_command_ack message
 *
 * @return  Command being answered.
 */
static inline uint8_t mavlink_msg_pb_command_ack_get_command(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  2);
}

/**
 * @brief Get field result from pb_command_ack message
 *
 * @return  Outcome.
 */
static inline uint8_t mavlink_msg_pb_command_ack_get_result(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  3);
}

/**
 * @brief Get field detail from pb_command_ack message
 *
 * @return  Result detail (PB_LAW_STATUS or PB_APP_CHECK for CONFIG_INVALID, PB_FAILSAFE reason for UNSAFE), 0 otherwise.
 */
static inline uint8_t mavlink_msg_pb_command_ack_get_detail(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  4);
}

/**
 * @brief Get field state from pb_command_ack message
 *
 * @return  Drone state after the command.
 */
static inline uint8_t mavlink_msg_pb_command_ack_get_state(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  5);
}

/**
 * @brief Get field command_seq from pb_command_ack message
 *
 * @return  MAVLink sequence number of the command packet answered.
 */
static inline uint8_t mavlink_msg_pb_command_ack_get_command_seq(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  6);
}

/**
 * @brief Decode a pb_command_ack message into a struct
 *
 * @param msg The message to decode
 * @param pb_command_ack C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_command_ack_decode(const mavlink_message_t* msg, mavlink_pb_command_ack_t* pb_command_ack)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_command_ack->mission_id = mavlink_msg_pb_command_ack_get_mission_id(msg);
    pb_command_ack->command = mavlink_msg_pb_command_ack_get_command(msg);
    pb_command_ack->result = mavlink_msg_pb_command_ack_get_result(msg);
    pb_command_ack->detail = mavlink_msg_pb_command_ack_get_detail(msg);
    pb_command_ack->state = mavlink_msg_pb_command_ack_get_state(msg);
    pb_command_ack->command_seq = mavlink_msg_pb_command_ack_get_command_seq(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN? msg->len : MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN;
        memset(pb_command_ack, 0, MAVLINK_MSG_ID_PB_COMMAND_ACK_LEN);
    memcpy(pb_command_ack, _MAV_PAYLOAD(msg), len);
#endif
}
