#pragma once
// MESSAGE PB_CFG_START PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_CFG_START 14


typedef struct __mavlink_pb_cfg_start_t {
 float start_x; /*< [m] Start position, world frame.*/
 float start_y; /*< [m] Start position, world frame.*/
 float start_heading; /*< [rad] Start heading, CCW from the world x axis.*/
 uint16_t mission_id; /*<  Mission this part belongs to (nonzero).*/
} mavlink_pb_cfg_start_t;

#define MAVLINK_MSG_ID_PB_CFG_START_LEN 14
#define MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN 14
#define MAVLINK_MSG_ID_14_LEN 14
#define MAVLINK_MSG_ID_14_MIN_LEN 14

#define MAVLINK_MSG_ID_PB_CFG_START_CRC 56
#define MAVLINK_MSG_ID_14_CRC 56



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_CFG_START { \
    14, \
    "PB_CFG_START", \
    4, \
    {  { "start_x", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_start_t, start_x) }, \
         { "start_y", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_start_t, start_y) }, \
         { "start_heading", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_start_t, start_heading) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_pb_cfg_start_t, mission_id) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_CFG_START { \
    "PB_CFG_START", \
    4, \
    {  { "start_x", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_start_t, start_x) }, \
         { "start_y", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_start_t, start_y) }, \
         { "start_heading", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_start_t, start_heading) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_pb_cfg_start_t, mission_id) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_cfg_start message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param start_x [m] Start position, world frame.
 * @param start_y [m] Start position, world frame.
 * @param start_heading [rad] Start heading, CCW from the world x axis.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_start_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               float start_x, float start_y, float start_heading, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_START_LEN];
    _mav_put_float(buf, 0, start_x);
    _mav_put_float(buf, 4, start_y);
    _mav_put_float(buf, 8, start_heading);
    _mav_put_uint16_t(buf, 12, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_START_LEN);
#else
    mavlink_pb_cfg_start_t packet;
    packet.start_x = start_x;
    packet.start_y = start_y;
    packet.start_heading = start_heading;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_START_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_START;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_START_LEN, MAVLINK_MSG_ID_PB_CFG_START_CRC);
}

