#pragma once
// MESSAGE PB_CFG_SAFETY PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_CFG_SAFETY 13


typedef struct __mavlink_pb_cfg_safety_t {
 int16_t arena_min_x; /*< [mm] Arena box minimum, world frame.*/
 int16_t arena_min_y; /*< [mm] Arena box minimum.*/
 int16_t arena_min_z; /*< [mm] Arena box minimum.*/
 int16_t arena_max_x; /*< [mm] Arena box maximum (> minimum).*/
 int16_t arena_max_y; /*< [mm] Arena box maximum.*/
 int16_t arena_max_z; /*< [mm] Arena box maximum.*/
 uint16_t mission_id; /*<  Mission this part belongs to (nonzero).*/
 uint16_t mocap_timeout_ms; /*< [ms] Failsafe when the last MoCap pose is older (> 0).*/
 uint16_t heartbeat_timeout_ms; /*< [ms] Failsafe when the last ground heartbeat is older (> 0).*/
 uint16_t tube_margin_mm; /*< [mm] Tube margin in mm (a length, not a fraction of delta): a drone in RUN lands when |e| reaches delta plus this margin.*/
 uint16_t battery_min_mv; /*< [mV] Refuse takeoff / land below this voltage.*/
} mavlink_pb_cfg_safety_t;

#define MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN 22
#define MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN 22
#define MAVLINK_MSG_ID_13_LEN 22
#define MAVLINK_MSG_ID_13_MIN_LEN 22

