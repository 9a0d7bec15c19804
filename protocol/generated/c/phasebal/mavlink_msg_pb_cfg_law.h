#pragma once
// MESSAGE PB_CFG_LAW PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_CFG_LAW 11


typedef struct __mavlink_pb_cfg_law_t {
 float kc; /*< [m] Barrier gain Kc.*/
 float k; /*<  Phase coupling gain K (> 0 balances, < 0 synchronises).*/
 float delta; /*< [m] Tube half-width.*/
 float speed; /*< [m/s] Forward speed v.*/
 float u_max; /*< [rad/s] Turn-rate limit (ground fills the default 1.5 v kappa_max).*/
 uint16_t mission_id; /*<  Mission this part belongs to (nonzero).*/
} mavlink_pb_cfg_law_t;

#define MAVLINK_MSG_ID_PB_CFG_LAW_LEN 22
#define MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN 22
#define MAVLINK_MSG_ID_11_LEN 22
#define MAVLINK_MSG_ID_11_MIN_LEN 22

#define MAVLINK_MSG_ID_PB_CFG_LAW_CRC 12
#define MAVLINK_MSG_ID_11_CRC 12



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_CFG_LAW { \
    11, \
    "PB_CFG_LAW", \
    6, \
    {  { "kc", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_law_t, kc) }, \
         { "k", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_law_t, k) }, \
         { "delta", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_law_t, delta) }, \
         { "speed", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_pb_cfg_law_t, speed) }, \
         { "u_max", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_pb_cfg_law_t, u_max) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 20, offsetof(mavlink_pb_cfg_law_t, mission_id) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_CFG_LAW { \
    "PB_CFG_LAW", \
    6, \
    {  { "kc", NULL, MAVLINK_TYPE_FLOAT, 0, 0, offsetof(mavlink_pb_cfg_law_t, kc) }, \
         { "k", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_pb_cfg_law_t, k) }, \
         { "delta", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_pb_cfg_law_t, delta) }, \
         { "speed", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_pb_cfg_law_t, speed) }, \
         { "u_max", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_pb_cfg_law_t, u_max) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 20, offsetof(mavlink_pb_cfg_law_t, mission_id) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_cfg_law message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param kc [m] Barrier gain Kc.
 * @param k  Phase coupling gain K (> 0 balances, < 0 synchronises).
 * @param delta [m] Tube half-width.
 * @param speed [m/s] Forward speed v.
 * @param u_max [rad/s] Turn-rate limit (ground fills the default 1.5 v kappa_max).
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_law_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               float kc, float k, float delta, float speed, float u_max, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_LAW_LEN];
    _mav_put_float(buf, 0, kc);
    _mav_put_float(buf, 4, k);
    _mav_put_float(buf, 8, delta);
    _mav_put_float(buf, 12, speed);
    _mav_put_float(buf, 16, u_max);
    _mav_put_uint16_t(buf, 20, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_LAW_LEN);
#else
    mavlink_pb_cfg_law_t packet;
    packet.kc = kc;
    packet.k = k;
    packet.delta = delta;
    packet.speed = speed;
    packet.u_max = u_max;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_LAW_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_LAW;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_CRC);
}

