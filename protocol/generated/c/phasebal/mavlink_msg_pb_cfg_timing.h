#pragma once
// MESSAGE PB_CFG_TIMING PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_CFG_TIMING 17


typedef struct __mavlink_pb_cfg_timing_t {
 float takeoff_s; /*< [s] Take-off duration, in the PB_CFG_RANGE_HL_DURATION range.*/
 float land_s; /*< [s] Landing duration, in the PB_CFG_RANGE_HL_DURATION range.*/
 float goto_speed; /*< [m/s] Go-to-start speed, in the PB_CFG_RANGE_GOTO_SPEED range (duration = distance / speed, at least 1 s).*/
 float run_limit_s; /*< [s] Longest time in RUN, in the PB_CFG_RANGE_RUN_LIMIT range: the drone lands by itself after it (failsafe RUN_TIME).*/
 uint16_t mission_id; /*<  Mission this part belongs to (nonzero).*/
} mavlink_pb_cfg_timing_t;

#define MAVLINK_MSG_ID_PB_CFG_TIMING_LEN 18
#define MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN 18
#define MAVLINK_MSG_ID_17_LEN 18
#define MAVLINK_MSG_ID_17_MIN_LEN 18

#define MAVLINK_MSG_ID_PB_CFG_TIMING_CRC 194
#define MAVLINK_MSG_ID_17_CRC 194



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_CFG_TIMING { \
    17, \
    "PB_CFG_TIMING", \
    5, \
    {  { "takeoff_s", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_timing_t, takeoff_s) }, \
         { "land_s", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_timing_t, land_s) }, \
         { "goto_speed", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_timing_t, goto_speed) }, \
         { "run_limit_s", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_pb_cfg_timing_t, run_limit_s) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 16, offsetof(mavlink_pb_cfg_timing_t, mission_id) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_CFG_TIMING { \
    "PB_CFG_TIMING", \
    5, \
    {  { "takeoff_s", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_timing_t, takeoff_s) }, \
         { "land_s", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_timing_t, land_s) }, \
         { "goto_speed", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_timing_t, goto_speed) }, \
         { "run_limit_s", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_pb_cfg_timing_t, run_limit_s) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 16, offsetof(mavlink_pb_cfg_timing_t, mission_id) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_cfg_timing message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param takeoff_s [s] Take-off duration, in the PB_CFG_RANGE_HL_DURATION range.
 * @param land_s [s] Landing duration, in the PB_CFG_RANGE_HL_DURATION range.
 * @param goto_speed [m/s] Go-to-start speed, in the PB_CFG_RANGE_GOTO_SPEED range (duration = distance / speed, at least 1 s).
 * @param run_limit_s [s] Longest time in RUN, in the PB_CFG_RANGE_RUN_LIMIT range: the drone lands by itself after it (failsafe RUN_TIME).
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_timing_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               float takeoff_s, float land_s, float goto_speed, float run_limit_s, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_TIMING_LEN];
    _mav_put_float(buf, 0, takeoff_s);
    _mav_put_float(buf, 4, land_s);
    _mav_put_float(buf, 8, goto_speed);
    _mav_put_float(buf, 12, run_limit_s);
    _mav_put_uint16_t(buf, 16, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN);
#else
    mavlink_pb_cfg_timing_t packet;
    packet.takeoff_s = takeoff_s;
    packet.land_s = land_s;
    packet.goto_speed = goto_speed;
    packet.run_limit_s = run_limit_s;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_TIMING;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_CRC);
}