#define MAVLINK_MSG_ID_PB_CFG_SAFETY_CRC 141
#define MAVLINK_MSG_ID_13_CRC 141



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_CFG_SAFETY { \
    13, \
    "PB_CFG_SAFETY", \
    11, \
    {  { "arena_min_x", NULL, MAVLINK_TYPE_INT16_T, 0, 0, offsetof(mavlink_pb_cfg_safety_t, arena_min_x) }, \
         { "arena_min_y", NULL, MAVLINK_TYPE_INT16_T, 0, 2, offsetof(mavlink_pb_cfg_safety_t, arena_min_y) }, \
         { "arena_min_z", NULL, MAVLINK_TYPE_INT16_T, 0, 4, offsetof(mavlink_pb_cfg_safety_t, arena_min_z) }, \
         { "arena_max_x", NULL, MAVLINK_TYPE_INT16_T, 0, 6, offsetof(mavlink_pb_cfg_safety_t, arena_max_x) }, \
         { "arena_max_y", NULL, MAVLINK_TYPE_INT16_T, 0, 8, offsetof(mavlink_pb_cfg_safety_t, arena_max_y) }, \
         { "arena_max_z", NULL, MAVLINK_TYPE_INT16_T, 0, 10, offsetof(mavlink_pb_cfg_safety_t, arena_max_z) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_pb_cfg_safety_t, mission_id) }, \
         { "mocap_timeout_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 14, offsetof(mavlink_pb_cfg_safety_t, mocap_timeout_ms) }, \
         { "heartbeat_timeout_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 16, offsetof(mavlink_pb_cfg_safety_t, heartbeat_timeout_ms) }, \
         { "tube_margin_mm", NULL, MAVLINK_TYPE_UINT16_T, 0, 18, offsetof(mavlink_pb_cfg_safety_t, tube_margin_mm) }, \
         { "battery_min_mv", NULL, MAVLINK_TYPE_UINT16_T, 0, 20, offsetof(mavlink_pb_cfg_safety_t, battery_min_mv) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_CFG_SAFETY { \
    "PB_CFG_SAFETY", \
    11, \
    {  { "arena_min_x", NULL, MAVLINK_TYPE_INT16_T, 0, 0, offsetof(mavlink_pb_cfg_safety_t, arena_min_x) }, \
         { "arena_min_y", NULL, MAVLINK_TYPE_INT16_T, 0, 2, offsetof(mavlink_pb_cfg_safety_t, arena_min_y) }, \
         { "arena_min_z", NULL, MAVLINK_TYPE_INT16_T, 0, 4, offsetof(mavlink_pb_cfg_safety_t, arena_min_z) }, \
         { "arena_max_x", NULL, MAVLINK_TYPE_INT16_T, 0, 6, offsetof(mavlink_pb_cfg_safety_t, arena_max_x) }, \
         { "arena_max_y", NULL, MAVLINK_TYPE_INT16_T, 0, 8, offsetof(mavlink_pb_cfg_safety_t, arena_max_y) }, \
         { "arena_max_z", NULL, MAVLINK_TYPE_INT16_T, 0, 10, offsetof(mavlink_pb_cfg_safety_t, arena_max_z) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 12, offsetof(mavlink_pb_cfg_safety_t, mission_id) }, \
         { "mocap_timeout_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 14, offsetof(mavlink_pb_cfg_safety_t, mocap_timeout_ms) }, \
         { "heartbeat_timeout_ms", NULL, MAVLINK_TYPE_UINT16_T, 0, 16, offsetof(mavlink_pb_cfg_safety_t, heartbeat_timeout_ms) }, \
         { "tube_margin_mm", NULL, MAVLINK_TYPE_UINT16_T, 0, 18, offsetof(mavlink_pb_cfg_safety_t, tube_margin_mm) }, \
         { "battery_min_mv", NULL, MAVLINK_TYPE_UINT16_T, 0, 20, offsetof(mavlink_pb_cfg_safety_t, battery_min_mv) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_cfg_safety message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param arena_min_x [mm] Arena box minimum, world frame.
 * @param arena_min_y [mm] Arena box minimum.
 * @param arena_min_z [mm] Arena box minimum.
 * @param arena_max_x [mm] Arena box maximum (> minimum).
 * @param arena_max_y [mm] Arena box maximum.
 * @param arena_max_z [mm] Arena box maximum.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param mocap_timeout_ms [ms] Failsafe when the last MoCap pose is older (> 0).
 * @param heartbeat_timeout_ms [ms] Failsafe when the last ground heartbeat is older (> 0).
 * @param tube_margin_mm [mm] Tube margin in mm (a length, not a fraction of delta): a drone in RUN lands when |e| reaches delta plus this margin.
 * @param battery_min_mv [mV] Refuse takeoff / land below this voltage.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               int16_t arena_min_x, int16_t arena_min_y, int16_t arena_min_z, int16_t arena_max_x, int16_t arena_max_y, int16_t arena_max_z, uint16_t mission_id, uint16_t mocap_timeout_ms, uint16_t heartbeat_timeout_ms, uint16_t tube_margin_mm, uint16_t battery_min_mv)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN];
    _mav_put_int16_t(buf, 0, arena_min_x);
    _mav_put_int16_t(buf, 2, arena_min_y);
    _mav_put_int16_t(buf, 4, arena_min_z);
    _mav_put_int16_t(buf, 6, arena_max_x);
    _mav_put_int16_t(buf, 8, arena_max_y);
    _mav_put_int16_t(buf, 10, arena_max_z);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, mocap_timeout_ms);
    _mav_put_uint16_t(buf, 16, heartbeat_timeout_ms);
    _mav_put_uint16_t(buf, 18, tube_margin_mm);
    _mav_put_uint16_t(buf, 20, battery_min_mv);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN);
#else
    mavlink_pb_cfg_safety_t packet;
    packet.arena_min_x = arena_min_x;
    packet.arena_min_y = arena_min_y;
    packet.arena_min_z = arena_min_z;
    packet.arena_max_x = arena_max_x;
    packet.arena_max_y = arena_max_y;
    packet.arena_max_z = arena_max_z;
    packet.mission_id = mission_id;
    packet.mocap_timeout_ms = mocap_timeout_ms;
    packet.heartbeat_timeout_ms = heartbeat_timeout_ms;
    packet.tube_margin_mm = tube_margin_mm;
    packet.battery_min_mv = battery_min_mv;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_SAFETY;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_CRC);
}

