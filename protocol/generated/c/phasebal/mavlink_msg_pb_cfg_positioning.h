#pragma once
// MESSAGE PB_CFG_POSITIONING PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_CFG_POSITIONING 18


typedef struct __mavlink_pb_cfg_positioning_t {
 uint16_t std_max_mm; /*< [mm] Lighthouse/Loco: estimator position std. dev. for a hover hold (twice: landing), 1..10000; 0 with MoCap.*/
 uint16_t health_timeout_ms; /*< [ms] Lighthouse/Loco: the system's health may be bad this long before a hover hold (twice: landing), 1..60000; with MoCap the MoCap timeout applies.*/
 uint16_t mission_id; /*<  Mission this part belongs to (nonzero).*/
 uint8_t system; /*<  Positioning system.*/
 uint8_t ground_link; /*<  Ground-link policy.*/
 uint8_t min_base_stations; /*<  Lighthouse: active base stations needed, 1..16; 0 otherwise.*/
} mavlink_pb_cfg_positioning_t;

#define MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN 9
#define MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN 9
#define MAVLINK_MSG_ID_18_LEN 9
#define MAVLINK_MSG_ID_18_MIN_LEN 9

#define MAVLINK_MSG_ID_PB_CFG_POSITIONING_CRC 246
#define MAVLINK_MSG_ID_18_CRC 246



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_CFG_POSITIONING { \
    18, \
    "PB_CFG_POSITIONING", \
    6, \
    {  { "std_max_mm", NULL, MAVLINK_TYPE_UINT16_T, 0, 0, offsetof(mavlink_pb_cfg_positioning_t, std_max_mm) }, \
         { "health_timeout_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 2, offsetof(mavlink_pb_cfg_positioning_t, health_timeout_ms) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_pb_cfg_positioning_t, mission_id) }, \
         { "system", NULL, MAVLINK_TYPE_UINT8_T, 0, 6, offsetof(mavlink_pb_cfg_positioning_t, system) }, \
         { "ground_link", NULL, MAVLINK_TYPE_UINT8_T, 0, 7, offsetof(mavlink_pb_cfg_positioning_t, ground_link) }, \
         { "min_base_stations", NULL, MAVLINK_TYPE_UINT8_T, 0, 8, offsetof(mavlink_pb_cfg_positioning_t, min_base_stations) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_CFG_POSITIONING { \
    "PB_CFG_POSITIONING", \
    6, \
    {  { "std_max_mm", NULL, MAVLINK_TYPE_UINT16_T, 0, 0, offsetof(mavlink_pb_cfg_positioning_t, std_max_mm) }, \
         { "health_timeout_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 2, offsetof(mavlink_pb_cfg_positioning_t, health_timeout_ms) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_pb_cfg_positioning_t, mission_id) }, \
         { "system", NULL, MAVLINK_TYPE_UINT8_T, 0, 6, offsetof(mavlink_pb_cfg_positioning_t, system) }, \
         { "ground_link", NULL, MAVLINK_TYPE_UINT8_T, 0, 7, offsetof(mavlink_pb_cfg_positioning_t, ground_link) }, \
         { "min_base_stations", NULL, MAVLINK_TYPE_UINT8_T, 0, 8, offsetof(mavlink_pb_cfg_positioning_t, min_base_stations) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_cfg_positioning message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param std_max_mm [mm] Lighthouse/Loco: estimator position std. dev. for a hover hold (twice: landing), 1..10000; 0 with MoCap.
 * @param health_timeout_ms [ms] Lighthouse/Loco: the system's health may be bad this long before a hover hold (twice: landing), 1..60000; with MoCap the MoCap timeout applies.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param system  Positioning system.
 * @param ground_link  Ground-link policy.
 * @param min_base_stations  Lighthouse: active base stations needed, 1..16; 0 otherwise.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_positioning_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint16_t std_max_mm, uint16_t health_timeout_ms, uint16_t mission_id, uint8_t system, uint8_t ground_link, uint8_t min_base_stations)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN];
    _mav_put_uint16_t(buf, 0, std_max_mm);
    _mav_put_uint16_t(buf, 2, health_timeout_ms);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, system);
    _mav_put_uint8_t(buf, 7, ground_link);
    _mav_put_uint8_t(buf, 8, min_base_stations);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN);
#else
    mavlink_pb_cfg_positioning_t packet;
    packet.std_max_mm = std_max_mm;
    packet.health_timeout_ms = health_timeout_ms;
    packet.mission_id = mission_id;
    packet.system = system;
    packet.ground_link = ground_link;
    packet.min_base_stations = min_base_stations;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_POSITIONING;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_CRC);
}