/**
 * @brief Pack a pb_cfg_timing message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param takeoff_s [s] Take-off duration, in the PB_CFG_RANGE_HL_DURATION range.
 * @param land_s [s] Landing duration, in the PB_CFG_RANGE_HL_DURATION range.
 * @param goto_speed [m/s] Go-to-start speed, in the PB_CFG_RANGE_GOTO_SPEED range (duration = distance / speed, at least 1 s).
 * @param run_limit_s [s] Longest time in RUN, in the PB_CFG_RANGE_RUN_LIMIT range: the drone lands by itself after it (failsafe RUN_TIME).
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_timing_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               float takeoff_s, float land_s, float goto_speed, float run_limit_s, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_TIMING_LEN];
    _mav_put_float(buf, 0, takeoff_s);
    _mav_put_float(buf, 4, land_s);
    _mav_put_float(buf, 8, goto_speed);
    _mav_put_float(buf, 12, run_limit_s);
    _mav_put_uint16_t(buf, 16, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN);
#else
    mavlink_pb_cfg_timing_t packet;
    packet.takeoff_s = takeoff_s;
    packet.land_s = land_s;
    packet.goto_speed = goto_speed;
    packet.run_limit_s = run_limit_s;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_TIMING;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN);
#endif
}

/**
 * @brief Pack a pb_cfg_timing message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param takeoff_s [s] Take-off duration, in the PB_CFG_RANGE_HL_DURATION range.
 * @param land_s [s] Landing duration, in the PB_CFG_RANGE_HL_DURATION range.
 * @param goto_speed [m/s] Go-to-start speed, in the PB_CFG_RANGE_GOTO_SPEED range (duration = distance / speed, at least 1 s).
 * @param run_limit_s [s] Longest time in RUN, in the PB_CFG_RANGE_RUN_LIMIT range: the drone lands by itself after it (failsafe RUN_TIME).
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_timing_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   float takeoff_s,float land_s,float goto_speed,float run_limit_s,uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_TIMING_LEN];
    _mav_put_float(buf, 0, takeoff_s);
    _mav_put_float(buf, 4, land_s);
    _mav_put_float(buf, 8, goto_speed);
    _mav_put_float(buf, 12, run_limit_s);
    _mav_put_uint16_t(buf, 16, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN);
#else
    mavlink_pb_cfg_timing_t packet;
    packet.takeoff_s = takeoff_s;
    packet.land_s = land_s;
    packet.goto_speed = goto_speed;
    packet.run_limit_s = run_limit_s;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_TIMING;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_CRC);
}

/**
 * @brief Encode a pb_cfg_timing struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_timing C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_timing_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_cfg_timing_t* pb_cfg_timing)
{
    return mavlink_msg_pb_cfg_timing_pack(system_id, component_id, msg, pb_cfg_timing->takeoff_s, pb_cfg_timing->land_s, pb_cfg_timing->goto_speed, pb_cfg_timing->run_limit_s, pb_cfg_timing->mission_id);
}

/**
 * @brief Encode a pb_cfg_timing struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_timing C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_timing_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_cfg_timing_t* pb_cfg_timing)
{
    return mavlink_msg_pb_cfg_timing_pack_chan(system_id, component_id, chan, msg, pb_cfg_timing->takeoff_s, pb_cfg_timing->land_s, pb_cfg_timing->goto_speed, pb_cfg_timing->run_limit_s, pb_cfg_timing->mission_id);
}

/**
 * @brief Encode a pb_cfg_timing struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_timing C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_timing_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_cfg_timing_t* pb_cfg_timing)
{
    return mavlink_msg_pb_cfg_timing_pack_status(system_id, component_id, _status, msg,  pb_cfg_timing->takeoff_s, pb_cfg_timing->land_s, pb_cfg_timing->goto_speed, pb_cfg_timing->run_limit_s, pb_cfg_timing->mission_id);
}

/**
 * @brief Send a pb_cfg_timing message
 * @param chan MAVLink channel to send the message
 *
 * @param takeoff_s [s] Take-off duration, in the PB_CFG_RANGE_HL_DURATION range.
 * @param land_s [s] Landing duration, in the PB_CFG_RANGE_HL_DURATION range.
 * @param goto_speed [m/s] Go-to-start speed, in the PB_CFG_RANGE_GOTO_SPEED range (duration = distance / speed, at least 1 s).
 * @param run_limit_s [s] Longest time in RUN, in the PB_CFG_RANGE_RUN_LIMIT range: the drone lands by itself after it (failsafe RUN_TIME).
 * @param mission_id  Mission this part belongs to (nonzero).
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_cfg_timing_send(mavlink_channel_t chan, float takeoff_s, float land_s, float goto_speed, float run_limit_s, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_TIMING_LEN];
    _mav_put_float(buf, 0, takeoff_s);
    _mav_put_float(buf, 4, land_s);
    _mav_put_float(buf, 8, goto_speed);
    _mav_put_float(buf, 12, run_limit_s);
    _mav_put_uint16_t(buf, 16, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_TIMING, buf, MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_CRC);
#else
    mavlink_pb_cfg_timing_t packet;
    packet.takeoff_s = takeoff_s;
    packet.land_s = land_s;
    packet.goto_speed = goto_speed;
    packet.run_limit_s = run_limit_s;
    packet.mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_TIMING, (const char *)&packet, MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_CRC);
#endif
}

/**
 * @brief Send a pb_cfg_timing message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_cfg_timing_send_struct(mavlink_channel_t chan, const mavlink_pb_cfg_timing_t* pb_cfg_timing)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_cfg_timing_send(chan, pb_cfg_timing->takeoff_s, pb_cfg_timing->land_s, pb_cfg_timing->goto_speed, pb_cfg_timing->run_limit_s, pb_cfg_timing->mission_id);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_TIMING, (const char *)pb_cfg_timing, MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_CFG_TIMING_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_cfg_timing_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  float takeoff_s, float land_s, float goto_speed, float run_limit_s, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_float(buf, 0, takeoff_s);
    _mav_put_float(buf, 4, land_s);
    _mav_put_float(buf, 8, goto_speed);
    _mav_put_float(buf, 12, run_limit_s);
    _mav_put_uint16_t(buf, 16, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_TIMING, buf, MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_CRC);
#else
    mavlink_pb_cfg_timing_t *packet = (mavlink_pb_cfg_timing_t *)msgbuf;
    packet->takeoff_s = takeoff_s;
    packet->land_s = land_s;
    packet->goto_speed = goto_speed;
    packet->run_limit_s = run_limit_s;
    packet->mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_TIMING, (const char *)packet, MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN, MAVLINK_MSG_ID_PB_CFG_TIMING_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_CFG_TIMING UNPACKING


/**
 * @brief Get field takeoff_s from pb_cfg_timing message
 *
 * @return [s] Take-off duration, in the PB_CFG_RANGE_HL_DURATION range.
 */