/**
 * @brief Pack a pb_cfg_safety message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param arena_min_x [mm] Arena box minimum, world frame.
 * @param arena_min_y [mm] Arena box minimum.
 * @param arena_min_z [mm] Arena box minimum.
 * @param arena_max_x [mm] Arena box maximum (> minimum).
 * @param arena_max_y [mm] Arena box maximum.
 * @param arena_max_z [mm] Arena box maximum.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param mocap_timeout_ms [ms] Failsafe when the last MoCap pose is older (> 0).
 * @param heartbeat_timeout_ms [ms] Failsafe when the last ground heartbeat is older (> 0).
 * @param tube_margin_mm [mm] Tube margin in mm (a length, not a fraction of delta): a drone in RUN lands when |e| reaches delta plus this margin.
 * @param battery_min_mv [mV] Refuse takeoff / land below this voltage.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               int16_t arena_min_x, int16_t arena_min_y, int16_t arena_min_z, int16_t arena_max_x, int16_t arena_max_y, int16_t arena_max_z, uint16_t mission_id, uint16_t mocap_timeout_ms, uint16_t heartbeat_timeout_ms, uint16_t tube_margin_mm, uint16_t battery_min_mv)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN];
    _mav_put_int16_t(buf, 0, arena_min_x);
    _mav_put_int16_t(buf, 2, arena_min_y);
    _mav_put_int16_t(buf, 4, arena_min_z);
    _mav_put_int16_t(buf, 6, arena_max_x);
    _mav_put_int16_t(buf, 8, arena_max_y);
    _mav_put_int16_t(buf, 10, arena_max_z);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, mocap_timeout_ms);
    _mav_put_uint16_t(buf, 16, heartbeat_timeout_ms);
    _mav_put_uint16_t(buf, 18, tube_margin_mm);
    _mav_put_uint16_t(buf, 20, battery_min_mv);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN);
#else
    mavlink_pb_cfg_safety_t packet;
    packet.arena_min_x = arena_min_x;
    packet.arena_min_y = arena_min_y;
    packet.arena_min_z = arena_min_z;
    packet.arena_max_x = arena_max_x;
    packet.arena_max_y = arena_max_y;
    packet.arena_max_z = arena_max_z;
    packet.mission_id = mission_id;
    packet.mocap_timeout_ms = mocap_timeout_ms;
    packet.heartbeat_timeout_ms = heartbeat_timeout_ms;
    packet.tube_margin_mm = tube_margin_mm;
    packet.battery_min_mv = battery_min_mv;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_SAFETY;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN);
#endif
}

/**
 * @brief Pack a pb_cfg_safety message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param arena_min_x [mm] Arena box minimum, world frame.
 * @param arena_min_y [mm] Arena box minimum.
 * @param arena_min_z [mm] Arena box minimum.
 * @param arena_max_x [mm] Arena box maximum (> minimum).
 * @param arena_max_y [mm] Arena box maximum.
 * @param arena_max_z [mm] Arena box maximum.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param mocap_timeout_ms [ms] Failsafe when the last MoCap pose is older (> 0).
 * @param heartbeat_timeout_ms [ms] Failsafe when the last ground heartbeat is older (> 0).
 * @param tube_margin_mm [mm] Tube margin in mm (a length, not a fraction of delta): a drone in RUN lands when |e| reaches delta plus this margin.
 * @param battery_min_mv [mV] Refuse takeoff / land below this voltage.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   int16_t arena_min_x,int16_t arena_min_y,int16_t arena_min_z,int16_t arena_max_x,int16_t arena_max_y,int16_t arena_max_z,uint16_t mission_id,uint16_t mocap_timeout_ms,uint16_t heartbeat_timeout_ms,uint16_t tube_margin_mm,uint16_t battery_min_mv)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN];
    _mav_put_int16_t(buf, 0, arena_min_x);
    _mav_put_int16_t(buf, 2, arena_min_y);
    _mav_put_int16_t(buf, 4, arena_min_z);
    _mav_put_int16_t(buf, 6, arena_max_x);
    _mav_put_int16_t(buf, 8, arena_max_y);
    _mav_put_int16_t(buf, 10, arena_max_z);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, mocap_timeout_ms);
    _mav_put_uint16_t(buf, 16, heartbeat_timeout_ms);
    _mav_put_uint16_t(buf, 18, tube_margin_mm);
    _mav_put_uint16_t(buf, 20, battery_min_mv);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN);
#else
    mavlink_pb_cfg_safety_t packet;
    packet.arena_min_x = arena_min_x;
    packet.arena_min_y = arena_min_y;
    packet.arena_min_z = arena_min_z;
    packet.arena_max_x = arena_max_x;
    packet.arena_max_y = arena_max_y;
    packet.arena_max_z = arena_max_z;
    packet.mission_id = mission_id;
    packet.mocap_timeout_ms = mocap_timeout_ms;
    packet.heartbeat_timeout_ms = heartbeat_timeout_ms;
    packet.tube_margin_mm = tube_margin_mm;
    packet.battery_min_mv = battery_min_mv;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_SAFETY;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_CRC);
}

/**
 * @brief Encode a pb_cfg_safety struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_safety C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_cfg_safety_t* pb_cfg_safety)
{
    return mavlink_msg_pb_cfg_safety_pack(system_id, component_id, msg, pb_cfg_safety->arena_min_x, pb_cfg_safety->arena_min_y, pb_cfg_safety->arena_min_z, pb_cfg_safety->arena_max_x, pb_cfg_safety->arena_max_y, pb_cfg_safety->arena_max_z, pb_cfg_safety->mission_id, pb_cfg_safety->mocap_timeout_ms, pb_cfg_safety->heartbeat_timeout_ms, pb_cfg_safety->tube_margin_mm, pb_cfg_safety->battery_min_mv);
}

/**
 * @brief Encode a pb_cfg_safety struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_safety C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_cfg_safety_t* pb_cfg_safety)
{
    return mavlink_msg_pb_cfg_safety_pack_chan(system_id, component_id, chan, msg, pb_cfg_safety->arena_min_x, pb_cfg_safety->arena_min_y, pb_cfg_safety->arena_min_z, pb_cfg_safety->arena_max_x, pb_cfg_safety->arena_max_y, pb_cfg_safety->arena_max_z, pb_cfg_safety->mission_id, pb_cfg_safety->mocap_timeout_ms, pb_cfg_safety->heartbeat_timeout_ms, pb_cfg_safety->tube_margin_mm, pb_cfg_safety->battery_min_mv);
}

/**
 * @brief Encode a pb_cfg_safety struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_safety C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_cfg_safety_t* pb_cfg_safety)
{
    return mavlink_msg_pb_cfg_safety_pack_status(system_id, component_id, _status, msg,  pb_cfg_safety->arena_min_x, pb_cfg_safety->arena_min_y, pb_cfg_safety->arena_min_z, pb_cfg_safety->arena_max_x, pb_cfg_safety->arena_max_y, pb_cfg_safety->arena_max_z, pb_cfg_safety->mission_id, pb_cfg_safety->mocap_timeout_ms, pb_cfg_safety->heartbeat_timeout_ms, pb_cfg_safety->tube_margin_mm, pb_cfg_safety->battery_min_mv);
}

/**
 * @brief Send a pb_cfg_safety message
 * @param chan MAVLink channel to send the message
 *
 * @param arena_min_x [mm] Arena box minimum, world frame.
 * @param arena_min_y [mm] Arena box minimum.
 * @param arena_min_z [mm] Arena box minimum.
 * @param arena_max_x [mm] Arena box maximum (> minimum).
 * @param arena_max_y [mm] Arena box maximum.
 * @param arena_max_z [mm] Arena box maximum.
 * @param mission_id  Mission this part belongs to (nonzero).
 * @param mocap_timeout_ms [ms] Failsafe when the last MoCap pose is older (> 0).
 * @param heartbeat_timeout_ms [ms] Failsafe when the last ground heartbeat is older (> 0).
 * @param tube_margin_mm [mm] Tube margin in mm (a length, not a fraction of delta): a drone in RUN lands when |e| reaches delta plus this margin.
 * @param battery_min_mv [mV] Refuse takeoff / land below this voltage.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_cfg_safety_send(mavlink_channel_t chan, int16_t arena_min_x, int16_t arena_min_y, int16_t arena_min_z, int16_t arena_max_x, int16_t arena_max_y, int16_t arena_max_z, uint16_t mission_id, uint16_t mocap_timeout_ms, uint16_t heartbeat_timeout_ms, uint16_t tube_margin_mm, uint16_t battery_min_mv)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN];
    _mav_put_int16_t(buf, 0, arena_min_x);
    _mav_put_int16_t(buf, 2, arena_min_y);
    _mav_put_int16_t(buf, 4, arena_min_z);
    _mav_put_int16_t(buf, 6, arena_max_x);
    _mav_put_int16_t(buf, 8, arena_max_y);
    _mav_put_int16_t(buf, 10, arena_max_z);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, mocap_timeout_ms);
    _mav_put_uint16_t(buf, 16, heartbeat_timeout_ms);
    _mav_put_uint16_t(buf, 18, tube_margin_mm);
    _mav_put_uint16_t(buf, 20, battery_min_mv);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_SAFETY, buf, MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_CRC);
#else
    mavlink_pb_cfg_safety_t packet;
    packet.arena_min_x = arena_min_x;
    packet.arena_min_y = arena_min_y;
    packet.arena_min_z = arena_min_z;
    packet.arena_max_x = arena_max_x;
    packet.arena_max_y = arena_max_y;
    packet.arena_max_z = arena_max_z;
    packet.mission_id = mission_id;
    packet.mocap_timeout_ms = mocap_timeout_ms;
    packet.heartbeat_timeout_ms = heartbeat_timeout_ms;
    packet.tube_margin_mm = tube_margin_mm;
    packet.battery_min_mv = battery_min_mv;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_SAFETY, (const char *)&packet, MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_CRC);
#endif
}

/**
 * @brief Send a pb_cfg_safety message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_cfg_safety_send_struct(mavlink_channel_t chan, const mavlink_pb_cfg_safety_t* pb_cfg_safety)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_cfg_safety_send(chan, pb_cfg_safety->arena_min_x, pb_cfg_safety->arena_min_y, pb_cfg_safety->arena_min_z, pb_cfg_safety->arena_max_x, pb_cfg_safety->arena_max_y, pb_cfg_safety->arena_max_z, pb_cfg_safety->mission_id, pb_cfg_safety->mocap_timeout_ms, pb_cfg_safety->heartbeat_timeout_ms, pb_cfg_safety->tube_margin_mm, pb_cfg_safety->battery_min_mv);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_SAFETY, (const char *)pb_cfg_safety, MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_cfg_safety_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  int16_t arena_min_x, int16_t arena_min_y, int16_t arena_min_z, int16_t arena_max_x, int16_t arena_max_y, int16_t arena_max_z, uint16_t mission_id, uint16_t mocap_timeout_ms, uint16_t heartbeat_timeout_ms, uint16_t tube_margin_mm, uint16_t battery_min_mv)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_int16_t(buf, 0, arena_min_x);
    _mav_put_int16_t(buf, 2, arena_min_y);
    _mav_put_int16_t(buf, 4, arena_min_z);
    _mav_put_int16_t(buf, 6, arena_max_x);
    _mav_put_int16_t(buf, 8, arena_max_y);
    _mav_put_int16_t(buf, 10, arena_max_z);
    _mav_put_uint16_t(buf, 12, mission_id);
    _mav_put_uint16_t(buf, 14, mocap_timeout_ms);
    _mav_put_uint16_t(buf, 16, heartbeat_timeout_ms);
    _mav_put_uint16_t(buf, 18, tube_margin_mm);
    _mav_put_uint16_t(buf, 20, battery_min_mv);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_SAFETY, buf, MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_CRC);
#else
    mavlink_pb_cfg_safety_t *packet = (mavlink_pb_cfg_safety_t *)msgbuf;
    packet->arena_min_x = arena_min_x;
    packet->arena_min_y = arena_min_y;
    packet->arena_min_z = arena_min_z;
    packet->arena_max_x = arena_max_x;
    packet->arena_max_y = arena_max_y;
    packet->arena_max_z = arena_max_z;
    packet->mission_id = mission_id;
    packet->mocap_timeout_ms = mocap_timeout_ms;
    packet->heartbeat_timeout_ms = heartbeat_timeout_ms;
    packet->tube_margin_mm = tube_margin_mm;
    packet->battery_min_mv = battery_min_mv;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_SAFETY, (const char *)packet, MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN, MAVLINK_MSG_ID_PB_CFG_SAFETY_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_CFG_SAFETY UNPACKING


/**
 * @brief Get field arena_min_x from pb_cfg_safety message
 *
 * @return [mm] Arena box minimum, world frame.
 */
