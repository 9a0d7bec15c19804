/** @file
 *    @brief MAVLink comm protocol testsuite generated from phasebal.xml
 *    @see https://mavlink.io/en/
 */
#pragma once
#ifndef PHASEBAL_TESTSUITE_H
#define PHASEBAL_TESTSUITE_H

#ifdef __cplusplus
extern "C" {
#endif

#ifndef MAVLINK_TEST_ALL
#define MAVLINK_TEST_ALL

static void mavlink_test_phasebal(uint8_t, uint8_t, mavlink_message_t *last_msg);

static void mavlink_test_all(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{

    mavlink_test_phasebal(system_id, component_id, last_msg);
}
#endif




static void mavlink_test_pb_hello(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_HELLO >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_hello_t packet_in = {
        5,72,139,206
    };
    mavlink_pb_hello_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.protocol_version = packet_in.protocol_version;
        packet1.peer_version = packet_in.peer_version;
        packet1.role = packet_in.role;
        packet1.result = packet_in.result;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_HELLO_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_HELLO_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_hello_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_hello_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_hello_pack(system_id, component_id, &msg , packet1.protocol_version , packet1.peer_version , packet1.role , packet1.result );
    mavlink_msg_pb_hello_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_hello_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.protocol_version , packet1.peer_version , packet1.role , packet1.result );
    mavlink_msg_pb_hello_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_hello_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_hello_send(MAVLINK_COMM_1 , packet1.protocol_version , packet1.peer_version , packet1.role , packet1.result );
    mavlink_msg_pb_hello_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_HELLO") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_HELLO) != NULL);
#endif
}

static void mavlink_test_pb_beacon(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_BEACON >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_beacon_t packet_in = {
        17.0,17443,151,218,29
    };
    mavlink_pb_beacon_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.curve_phase = packet_in.curve_phase;
        packet1.mission_id = packet_in.mission_id;
        packet1.sender = packet_in.sender;
        packet1.state = packet_in.state;
        packet1.flags = packet_in.flags;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_BEACON_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_BEACON_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_beacon_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_beacon_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_beacon_pack(system_id, component_id, &msg , packet1.curve_phase , packet1.mission_id , packet1.sender , packet1.state , packet1.flags );
    mavlink_msg_pb_beacon_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_beacon_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.curve_phase , packet1.mission_id , packet1.sender , packet1.state , packet1.flags );
    mavlink_msg_pb_beacon_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_beacon_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_beacon_send(MAVLINK_COMM_1 , packet1.curve_phase , packet1.mission_id , packet1.sender , packet1.state , packet1.flags );
    mavlink_msg_pb_beacon_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_BEACON") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_BEACON) != NULL);
#endif
}

static void mavlink_test_pb_command(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_COMMAND >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_command_t packet_in = {
        17235,139,206
    };
    mavlink_pb_command_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.mission_id = packet_in.mission_id;
        packet1.command = packet_in.command;
        packet1.protocol_version = packet_in.protocol_version;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_COMMAND_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_command_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_command_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_command_pack(system_id, component_id, &msg , packet1.mission_id , packet1.command , packet1.protocol_version );
    mavlink_msg_pb_command_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_command_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.mission_id , packet1.command , packet1.protocol_version );
    mavlink_msg_pb_command_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_command_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_command_send(MAVLINK_COMM_1 , packet1.mission_id , packet1.command , packet1.protocol_version );
    mavlink_msg_pb_command_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_COMMAND") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_COMMAND) != NULL);
#endif
}

static void mavlink_test_pb_command_ack(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_COMMAND_ACK >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_command_ack_t packet_in = {
        17235,139,206,17,84,151
    };
    mavlink_pb_command_ack_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.mission_id = packet_in.mission_id;
        packet1.command = packet_in.command;
        packet1.result = packet_in.result;
        packet1.detail = packet_in.detail;
        packet1.state = packet_in.state;
        packet1.command_seq = packet_in.command_seq;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_COMMAND_ACK_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_command_ack_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_command_ack_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_command_ack_pack(system_id, component_id, &msg , packet1.mission_id , packet1.command , packet1.result , packet1.detail , packet1.state , packet1.command_seq );
    mavlink_msg_pb_command_ack_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_command_ack_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.mission_id , packet1.command , packet1.result , packet1.detail , packet1.state , packet1.command_seq );
    mavlink_msg_pb_command_ack_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_command_ack_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_command_ack_send(MAVLINK_COMM_1 , packet1.mission_id , packet1.command , packet1.result , packet1.detail , packet1.state , packet1.command_seq );
    mavlink_msg_pb_command_ack_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_COMMAND_ACK") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_COMMAND_ACK) != NULL);