static inline float mavlink_msg_pb_cfg_timing_get_takeoff_s(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  0);
}

/**
 * @brief Get field land_s from pb_cfg_timing message
 *
 * @return [s] Landing duration, in the PB_CFG_RANGE_HL_DURATION range.
 */
static inline float mavlink_msg_pb_cfg_timing_get_land_s(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  4);
}

/**
 * @brief Get field goto_speed from pb_cfg_timing message
 *
 * @return [m/s] Go-to-start speed, in the PB_CFG_RANGE_GOTO_SPEED range (duration = distance / speed, at least 1 s).
 */
static inline float mavlink_msg_pb_cfg_timing_get_goto_speed(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  8);
}

/**
 * @brief Get field run_limit_s from pb_cfg_timing message
 *
 * @return [s] Longest time in RUN, in the PB_CFG_RANGE_RUN_LIMIT range: the drone lands by itself after it (failsafe RUN_TIME).
 */
static inline float mavlink_msg_pb_cfg_timing_get_run_limit_s(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  12);
}

/**
 * @brief Get field mission_id from pb_cfg_timing message
 *
 * @return  Mission this part belongs to (nonzero).
 */
static inline uint16_t mavlink_msg_pb_cfg_timing_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  16);
}

/**
 * @brief Decode a pb_cfg_timing message into a struct
 *
 * @param msg The message to decode
 * @param pb_cfg_timing C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_cfg_timing_decode(const mavlink_message_t* msg, mavlink_pb_cfg_timing_t* pb_cfg_timing)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_cfg_timing->takeoff_s = mavlink_msg_pb_cfg_timing_get_takeoff_s(msg);
    pb_cfg_timing->land_s = mavlink_msg_pb_cfg_timing_get_land_s(msg);
    pb_cfg_timing->goto_speed = mavlink_msg_pb_cfg_timing_get_goto_speed(msg);
    pb_cfg_timing->run_limit_s = mavlink_msg_pb_cfg_timing_get_run_limit_s(msg);
    pb_cfg_timing->mission_id = mavlink_msg_pb_cfg_timing_get_mission_id(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_CFG_TIMING_LEN? msg->len : MAVLINK_MSG_ID_PB_CFG_TIMING_LEN;
        memset(pb_cfg_timing, 0, MAVLINK_MSG_ID_PB_CFG_TIMING_LEN);
    memcpy(pb_cfg_timing, _MAV_PAYLOAD(msg), len);
#endif
}
