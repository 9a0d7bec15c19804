#pragma once
// MESSAGE PB_CFG_COMMIT PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_PB_CFG_COMMIT 15


typedef struct __mavlink_pb_cfg_commit_t {
 uint32_t config_crc; /*<  CRC-32 (zlib) of the seven part payloads in part order.*/
 uint16_t mission_id; /*<  Mission to commit (nonzero).*/
} mavlink_pb_cfg_commit_t;

#define MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN 6
#define MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN 6
#define MAVLINK_MSG_ID_15_LEN 6
#define MAVLINK_MSG_ID_15_MIN_LEN 6

#define MAVLINK_MSG_ID_PB_CFG_COMMIT_CRC 80
#define MAVLINK_MSG_ID_15_CRC 80



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_PB_CFG_COMMIT { \
    15, \
    "PB_CFG_COMMIT", \
    2, \
    {  { "config_crc", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_pb_cfg_commit_t, config_crc) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_pb_cfg_commit_t, mission_id) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_PB_CFG_COMMIT { \
    "PB_CFG_COMMIT", \
    2, \
    {  { "config_crc", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_pb_cfg_commit_t, config_crc) }, \
         { "mission_id", NULL, MAVLINK_TYPE_UINT16_T, 0, 4, offsetof(mavlink_pb_cfg_commit_t, mission_id) }, \
         } \
}
#endif

/**
 * @brief Pack a pb_cfg_commit message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param config_crc  CRC-32 (zlib) of the seven part payloads in part order.
 * @param mission_id  Mission to commit (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_commit_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint32_t config_crc, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN];
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN);
#else
    mavlink_pb_cfg_commit_t packet;
    packet.config_crc = config_crc;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_COMMIT;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_CRC);
}

/**
 * @brief Pack a pb_cfg_commit message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param config_crc  CRC-32 (zlib) of the seven part payloads in part order.
 * @param mission_id  Mission to commit (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_commit_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint32_t config_crc, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN];
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN);
#else
    mavlink_pb_cfg_commit_t packet;
    packet.config_crc = config_crc;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_COMMIT;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN);
#endif
}

/**
 * @brief Pack a pb_cfg_commit message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param config_crc  CRC-32 (zlib) of the seven part payloads in part order.
 * @param mission_id  Mission to commit (nonzero).
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_pb_cfg_commit_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint32_t config_crc,uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN];
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN);
#else
    mavlink_pb_cfg_commit_t packet;
    packet.config_crc = config_crc;
    packet.mission_id = mission_id;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_PB_CFG_COMMIT;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_CRC);
}

/**
 * @brief Encode a pb_cfg_commit struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_commit C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_commit_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_pb_cfg_commit_t* pb_cfg_commit)
{
    return mavlink_msg_pb_cfg_commit_pack(system_id, component_id, msg, pb_cfg_commit->config_crc, pb_cfg_commit->mission_id);
}

/**
 * @brief Encode a pb_cfg_commit struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_commit C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_commit_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_pb_cfg_commit_t* pb_cfg_commit)
{
    return mavlink_msg_pb_cfg_commit_pack_chan(system_id, component_id, chan, msg, pb_cfg_commit->config_crc, pb_cfg_commit->mission_id);
}

/**
 * @brief Encode a pb_cfg_commit struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param pb_cfg_commit C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_pb_cfg_commit_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_pb_cfg_commit_t* pb_cfg_commit)
{
    return mavlink_msg_pb_cfg_commit_pack_status(system_id, component_id, _status, msg,  pb_cfg_commit->config_crc, pb_cfg_commit->mission_id);
}

/**
 * @brief Send a pb_cfg_commit message
 * @param chan MAVLink channel to send the message
 *
 * @param config_crc  CRC-32 (zlib) of the seven part payloads in part order.
 * @param mission_id  Mission to commit (nonzero).
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_pb_cfg_commit_send(mavlink_channel_t chan, uint32_t config_crc, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN];
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_COMMIT, buf, MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_CRC);
#else
    mavlink_pb_cfg_commit_t packet;
    packet.config_crc = config_crc;
    packet.mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_COMMIT, (const char *)&packet, MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_CRC);
#endif
}

/**
 * @brief Send a pb_cfg_commit message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_pb_cfg_commit_send_struct(mavlink_channel_t chan, const mavlink_pb_cfg_commit_t* pb_cfg_commit)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_pb_cfg_commit_send(chan, pb_cfg_commit->config_crc, pb_cfg_commit->mission_id);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_COMMIT, (const char *)pb_cfg_commit, MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_CRC);
#endif
}

#if MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_pb_cfg_commit_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint32_t config_crc, uint16_t mission_id)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint32_t(buf, 0, config_crc);
    _mav_put_uint16_t(buf, 4, mission_id);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_COMMIT, buf, MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_CRC);
#else
    mavlink_pb_cfg_commit_t *packet = (mavlink_pb_cfg_commit_t *)msgbuf;
    packet->config_crc = config_crc;
    packet->mission_id = mission_id;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_PB_CFG_COMMIT, (const char *)packet, MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN, MAVLINK_MSG_ID_PB_CFG_COMMIT_CRC);
#endif
}
#endif

#endif

// MESSAGE PB_CFG_COMMIT UNPACKING


/**
 * @brief Get field config_crc from pb_cfg_commit message
 *
 * @return  CRC-32 (zlib) of the seven part payloads in part order.
 */
static inline uint32_t mavlink_msg_pb_cfg_commit_get_config_crc(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  0);
}

/**
 * @brief Get field mission_id from pb_cfg_commit message
 *
 * @return  Mission to commit (nonzero).
 */
static inline uint16_t mavlink_msg_pb_cfg_commit_get_mission_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint16_t(msg,  4);
}

/**
 * @brief Decode a pb_cfg_commit message into a struct
 *
 * @param msg The message to decode
 * @param pb_cfg_commit C-struct to decode the message contents into
 */
static inline void mavlink_msg_pb_cfg_commit_decode(const mavlink_message_t* msg, mavlink_pb_cfg_commit_t* pb_cfg_commit)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    pb_cfg_commit->config_crc = mavlink_msg_pb_cfg_commit_get_config_crc(msg);
    pb_cfg_commit->mission_id = mavlink_msg_pb_cfg_commit_get_mission_id(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN? msg->len : MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN;
        memset(pb_cfg_commit, 0, MAVLINK_MSG_ID_PB_CFG_COMMIT_LEN);
    memcpy(pb_cfg_commit, _MAV_PAYLOAD(msg), len);
#endif
}