#endif
}

static void mavlink_test_pb_status(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_STATUS >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_status_t packet_in = {
        17.0,45.0,73.0,17859,17963,53,120,187,254,65,132
    };
    mavlink_pb_status_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.curve_phase = packet_in.curve_phase;
        packet1.u = packet_in.u;
        packet1.e_norm = packet_in.e_norm;
        packet1.mission_id = packet_in.mission_id;
        packet1.battery_mv = packet_in.battery_mv;
        packet1.state = packet_in.state;
        packet1.fresh_peers = packet_in.fresh_peers;
        packet1.beacon_loss = packet_in.beacon_loss;
        packet1.last_error = packet_in.last_error;
        packet1.flags = packet_in.flags;
        packet1.position = packet_in.position;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_STATUS_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_STATUS_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_status_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_status_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_status_pack(system_id, component_id, &msg , packet1.curve_phase , packet1.u , packet1.e_norm , packet1.mission_id , packet1.battery_mv , packet1.state , packet1.fresh_peers , packet1.beacon_loss , packet1.last_error , packet1.flags , packet1.position );
    mavlink_msg_pb_status_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_status_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.curve_phase , packet1.u , packet1.e_norm , packet1.mission_id , packet1.battery_mv , packet1.state , packet1.fresh_peers , packet1.beacon_loss , packet1.last_error , packet1.flags , packet1.position );
    mavlink_msg_pb_status_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_status_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_status_send(MAVLINK_COMM_1 , packet1.curve_phase , packet1.u , packet1.e_norm , packet1.mission_id , packet1.battery_mv , packet1.state , packet1.fresh_peers , packet1.beacon_loss , packet1.last_error , packet1.flags , packet1.position );
    mavlink_msg_pb_status_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_STATUS") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_STATUS) != NULL);
#endif
}

static void mavlink_test_pb_cfg_curve(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_CFG_CURVE >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_cfg_curve_t packet_in = {
        17.0,45.0,73.0,101.0,129.0,18275
    };
    mavlink_pb_cfg_curve_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.a = packet_in.a;
        packet1.b = packet_in.b;
        packet1.center_x = packet_in.center_x;
        packet1.center_y = packet_in.center_y;
        packet1.rotation = packet_in.rotation;
        packet1.mission_id = packet_in.mission_id;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_CFG_CURVE_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_curve_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_cfg_curve_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_curve_pack(system_id, component_id, &msg , packet1.a , packet1.b , packet1.center_x , packet1.center_y , packet1.rotation , packet1.mission_id );
    mavlink_msg_pb_cfg_curve_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_curve_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.a , packet1.b , packet1.center_x , packet1.center_y , packet1.rotation , packet1.mission_id );
    mavlink_msg_pb_cfg_curve_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_cfg_curve_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_curve_send(MAVLINK_COMM_1 , packet1.a , packet1.b , packet1.center_x , packet1.center_y , packet1.rotation , packet1.mission_id );
    mavlink_msg_pb_cfg_curve_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_CFG_CURVE") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_CFG_CURVE) != NULL);
#endif
}