/**
 * @brief Pack a pb_cfg_law message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param kc [m] Barrier gain Kc.
 * @param k  Phase coupling gain K (> 0 balances, < 0 synchronises).
 * @param delta [m] Tube half-width.
 * @param speed [m/s] Forward speed v.
 * @param u_max [rad/s] Turn-rate limit (ground fills the default 1.5 v kappa_max).
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_law_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               float kc, float k, float delta, float speed, float u_max, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_LAW_LEN];
    _mav_put_float(buf, 0, kc);
    _mav_put_float(buf, 4, k);
    _mav_put_float(buf, 8, delta);
    _mav_put_float(buf, 12, speed);
    _mav_put_float(buf, 16, u_max);
    _mav_put_uint16_t(buf, 20, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_LAW_LEN);
#else
    mavlink_pb_cfg_law_t packet;
    packet.kc = kc;
    packet.k = k;
    packet.delta = delta;
    packet.speed = speed;
    packet.u_max = u_max;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_LAW_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_LAW;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_LEN);
#endif
}

/**
 * @brief Pack a pb_cfg_law message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param kc [m] Barrier gain Kc.
 * @param k  Phase coupling gain K (> 0 balances, < 0 synchronises).
 * @param delta [m] Tube half-width.
 * @param speed [m/s] Forward speed v.
 * @param u_max [rad/s] Turn-rate limit (ground fills the default 1.5 v kappa_max).
 * @param mission_id  Mission this part belongs to (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_law_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   float kc,float k,float delta,float speed,float u_max,uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_LAW_LEN];
    _mav_put_float(buf, 0, kc);
    _mav_put_float(buf, 4, k);
    _mav_put_float(buf, 8, delta);
    _mav_put_float(buf, 12, speed);
    _mav_put_float(buf, 16, u_max);
    _mav_put_uint16_t(buf, 20, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_LAW_LEN);
#else
    mavlink_pb_cfg_law_t packet;
    packet.kc = kc;
    packet.k = k;
    packet.delta = delta;
    packet.speed = speed;
    packet.u_max = u_max;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_LAW_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_LAW;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_CRC);
}

/**
 * @brief Encode a pb_cfg_law struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_law C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_law_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_cfg_law_t* pb_cfg_law)
{
    return mavlink_msg_pb_cfg_law_pack(system_id, component_id, msg, pb_cfg_law->kc, pb_cfg_law->k, pb_cfg_law->delta, pb_cfg_law->speed, pb_cfg_law->u_max, pb_cfg_law->mission_id);
}

/**
 * @brief Encode a pb_cfg_law struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_law C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_law_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_cfg_law_t* pb_cfg_law)
{
    return mavlink_msg_pb_cfg_law_pack_chan(system_id, component_id, chan, msg, pb_cfg_law->kc, pb_cfg_law->k, pb_cfg_law->delta, pb_cfg_law->speed, pb_cfg_law->u_max, pb_cfg_law->mission_id);
}

/**
 * @brief Encode a pb_cfg_law struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_law C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_law_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_cfg_law_t* pb_cfg_law)
{
    return mavlink_msg_pb_cfg_law_pack_status(system_id, component_id, _status, msg,  pb_cfg_law->kc, pb_cfg_law->k, pb_cfg_law->delta, pb_cfg_law->speed, pb_cfg_law->u_max, pb_cfg_law->mission_id);
}

/**
 * @brief Send a pb_cfg_law message
 * @param chan MAVLink channel to send the message
 *
 * @param kc [m] Barrier gain Kc.
 * @param k  Phase coupling gain K (> 0 balances, < 0 synchronises).
 * @param delta [m] Tube half-width.
 * @param speed [m/s] Forward speed v.
 * @param u_max [rad/s] Turn-rate limit (ground fills the default 1.5 v kappa_max).
 * @param mission_id  Mission this part belongs to (nonzero).
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_cfg_law_send(mavlink_channel_t chan, float kc, float k, float delta, float speed, float u_max, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_LAW_LEN];
    _mav_put_float(buf, 0, kc);
    _mav_put_float(buf, 4, k);
    _mav_put_float(buf, 8, delta);
    _mav_put_float(buf, 12, speed);
    _mav_put_float(buf, 16, u_max);
    _mav_put_uint16_t(buf, 20, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_LAW, buf, MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_CRC);
#else
    mavlink_pb_cfg_law_t packet;
    packet.kc = kc;
    packet.k = k;
    packet.delta = delta;
    packet.speed = speed;
    packet.u_max = u_max;
    packet.mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_LAW, (const char *)&packet, MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_CRC);
#endif
}

/**
 * @brief Send a pb_cfg_law message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_cfg_law_send_struct(mavlink_channel_t chan, const mavlink_pb_cfg_law_t* pb_cfg_law)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_cfg_law_send(chan, pb_cfg_law->kc, pb_cfg_law->k, pb_cfg_law->delta, pb_cfg_law->speed, pb_cfg_law->u_max, pb_cfg_law->mission_id);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_LAW, (const char *)pb_cfg_law, MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_CFG_LAW_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_cfg_law_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  float kc, float k, float delta, float speed, float u_max, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_float(buf, 0, kc);
    _mav_put_float(buf, 4, k);
    _mav_put_float(buf, 8, delta);
    _mav_put_float(buf, 12, speed);
    _mav_put_float(buf, 16, u_max);
    _mav_put_uint16_t(buf, 20, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_LAW, buf, MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_CRC);
#else
    mavlink_pb_cfg_law_t *packet = (mavlink_pb_cfg_law_t *)msgbuf;
    packet->kc = kc;
    packet->k = k;
    packet->delta = delta;
    packet->speed = speed;
    packet->u_max = u_max;
    packet->mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_LAW, (const char *)packet, MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_LEN, MAVLINK_MSG_ID_PB_CFG_LAW_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_CFG_LAW UNPACKING


/**
 * @brief Get field kc from pb_cfg_law message
 *
 * @return [m] Barrier gain Kc.
 */
static inline float mavlink_msg_pb_cfg_law_get_kc(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  0);
}

/**
 * @brief Get field k from pb_cfg_law message
 *
 * @return  Phase coupling gain K (> 0 balances, < 0 synchronises).
 */
static inline float mavlink_msg_pb_cfg_law_get_k(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  4);
}

/**
 * @brief Get field delta from pb_cfg_law message
 *
 * @return [m] Tube half-width.
 */
static inline float mavlink_msg_pb_cfg_law_get_delta(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  8);
}

/**
 * @brief Get field speed from pb_cfg_law message
 *
 * @return [m/s] Forward speed v.
 */
static inline float mavlink_msg_pb_cfg_law_get_speed(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  12);
}

/**
 * @brief Get field u_max from pb_cfg_law message
 *
 * @return [rad/s] Turn-rate limit (ground fills the default 1.5 v kappa_max).
 */
static inline float mavlink_msg_pb_cfg_law_get_u_max(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  16);
}

/**
 * @brief Get field mission_id from pb_cfg_law message
 *
 * @return  Mission this part belongs to (nonzero).
 */
static inline uint16_t mavlink_msg_pb_cfg_law_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  20);
}

/**
 * @brief Decode a pb_cfg_law message into a struct
 *
 * @param msg The message to decode
 * @param pb_cfg_law C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_cfg_law_decode(const mavlink_message_t* msg, mavlink_pb_cfg_law_t* pb_cfg_law)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_cfg_law->kc = mavlink_msg_pb_cfg_law_get_kc(msg);
    pb_cfg_law->k = mavlink_msg_pb_cfg_law_get_k(msg);
    pb_cfg_law->delta = mavlink_msg_pb_cfg_law_get_delta(msg);
    pb_cfg_law->speed = mavlink_msg_pb_cfg_law_get_speed(msg);
    pb_cfg_law->u_max = mavlink_msg_pb_cfg_law_get_u_max(msg);
    pb_cfg_law->mission_id = mavlink_msg_pb_cfg_law_get_mission_id(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_CFG_LAW_LEN? msg->len : MAVLINK_MSG_ID_PB_CFG_LAW_LEN;
        memset(pb_cfg_law, 0, MAVLINK_MSG_ID_PB_CFG_LAW_LEN);
    memcpy(pb_cfg_law, _MAV_PAYLOAD(msg), len);
#endif
}