static inline int16_t mavlink_msg_pb_cfg_safety_get_arena_min_x(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  0);
}

/**
 * @brief Get field arena_min_y from pb_cfg_safety message
 *
 * @return [mm] Arena box minimum.
 */
static inline int16_t mavlink_msg_pb_cfg_safety_get_arena_min_y(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  2);
}

/**
 * @brief Get field arena_min_z from pb_cfg_safety message
 *
 * @return [mm] Arena box minimum.
 */
static inline int16_t mavlink_msg_pb_cfg_safety_get_arena_min_z(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  4);
}

/**
 * @brief Get field arena_max_x from pb_cfg_safety message
 *
 * @return [mm] Arena box maximum (> minimum).
 */
static inline int16_t mavlink_msg_pb_cfg_safety_get_arena_max_x(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  6);
}

/**
 * @brief Get field arena_max_y from pb_cfg_safety message
 *
 * @return [mm] Arena box maximum.
 */
static inline int16_t mavlink_msg_pb_cfg_safety_get_arena_max_y(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  8);
}

/**
 * @brief Get field arena_max_z from pb_cfg_safety message
 *
 * @return [mm] Arena box maximum.
 */
static inline int16_t mavlink_msg_pb_cfg_safety_get_arena_max_z(const mavlink_message_t* msg)
{
    return _MAV_RETURN_int16_t(msg,  10);
}