static void mavlink_test_pb_cfg_law(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_CFG_LAW >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_cfg_law_t packet_in = {
        17.0,45.0,73.0,101.0,129.0,18275
    };
    mavlink_pb_cfg_law_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.kc = packet_in.kc;
        packet1.k = packet_in.k;
        packet1.delta = packet_in.delta;
        packet1.speed = packet_in.speed;
        packet1.u_max = packet_in.u_max;
        packet1.mission_id = packet_in.mission_id;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_CFG_LAW_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_law_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_cfg_law_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_law_pack(system_id, component_id, &msg , packet1.kc , packet1.k , packet1.delta , packet1.speed , packet1.u_max , packet1.mission_id );
    mavlink_msg_pb_cfg_law_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_law_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.kc , packet1.k , packet1.delta , packet1.speed , packet1.u_max , packet1.mission_id );
    mavlink_msg_pb_cfg_law_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_cfg_law_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_law_send(MAVLINK_COMM_1 , packet1.kc , packet1.k , packet1.delta , packet1.speed , packet1.u_max , packet1.mission_id );
    mavlink_msg_pb_cfg_law_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_CFG_LAW") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_CFG_LAW) != NULL);
#endif
}

static void mavlink_test_pb_cfg_flight(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_CFG_FLIGHT >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_cfg_flight_t packet_in = {
        17.0,45.0,73.0,17859,175,242,53,120,187,254,65
    };
    mavlink_pb_cfg_flight_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.height = packet_in.height;
        packet1.rate_hz = packet_in.rate_hz;
        packet1.peer_timeout_s = packet_in.peer_timeout_s;
        packet1.mission_id = packet_in.mission_id;
        packet1.curve_kind = packet_in.curve_kind;
        packet1.direction = packet_in.direction;
        packet1.n_agents = packet_in.n_agents;
        packet1.agent_index = packet_in.agent_index;
        packet1.harmonics = packet_in.harmonics;
        packet1.heading_mode = packet_in.heading_mode;
        packet1.sampled_correction = packet_in.sampled_correction;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_CFG_FLIGHT_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_flight_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_cfg_flight_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_flight_pack(system_id, component_id, &msg , packet1.height , packet1.rate_hz , packet1.peer_timeout_s , packet1.mission_id , packet1.curve_kind , packet1.direction , packet1.n_agents , packet1.agent_index , packet1.harmonics , packet1.heading_mode , packet1.sampled_correction );
    mavlink_msg_pb_cfg_flight_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_flight_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.height , packet1.rate_hz , packet1.peer_timeout_s , packet1.mission_id , packet1.curve_kind , packet1.direction , packet1.n_agents , packet1.agent_index , packet1.harmonics , packet1.heading_mode , packet1.sampled_correction );
    mavlink_msg_pb_cfg_flight_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_cfg_flight_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_flight_send(MAVLINK_COMM_1 , packet1.height , packet1.rate_hz , packet1.peer_timeout_s , packet1.mission_id , packet1.curve_kind , packet1.direction , packet1.n_agents , packet1.agent_index , packet1.harmonics , packet1.heading_mode , packet1.sampled_correction );
    mavlink_msg_pb_cfg_flight_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_CFG_FLIGHT") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_CFG_FLIGHT) != NULL);
#endif
}

static void mavlink_test_pb_cfg_safety(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_CFG_SAFETY >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_cfg_safety_t packet_in = {
        17235,17339,17443,17547,17651,17755,17859,17963,18067,18171,18275
    };
    mavlink_pb_cfg_safety_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.arena_min_x = packet_in.arena_min_x;
        packet1.arena_min_y = packet_in.arena_min_y;
        packet1.arena_min_z = packet_in.arena_min_z;
        packet1.arena_max_x = packet_in.arena_max_x;
        packet1.arena_max_y = packet_in.arena_max_y;
        packet1.arena_max_z = packet_in.arena_max_z;
        packet1.mission_id = packet_in.mission_id;
        packet1.mocap_timeout_ms = packet_in.mocap_timeout_ms;
        packet1.heartbeat_timeout_ms = packet_in.heartbeat_timeout_ms;
        packet1.tube_margin_mm = packet_in.tube_margin_mm;
        packet1.battery_min_mv = packet_in.battery_min_mv;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_CFG_SAFETY_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_safety_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_cfg_safety_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_safety_pack(system_id, component_id, &msg , packet1.arena_min_x , packet1.arena_min_y , packet1.arena_min_z , packet1.arena_max_x , packet1.arena_max_y , packet1.arena_max_z , packet1.mission_id , packet1.mocap_timeout_ms , packet1.heartbeat_timeout_ms , packet1.tube_margin_mm , packet1.battery_min_mv );
    mavlink_msg_pb_cfg_safety_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_safety_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.arena_min_x , packet1.arena_min_y , packet1.arena_min_z , packet1.arena_max_x , packet1.arena_max_y , packet1.arena_max_z , packet1.mission_id , packet1.mocap_timeout_ms , packet1.heartbeat_timeout_ms , packet1.tube_margin_mm , packet1.battery_min_mv );
    mavlink_msg_pb_cfg_safety_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_cfg_safety_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_safety_send(MAVLINK_COMM_1 , packet1.arena_min_x , packet1.arena_min_y , packet1.arena_min_z , packet1.arena_max_x , packet1.arena_max_y , packet1.arena_max_z , packet1.mission_id , packet1.mocap_timeout_ms , packet1.heartbeat_timeout_ms , packet1.tube_margin_mm , packet1.battery_min_mv );
    mavlink_msg_pb_cfg_safety_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_CFG_SAFETY") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_CFG_SAFETY) != NULL);