/**
 * @brief Pack a pb_cfg_positioning message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param std_max_mm [mm] Lighthouse/Loco: estimator position std. dev. for a hover hold (twice: landing), 1..10000; 0 with MoCap.
 * @param health_timeout_ms [ms] Lighthouse/Loco: the system's health may be bad this long before a hover hold (twice: landing), 1..60000; with MoCap the MoCap timeout applies.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param system  Positioning system.
 * @param ground_link  Ground-link policy.
 * @param min_base_stations  Lighthouse: active base stations needed, 1..16; 0 otherwise.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_positioning_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint16_t std_max_mm, uint16_t health_timeout_ms, uint16_t mission_id, uint8_t system, uint8_t ground_link, uint8_t min_base_stations)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN];
    _mav_put_uint16_t(buf, 0, std_max_mm);
    _mav_put_uint16_t(buf, 2, health_timeout_ms);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, system);
    _mav_put_uint8_t(buf, 7, ground_link);
    _mav_put_uint8_t(buf, 8, min_base_stations);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN);
#else
    mavlink_pb_cfg_positioning_t packet;
    packet.std_max_mm = std_max_mm;
    packet.health_timeout_ms = health_timeout_ms;
    packet.mission_id = mission_id;
    packet.system = system;
    packet.ground_link = ground_link;
    packet.min_base_stations = min_base_stations;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_POSITIONING;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN);
#endif
}

/**
 * @brief Pack a pb_cfg_positioning message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param std_max_mm [mm] Lighthouse/Loco: estimator position std. dev. for a hover hold (twice: landing), 1..10000; 0 with MoCap.
 * @param health_timeout_ms [ms] Lighthouse/Loco: the system's health may be bad this long before a hover hold (twice: landing), 1..60000; with MoCap the MoCap timeout applies.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param system  Positioning system.
 * @param ground_link  Ground-link policy.
 * @param min_base_stations  Lighthouse: active base stations needed, 1..16; 0 otherwise.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_positioning_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint16_t std_max_mm,uint16_t health_timeout_ms,uint16_t mission_id,uint8_t system,uint8_t ground_link,uint8_t min_base_stations)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN];
    _mav_put_uint16_t(buf, 0, std_max_mm);
    _mav_put_uint16_t(buf, 2, health_timeout_ms);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, system);
    _mav_put_uint8_t(buf, 7, ground_link);
    _mav_put_uint8_t(buf, 8, min_base_stations);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN);
#else
    mavlink_pb_cfg_positioning_t packet;
    packet.std_max_mm = std_max_mm;
    packet.health_timeout_ms = health_timeout_ms;
    packet.mission_id = mission_id;
    packet.system = system;
    packet.ground_link = ground_link;
    packet.min_base_stations = min_base_stations;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_POSITIONING;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_CRC);
}

/**
 * @brief Encode a pb_cfg_positioning struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_positioning C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_positioning_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_cfg_positioning_t* pb_cfg_positioning)
{
    return mavlink_msg_pb_cfg_positioning_pack(system_id, component_id, msg, pb_cfg_positioning->std_max_mm, pb_cfg_positioning->health_timeout_ms, pb_cfg_positioning->mission_id, pb_cfg_positioning->system, pb_cfg_positioning->ground_link, pb_cfg_positioning->min_base_stations);
}

/**
 * @brief Encode a pb_cfg_positioning struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_positioning C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_positioning_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_cfg_positioning_t* pb_cfg_positioning)
{
    return mavlink_msg_pb_cfg_positioning_pack_chan(system_id, component_id, chan, msg, pb_cfg_positioning->std_max_mm, pb_cfg_positioning->health_timeout_ms, pb_cfg_positioning->mission_id, pb_cfg_positioning->system, pb_cfg_positioning->ground_link, pb_cfg_positioning->min_base_stations);
}

/**
 * @brief Encode a pb_cfg_positioning struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_positioning C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_positioning_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_cfg_positioning_t* pb_cfg_positioning)
{
    return mavlink_msg_pb_cfg_positioning_pack_status(system_id, component_id, _status, msg,  pb_cfg_positioning->std_max_mm, pb_cfg_positioning->health_timeout_ms, pb_cfg_positioning->mission_id, pb_cfg_positioning->system, pb_cfg_positioning->ground_link, pb_cfg_positioning->min_base_stations);
}

/**
 * @brief Send a pb_cfg_positioning message
 * @param chan MAVLink channel to send the message
 *
 * @param std_max_mm [mm] Lighthouse/Loco: estimator position std. dev. for a hover hold (twice: landing), 1..10000; 0 with MoCap.
 * @param health_timeout_ms [ms] Lighthouse/Loco: the system's health may be bad this long before a hover hold (twice: landing), 1..60000; with MoCap the MoCap timeout applies.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param system  Positioning system.
 * @param ground_link  Ground-link policy.
 * @param min_base_stations  Lighthouse: active base stations needed, 1..16; 0 otherwise.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_cfg_positioning_send(mavlink_channel_t chan, uint16_t std_max_mm, uint16_t health_timeout_ms, uint16_t mission_id, uint8_t system, uint8_t ground_link, uint8_t min_base_stations)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN];
    _mav_put_uint16_t(buf, 0, std_max_mm);
    _mav_put_uint16_t(buf, 2, health_timeout_ms);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, system);
    _mav_put_uint8_t(buf, 7, ground_link);
    _mav_put_uint8_t(buf, 8, min_base_stations);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_POSITIONING, buf, MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_CRC);
#else
    mavlink_pb_cfg_positioning_t packet;
    packet.std_max_mm = std_max_mm;
    packet.health_timeout_ms = health_timeout_ms;
    packet.mission_id = mission_id;
    packet.system = system;
    packet.ground_link = ground_link;
    packet.min_base_stations = min_base_stations;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_POSITIONING, (const char *)&packet, MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_CRC);
#endif
}

/**
 * @brief Send a pb_cfg_positioning message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_cfg_positioning_send_struct(mavlink_channel_t chan, const mavlink_pb_cfg_positioning_t* pb_cfg_positioning)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_cfg_positioning_send(chan, pb_cfg_positioning->std_max_mm, pb_cfg_positioning->health_timeout_ms, pb_cfg_positioning->mission_id, pb_cfg_positioning->system, pb_cfg_positioning->ground_link, pb_cfg_positioning->min_base_stations);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_POSITIONING, (const char *)pb_cfg_positioning, MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_cfg_positioning_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint16_t std_max_mm, uint16_t health_timeout_ms, uint16_t mission_id, uint8_t system, uint8_t ground_link, uint8_t min_base_stations)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint16_t(buf, 0, std_max_mm);
    _mav_put_uint16_t(buf, 2, health_timeout_ms);
    _mav_put_uint16_t(buf, 4, mission_id);
    _mav_put_uint8_t(buf, 6, system);
    _mav_put_uint8_t(buf, 7, ground_link);
    _mav_put_uint8_t(buf, 8, min_base_stations);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_POSITIONING, buf, MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_CRC);
#else
    mavlink_pb_cfg_positioning_t *packet = (mavlink_pb_cfg_positioning_t *)msgbuf;
    packet->std_max_mm = std_max_mm;
    packet->health_timeout_ms = health_timeout_ms;
    packet->mission_id = mission_id;
    packet->system = system;
    packet->ground_link = ground_link;
    packet->min_base_stations = min_base_stations;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_POSITIONING, (const char *)packet, MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN, MAVLINK_MSG_ID_PB_CFG_POSITIONING_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_CFG_POSITIONING UNPACKING


/**
 * @brief Get field std_max_mm from pb_cfg_positioning message
 *
 * @return [mm] Lighthouse/Loco: estimator position std. dev. for a hover hold (twice: landing), 1..10000; 0 with MoCap.
 */
