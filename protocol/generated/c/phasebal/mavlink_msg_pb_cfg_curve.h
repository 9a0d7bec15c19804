#pragma once
// MESSAGE PB_CFG_CURVE PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_CFG_CURVE 10


typedef struct __mavlink_pb_cfg_curve_t {
 float a; /*< [m] Semi-axis along the curve's x axis (circle: radius).*/
 float b; /*< [m] Semi-axis along the curve's y axis (circle: = a).*/
 float center_x; /*< [m] Curve centre, world frame.*/
 float center_y; /*< [m] Curve centre, world frame.*/
 float rotation; /*< [rad] Curve x axis from the world x axis.*/
 uint16_t mission_id; /*<  Mission this part belongs to (nonzero).*/
} mavlink_pb_cfg_curve_t;

#define MAVLINK_MSG_ID_PB_CFG_CURVE_LEN 22
#define MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN 22
#define MAVLINK_MSG_ID_10_LEN 22
#define MAVLINK_MSG_ID_10_MIN_LEN 22

#define MAVLINK_MSG_ID_PB_CFG_CURVE_CRC 111
#define MAVLINK_MSG_ID_10_CRC 111



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_CFG_CURVE { \
    10, \
    "PB_CFG_CURVE", \
    6, \
    {  { "a", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_curve_t, a) }, \
         { "b", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_curve_t, b) }, \
         { "center_x", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_curve_t, center_x) }, \
         { "center_y", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_pb_cfg_curve_t, center_y) }, \
         { "rotation", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_pb_cfg_curve_t, rotation) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 20, offsetof(mavlink_pb_cfg_curve_t, mission_id) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_CFG_CURVE { \
    "PB_CFG_CURVE", \
    6, \
    {  { "a", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_curve_t, a) }, \
         { "b", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_curve_t, b) }, \
         { "center_x", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_curve_t, center_x) }, \
         { "center_y", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_pb_cfg_curve_t, center_y) }, \
         { "rotation", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_pb_cfg_curve_t, rotation) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 20, offsetof(mavlink_pb_cfg_curve_t, mission_id) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_cfg_curve message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param a [m] Semi-axis along the curve's x axis (circle: radius).
 * @param b [m] Semi-axis along the curve's y axis (circle: = a).
 * @param center_x [m] Curve centre, world frame.
 * @param center_y [m] Curve centre, world frame.
 * @param rotation [rad] Curve x axis from the world x axis.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_curve_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               float a, float b, float center_x, float center_y, float rotation, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_CURVE_LEN];
    _mav_put_float(buf, 0, a);
    _mav_put_float(buf, 4, b);
    _mav_put_float(buf, 8, center_x);
    _mav_put_float(buf, 12, center_y);
    _mav_put_float(buf, 16, rotation);
    _mav_put_uint16_t(buf, 20, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN);
#else
    mavlink_pb_cfg_curve_t packet;
    packet.a = a;
    packet.b = b;
    packet.center_x = center_x;
    packet.center_y = center_y;
    packet.rotation = rotation;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_CURVE;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_CRC);
}