#endif
}

static void mavlink_test_pb_cfg_start(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_CFG_START >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_cfg_start_t packet_in = {
        17.0,45.0,73.0,17859
    };
    mavlink_pb_cfg_start_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.start_x = packet_in.start_x;
        packet1.start_y = packet_in.start_y;
        packet1.start_heading = packet_in.start_heading;
        packet1.mission_id = packet_in.mission_id;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_CFG_START_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_start_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_cfg_start_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_start_pack(system_id, component_id, &msg , packet1.start_x , packet1.start_y , packet1.start_heading , packet1.mission_id );
    mavlink_msg_pb_cfg_start_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_start_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.start_x , packet1.start_y , packet1.start_heading , packet1.mission_id );
    mavlink_msg_pb_cfg_start_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_cfg_start_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_start_send(MAVLINK_COMM_1 , packet1.start_x , packet1.start_y , packet1.start_heading , packet1.mission_id );
    mavlink_msg_pb_cfg_start_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_CFG_START") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_CFG_START) != NULL);
#endif
}

static void mavlink_test_pb_cfg_timing(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_CFG_TIMING >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_cfg_timing_t packet_in = {
        17.0,45.0,73.0,101.0,18067
    };
    mavlink_pb_cfg_timing_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.takeoff_s = packet_in.takeoff_s;
        packet1.land_s = packet_in.land_s;
        packet1.goto_speed = packet_in.goto_speed;
        packet1.run_limit_s = packet_in.run_limit_s;
        packet1.mission_id = packet_in.mission_id;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_CFG_TIMING_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_timing_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_cfg_timing_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_timing_pack(system_id, component_id, &msg , packet1.takeoff_s , packet1.land_s , packet1.goto_speed , packet1.run_limit_s , packet1.mission_id );
    mavlink_msg_pb_cfg_timing_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_timing_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.takeoff_s , packet1.land_s , packet1.goto_speed , packet1.run_limit_s , packet1.mission_id );
    mavlink_msg_pb_cfg_timing_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_cfg_timing_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_timing_send(MAVLINK_COMM_1 , packet1.takeoff_s , packet1.land_s , packet1.goto_speed , packet1.run_limit_s , packet1.mission_id );
    mavlink_msg_pb_cfg_timing_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_CFG_TIMING") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_CFG_TIMING) != NULL);
#endif
}