/**
 * @brief Pack a pb_cfg_start message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param start_x [m] Start position, world frame.
 * @param start_y [m] Start position, world frame.
 * @param start_heading [rad] Start heading, CCW from the world x axis.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_start_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               float start_x, float start_y, float start_heading, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_START_LEN];
    _mav_put_float(buf, 0, start_x);
    _mav_put_float(buf, 4, start_y);
    _mav_put_float(buf, 8, start_heading);
    _mav_put_uint16_t(buf, 12, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_START_LEN);
#else
    mavlink_pb_cfg_start_t packet;
    packet.start_x = start_x;
    packet.start_y = start_y;
    packet.start_heading = start_heading;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_START_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_START;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_START_LEN, MAVLINK_MSG_ID_PB_CFG_START_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_START_LEN);
#endif
}

/**
 * @brief Pack a pb_cfg_start message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param start_x [m] Start position, world frame.
 * @param start_y [m] Start position, world frame.
 * @param start_heading [rad] Start heading, CCW from the world x axis.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_start_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   float start_x,float start_y,float start_heading,uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_START_LEN];
    _mav_put_float(buf, 0, start_x);
    _mav_put_float(buf, 4, start_y);
    _mav_put_float(buf, 8, start_heading);
    _mav_put_uint16_t(buf, 12, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_START_LEN);
#else
    mavlink_pb_cfg_start_t packet;
    packet.start_x = start_x;
    packet.start_y = start_y;
    packet.start_heading = start_heading;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_START_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_START;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_START_LEN, MAVLINK_MSG_ID_PB_CFG_START_CRC);
}

/**
 * @brief Encode a pb_cfg_start struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_start C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_start_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_cfg_start_t* pb_cfg_start)
{
    return mavlink_msg_pb_cfg_start_pack(system_id, component_id, msg, pb_cfg_start->start_x, pb_cfg_start->start_y, pb_cfg_start->start_heading, pb_cfg_start->mission_id);
}

/**
 * @brief Encode a pb_cfg_start struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_start C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_start_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_cfg_start_t* pb_cfg_start)
{
    return mavlink_msg_pb_cfg_start_pack_chan(system_id, component_id, chan, msg, pb_cfg_start->start_x, pb_cfg_start->start_y, pb_cfg_start->start_heading, pb_cfg_start->mission_id);
}

/**
 * @brief Encode a pb_cfg_start struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_start C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_start_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_cfg_start_t* pb_cfg_start)
{
    return mavlink_msg_pb_cfg_start_pack_status(system_id, component_id, _status, msg,  pb_cfg_start->start_x, pb_cfg_start->start_y, pb_cfg_start->start_heading, pb_cfg_start->mission_id);
}

/**
 * @brief Send a pb_cfg_start message
 * @param chan MAVLink channel to send the message
 *
 * @param start_x [m] Start position, world frame.
 * @param start_y [m] Start position, world frame.
 * @param start_heading [rad] Start heading, CCW from the world x axis.
 * @param mission_id  Mission this part belongs to (nonzero).
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_cfg_start_send(mavlink_channel_t chan, float start_x, float start_y, float start_heading, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_START_LEN];
    _mav_put_float(buf, 0, start_x);
    _mav_put_float(buf, 4, start_y);
    _mav_put_float(buf, 8, start_heading);
    _mav_put_uint16_t(buf, 12, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_START, buf, MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_START_LEN, MAVLINK_MSG_ID_PB_CFG_START_CRC);
#else
    mavlink_pb_cfg_start_t packet;
    packet.start_x = start_x;
    packet.start_y = start_y;
    packet.start_heading = start_heading;
    packet.mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_START, (const char *)&packet, MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_START_LEN, MAVLINK_MSG_ID_PB_CFG_START_CRC);
#endif
}

/**
 * @brief Send a pb_cfg_start message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_cfg_start_send_struct(mavlink_channel_t chan, const mavlink_pb_cfg_start_t* pb_cfg_start)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_cfg_start_send(chan, pb_cfg_start->start_x, pb_cfg_start->start_y, pb_cfg_start->start_heading, pb_cfg_start->mission_id);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_START, (const char *)pb_cfg_start, MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_START_LEN, MAVLINK_MSG_ID_PB_CFG_START_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_CFG_START_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_cfg_start_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  float start_x, float start_y, float start_heading, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_float(buf, 0, start_x);
    _mav_put_float(buf, 4, start_y);
    _mav_put_float(buf, 8, start_heading);
    _mav_put_uint16_t(buf, 12, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_START, buf, MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_START_LEN, MAVLINK_MSG_ID_PB_CFG_START_CRC);
#else
    mavlink_pb_cfg_start_t *packet = (mavlink_pb_cfg_start_t *)msgbuf;
    packet->start_x = start_x;
    packet->start_y = start_y;
    packet->start_heading = start_heading;
    packet->mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_START, (const char *)packet, MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_START_LEN, MAVLINK_MSG_ID_PB_CFG_START_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_CFG_START UNPACKING


/**
 * @brief Get field start_x from pb_cfg_start message
 *
 * @return [m] Start position, world frame.
 */
static inline float mavlink_msg_pb_cfg_start_get_start_x(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  0);
}

/**
 * @brief Get field start_y from pb_cfg_start message
 *
 * @return [m] Start position, world frame.
 */
static inline float mavlink_msg_pb_cfg_start_get_start_y(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  4);
}

/**
 * @brief Get field start_heading from pb_cfg_start message
 *
 * @return [rad] Start heading, CCW from the world x axis.
 */
static inline float mavlink_msg_pb_cfg_start_get_start_heading(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  8);
}

/**
 * @brief Get field mission_id from pb_cfg_start message
 *
 * @return  Mission this part belongs to (nonzero).
 */
static inline uint16_t mavlink_msg_pb_cfg_start_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  12);
}

/**
 * @brief Decode a pb_cfg_start message into a struct
 *
 * @param msg The message to decode
 * @param pb_cfg_start C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_cfg_start_decode(const mavlink_message_t* msg, mavlink_pb_cfg_start_t* pb_cfg_start)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_cfg_start->start_x = mavlink_msg_pb_cfg_start_get_start_x(msg);
    pb_cfg_start->start_y = mavlink_msg_pb_cfg_start_get_start_y(msg);
    pb_cfg_start->start_heading = mavlink_msg_pb_cfg_start_get_start_heading(msg);
    pb_cfg_start->mission_id = mavlink_msg_pb_cfg_start_get_mission_id(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_CFG_START_LEN? msg->len : MAVLINK_MSG_ID_PB_CFG_START_LEN;
        memset(pb_cfg_start, 0, MAVLINK_MSG_ID_PB_CFG_START_LEN);
    memcpy(pb_cfg_start, _MAV_PAYLOAD(msg), len);
#endif
}