/**
 * @brief Pack a pb_cfg_curve message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param a [m] Semi-axis along the curve's x axis (circle: radius).
 * @param b [m] Semi-axis along the curve's y axis (circle: = a).
 * @param center_x [m] Curve centre, world frame.
 * @param center_y [m] Curve centre, world frame.
 * @param rotation [rad] Curve x axis from the world x axis.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_curve_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               float a, float b, float center_x, float center_y, float rotation, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_CURVE_LEN];
    _mav_put_float(buf, 0, a);
    _mav_put_float(buf, 4, b);
    _mav_put_float(buf, 8, center_x);
    _mav_put_float(buf, 12, center_y);
    _mav_put_float(buf, 16, rotation);
    _mav_put_uint16_t(buf, 20, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN);
#else
    mavlink_pb_cfg_curve_t packet;
    packet.a = a;
    packet.b = b;
    packet.center_x = center_x;
    packet.center_y = center_y;
    packet.rotation = rotation;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_CURVE;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN);
#endif
}

/**
 * @brief Pack a pb_cfg_curve message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param a [m] Semi-axis along the curve's x axis (circle: radius).
 * @param b [m] Semi-axis along the curve's y axis (circle: = a).
 * @param center_x [m] Curve centre, world frame.
 * @param center_y [m] Curve centre, world frame.
 * @param rotation [rad] Curve x axis from the world x axis.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_curve_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   float a,float b,float center_x,float center_y,float rotation,uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_CURVE_LEN];
    _mav_put_float(buf, 0, a);
    _mav_put_float(buf, 4, b);
    _mav_put_float(buf, 8, center_x);
    _mav_put_float(buf, 12, center_y);
    _mav_put_float(buf, 16, rotation);
    _mav_put_uint16_t(buf, 20, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN);
#else
    mavlink_pb_cfg_curve_t packet;
    packet.a = a;
    packet.b = b;
    packet.center_x = center_x;
    packet.center_y = center_y;
    packet.rotation = rotation;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_CURVE;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_CRC);
}

/**
 * @brief Encode a pb_cfg_curve struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_curve C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_curve_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_cfg_curve_t* pb_cfg_curve)
{
    return mavlink_msg_pb_cfg_curve_pack(system_id, component_id, msg, pb_cfg_curve->a, pb_cfg_curve->b, pb_cfg_curve->center_x, pb_cfg_curve->center_y, pb_cfg_curve->rotation, pb_cfg_curve->mission_id);
}

/**
 * @brief Encode a pb_cfg_curve struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_curve C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_curve_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_cfg_curve_t* pb_cfg_curve)
{
    return mavlink_msg_pb_cfg_curve_pack_chan(system_id, component_id, chan, msg, pb_cfg_curve->a, pb_cfg_curve->b, pb_cfg_curve->center_x, pb_cfg_curve->center_y, pb_cfg_curve->rotation, pb_cfg_curve->mission_id);
}

/**
 * @brief Encode a pb_cfg_curve struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_curve C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_curve_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_cfg_curve_t* pb_cfg_curve)
{
    return mavlink_msg_pb_cfg_curve_pack_status(system_id, component_id, _status, msg,  pb_cfg_curve->a, pb_cfg_curve->b, pb_cfg_curve->center_x, pb_cfg_curve->center_y, pb_cfg_curve->rotation, pb_cfg_curve->mission_id);
}

/**
 * @brief Send a pb_cfg_curve message
 * @param chan MAVLink channel to send the message
 *
 * @param a [m] Semi-axis along the curve's x axis (circle: radius).
 * @param b [m] Semi-axis along the curve's y axis (circle: = a).
 * @param center_x [m] Curve centre, world frame.
 * @param center_y [m] Curve centre, world frame.
 * @param rotation [rad] Curve x axis from the world x axis.
 * @param mission_id  Mission this part belongs to (nonzero).
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_cfg_curve_send(mavlink_channel_t chan, float a, float b, float center_x, float center_y, float rotation, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_CURVE_LEN];
    _mav_put_float(buf, 0, a);
    _mav_put_float(buf, 4, b);
    _mav_put_float(buf, 8, center_x);
    _mav_put_float(buf, 12, center_y);
    _mav_put_float(buf, 16, rotation);
    _mav_put_uint16_t(buf, 20, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_CURVE, buf, MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_CRC);
#else
    mavlink_pb_cfg_curve_t packet;
    packet.a = a;
    packet.b = b;
    packet.center_x = center_x;
    packet.center_y = center_y;
    packet.rotation = rotation;
    packet.mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_CURVE, (const char *)&packet, MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_CRC);
#endif
}

/**
 * @brief Send a pb_cfg_curve message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_cfg_curve_send_struct(mavlink_channel_t chan, const mavlink_pb_cfg_curve_t* pb_cfg_curve)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_cfg_curve_send(chan, pb_cfg_curve->a, pb_cfg_curve->b, pb_cfg_curve->center_x, pb_cfg_curve->center_y, pb_cfg_curve->rotation, pb_cfg_curve->mission_id);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_CURVE, (const char *)pb_cfg_curve, MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_CFG_CURVE_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_cfg_curve_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  float a, float b, float center_x, float center_y, float rotation, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_float(buf, 0, a);
    _mav_put_float(buf, 4, b);
    _mav_put_float(buf, 8, center_x);
    _mav_put_float(buf, 12, center_y);
    _mav_put_float(buf, 16, rotation);
    _mav_put_uint16_t(buf, 20, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_CURVE, buf, MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_CRC);
#else
    mavlink_pb_cfg_curve_t *packet = (mavlink_pb_cfg_curve_t *)msgbuf;
    packet->a = a;
    packet->b = b;
    packet->center_x = center_x;
    packet->center_y = center_y;
    packet->rotation = rotation;
    packet->mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_CURVE, (const char *)packet, MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN, MAVLINK_MSG_ID_PB_CFG_CURVE_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_CFG_CURVE UNPACKING


/**
 * @brief Get field a from pb_cfg_curve message
 *
 * @return [m] Semi-axis along the curve's x axis (circle: radius).
 */
