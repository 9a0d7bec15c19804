/**
 * @file app_channel.h
 * Declarations of src/modules/interface/app_channel.h (crazyflie-firmware
 * 2026.08): CRTP port 13, channel 2, 30-byte packets.
 */
#ifndef PB_HOST_APP_CHANNEL_H
#define PB_HOST_APP_CHANNEL_H

#include <stdbool.h>
#include <stddef.h>

#define APPCHANNEL_WAIT_FOREVER (-1)
#define APPCHANNEL_MTU (30)

void appchannelSendDataPacketBlock(void* data, size_t length);
int appchannelSendDataPacket(void* data, size_t length);
size_t appchannelReceiveDataPacket(void* buffer, size_t max_length, int timeout_ms);
bool appchannelHasOverflowOccurred();

#endif /* PB_HOST_APP_CHANNEL_H */