/**
 * @brief Get field mission_id from pb_cfg_safety message
 *
 * @return  Mission this part belongs to (nonzero).
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  12);
}

/**
 * @brief Get field mocap_timeout_ms from pb_cfg_safety message
 *
 * @return [ms] Failsafe when the last MoCap pose is older (> 0).
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_get_mocap_timeout_ms(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  14);
}

/**
 * @brief Get field heartbeat_timeout_ms from pb_cfg_safety message
 *
 * @return [ms] Failsafe when the last ground heartbeat is older (> 0).
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_get_heartbeat_timeout_ms(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  16);
}

/**
 * @brief Get field tube_margin_mm from pb_cfg_safety message
 *
 * @return [mm] Tube margin in mm (a length, not a fraction of delta): a drone in RUN lands when |e| reaches delta plus this margin.
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_get_tube_margin_mm(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  18);
}

/**
 * @brief Get field battery_min_mv from pb_cfg_safety message
 *
 * @return [mV] Refuse takeoff / land below this voltage.
 */
static inline uint16_t mavlink_msg_pb_cfg_safety_get_battery_min_mv(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  20);
}

/**
 * @brief Decode a pb_cfg_safety message into a struct
 *
 * @param msg The message to decode
 * @param pb_cfg_safety C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_cfg_safety_decode(const mavlink_message_t* msg, mavlink_pb_cfg_safety_t* pb_cfg_safety)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_cfg_safety->arena_min_x = mavlink_msg_pb_cfg_safety_get_arena_min_x(msg);
    pb_cfg_safety->arena_min_y = mavlink_msg_pb_cfg_safety_get_arena_min_y(msg);
    pb_cfg_safety->arena_min_z = mavlink_msg_pb_cfg_safety_get_arena_min_z(msg);
    pb_cfg_safety->arena_max_x = mavlink_msg_pb_cfg_safety_get_arena_max_x(msg);
    pb_cfg_safety->arena_max_y = mavlink_msg_pb_cfg_safety_get_arena_max_y(msg);
    pb_cfg_safety->arena_max_z = mavlink_msg_pb_cfg_safety_get_arena_max_z(msg);
    pb_cfg_safety->mission_id = mavlink_msg_pb_cfg_safety_get_mission_id(msg);
    pb_cfg_safety->mocap_timeout_ms = mavlink_msg_pb_cfg_safety_get_mocap_timeout_ms(msg);
    pb_cfg_safety->heartbeat_timeout_ms = mavlink_msg_pb_cfg_safety_get_heartbeat_timeout_ms(msg);
    pb_cfg_safety->tube_margin_mm = mavlink_msg_pb_cfg_safety_get_tube_margin_mm(msg);
    pb_cfg_safety->battery_min_mv = mavlink_msg_pb_cfg_safety_get_battery_min_mv(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN? msg->len : MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN;
        memset(pb_cfg_safety, 0, MAVLINK_MSG_ID_PB_CFG_SAFETY_LEN);
    memcpy(pb_cfg_safety, _MAV_PAYLOAD(msg), len);
#endif
}