static inline uint16_t mavlink_msg_pb_cfg_positioning_get_std_max_mm(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  0);
}

/**
 * @brief Get field health_timeout_ms from pb_cfg_positioning message
 *
 * @return [ms] Lighthouse/Loco: the system's health may be bad this long before a hover hold (twice: landing), 1..60000; with MoCap the MoCap timeout applies.
 */
static inline uint16_t mavlink_msg_pb_cfg_positioning_get_health_timeout_ms(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  2);
}

/**
 * @brief Get field mission_id from pb_cfg_positioning message
 *
 * @return  Mission this part belongs to (nonzero).
 */
static inline uint16_t mavlink_msg_pb_cfg_positioning_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  4);
}

/**
 * @brief Get field system from pb_cfg_positioning message
 *
 * @return  Positioning system.
 */
static inline uint8_t mavlink_msg_pb_cfg_positioning_get_system(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  6);
}

/**
 * @brief Get field ground_link from pb_cfg_positioning message
 *
 * @return  Ground-link policy.
 */
static inline uint8_t mavlink_msg_pb_cfg_positioning_get_ground_link(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  7);
}

/**
 * @brief Get field min_base_stations from pb_cfg_positioning message
 *
 * @return  Lighthouse: active base stations needed, 1..16; 0 otherwise.
 */
static inline uint8_t mavlink_msg_pb_cfg_positioning_get_min_base_stations(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  8);
}

/**
 * @brief Decode a pb_cfg_positioning message into a struct
 *
 * @param msg The message to decode
 * @param pb_cfg_positioning C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_cfg_positioning_decode(const mavlink_message_t* msg, mavlink_pb_cfg_positioning_t* pb_cfg_positioning)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_cfg_positioning->std_max_mm = mavlink_msg_pb_cfg_positioning_get_std_max_mm(msg);
    pb_cfg_positioning->health_timeout_ms = mavlink_msg_pb_cfg_positioning_get_health_timeout_ms(msg);
    pb_cfg_positioning->mission_id = mavlink_msg_pb_cfg_positioning_get_mission_id(msg);
    pb_cfg_positioning->system = mavlink_msg_pb_cfg_positioning_get_system(msg);
    pb_cfg_positioning->ground_link = mavlink_msg_pb_cfg_positioning_get_ground_link(msg);
    pb_cfg_positioning->min_base_stations = mavlink_msg_pb_cfg_positioning_get_min_base_stations(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN? msg->len : MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN;
        memset(pb_cfg_positioning, 0, MAVLINK_MSG_ID_PB_CFG_POSITIONING_LEN);
    memcpy(pb_cfg_positioning, _MAV_PAYLOAD(msg), len);
#endif
}