static inline float mavlink_msg_pb_cfg_curve_get_a(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  0);
}

/**
 * @brief Get field b from pb_cfg_curve message
 *
 * @return [m] Semi-axis along the curve's y axis (circle: = a).
 */
static inline float mavlink_msg_pb_cfg_curve_get_b(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  4);
}

/**
 * @brief Get field center_x from pb_cfg_curve message
 *
 * @return [m] Curve centre, world frame.
 */
static inline float mavlink_msg_pb_cfg_curve_get_center_x(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  8);
}

/**
 * @brief Get field center_y from pb_cfg_curve message
 *
 * @return [m] Curve centre, world frame.
 */
static inline float mavlink_msg_pb_cfg_curve_get_center_y(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  12);
}

/**
 * @brief Get field rotation from pb_cfg_curve message
 *
 * @return [rad] Curve x axis from the world x axis.
 */
static inline float mavlink_msg_pb_cfg_curve_get_rotation(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  16);
}

/**
 * @brief Get field mission_id from pb_cfg_curve message
 *
 * @return  Mission this part belongs to (nonzero).
 */
static inline uint16_t mavlink_msg_pb_cfg_curve_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  20);
}

/**
 * @brief Decode a pb_cfg_curve message into a struct
 *
 * @param msg The message to decode
 * @param pb_cfg_curve C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_cfg_curve_decode(const mavlink_message_t* msg, mavlink_pb_cfg_curve_t* pb_cfg_curve)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_cfg_curve->a = mavlink_msg_pb_cfg_curve_get_a(msg);
    pb_cfg_curve->b = mavlink_msg_pb_cfg_curve_get_b(msg);
    pb_cfg_curve->center_x = mavlink_msg_pb_cfg_curve_get_center_x(msg);
    pb_cfg_curve->center_y = mavlink_msg_pb_cfg_curve_get_center_y(msg);
    pb_cfg_curve->rotation = mavlink_msg_pb_cfg_curve_get_rotation(msg);
    pb_cfg_curve->mission_id = mavlink_msg_pb_cfg_curve_get_mission_id(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_CFG_CURVE_LEN? msg->len : MAVLINK_MSG_ID_PB_CFG_CURVE_LEN;
        memset(pb_cfg_curve, 0, MAVLINK_MSG_ID_PB_CFG_CURVE_LEN);
    memcpy(pb_cfg_curve, _MAV_PAYLOAD(msg), len);
#endif
}