static void mavlink_test_pb_cfg_positioning(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_CFG_POSITIONING >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_cfg_positioning_t packet_in = {
        17235,17339,17443,151,218,29
    };
    mavlink_pb_cfg_positioning_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.std_max_mm = packet_in.std_max_mm;
        packet1.health_timeout_ms = packet_in.health_timeout_ms;
        packet1.mission_id = packet_in.mission_id;
        packet1.system = packet_in.system;
        packet1.ground_link = packet_in.ground_link;
        packet1.min_base_stations = packet_in.min_base_stations;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_CFG_POSITIONING_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_positioning_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_cfg_positioning_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_positioning_pack(system_id, component_id, &msg , packet1.std_max_mm , packet1.health_timeout_ms , packet1.mission_id , packet1.system , packet1.ground_link , packet1.min_base_stations );
    mavlink_msg_pb_cfg_positioning_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_positioning_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.std_max_mm , packet1.health_timeout_ms , packet1.mission_id , packet1.system , packet1.ground_link , packet1.min_base_stations );
    mavlink_msg_pb_cfg_positioning_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_cfg_positioning_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_positioning_send(MAVLINK_COMM_1 , packet1.std_max_mm , packet1.health_timeout_ms , packet1.mission_id , packet1.system , packet1.ground_link , packet1.min_base_stations );
    mavlink_msg_pb_cfg_positioning_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_CFG_POSITIONING") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_CFG_POSITIONING) != NULL);
#endif
}

static void mavlink_test_pb_cfg_commit(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_CFG_COMMIT >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_cfg_commit_t packet_in = {
        963497464,17443
    };
    mavlink_pb_cfg_commit_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.config_crc = packet_in.config_crc;
        packet1.mission_id = packet_in.mission_id;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_CFG_COMMIT_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_commit_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_cfg_commit_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_commit_pack(system_id, component_id, &msg , packet1.config_crc , packet1.mission_id );
    mavlink_msg_pb_cfg_commit_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_commit_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.config_crc , packet1.mission_id );
    mavlink_msg_pb_cfg_commit_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_cfg_commit_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_cfg_commit_send(MAVLINK_COMM_1 , packet1.config_crc , packet1.mission_id );
    mavlink_msg_pb_cfg_commit_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_CFG_COMMIT") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_CFG_COMMIT) != NULL);
#endif
}

static void mavlink_test_pb_config_ack(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_PB_CONFIG_ACK >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_pb_config_ack_t packet_in = {
        963497464,17443,151,218
    };
    mavlink_pb_config_ack_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.config_crc = packet_in.config_crc;
        packet1.mission_id = packet_in.mission_id;
        packet1.result = packet_in.result;
        packet1.detail = packet_in.detail;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_PB_CONFIG_ACK_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_config_ack_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_pb_config_ack_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_config_ack_pack(system_id, component_id, &msg , packet1.config_crc , packet1.mission_id , packet1.result , packet1.detail );
    mavlink_msg_pb_config_ack_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_config_ack_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.config_crc , packet1.mission_id , packet1.result , packet1.detail );
    mavlink_msg_pb_config_ack_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_pb_config_ack_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_pb_config_ack_send(MAVLINK_COMM_1 , packet1.config_crc , packet1.mission_id , packet1.result , packet1.detail );
    mavlink_msg_pb_config_ack_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("PB_CONFIG_ACK") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_PB_CONFIG_ACK) != NULL);
#endif
}

static void mavlink_test_phasebal(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
    mavlink_test_pb_hello(system_id, component_id, last_msg);
    mavlink_test_pb_beacon(system_id, component_id, last_msg);
    mavlink_test_pb_command(system_id, component_id, last_msg);
    mavlink_test_pb_command_ack(system_id, component_id, last_msg);
    mavlink_test_pb_status(system_id, component_id, last_msg);
    mavlink_test_pb_cfg_curve(system_id, component_id, last_msg);
    mavlink_test_pb_cfg_law(system_id, component_id, last_msg);
    mavlink_test_pb_cfg_flight(system_id, component_id, last_msg);
    mavlink_test_pb_cfg_safety(system_id, component_id, last_msg);
    mavlink_test_pb_cfg_start(system_id, component_id, last_msg);
    mavlink_test_pb_cfg_timing(system_id, component_id, last_msg);
    mavlink_test_pb_cfg_positioning(system_id, component_id, last_msg);
    mavlink_test_pb_cfg_commit(system_id, component_id, last_msg);
    mavlink_test_pb_config_ack(system_id, component_id, last_msg);
}

#ifdef __cplusplus
}
#endif // __cplusplus
#endif // PHASEBAL_TESTSUITE_H
