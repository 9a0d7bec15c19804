/**
 * @file radiolink.h
 * The P2P part of src/hal/interface/radiolink.h (crazyflie-firmware 2026.08).
 */
#ifndef PB_HOST_RADIOLINK_H
#define PB_HOST_RADIOLINK_H

#include <stdbool.h>
#include <stdint.h>

#define P2P_MAX_DATA_SIZE 60

typedef struct _P2PPacket {
  uint8_t size;
  uint8_t rssi;
  union {
    struct {
      uint8_t port;
      uint8_t data[P2P_MAX_DATA_SIZE];
    };
    uint8_t raw[P2P_MAX_DATA_SIZE + 1];
  };
} __attribute__((packed)) P2PPacket;

typedef void (*P2PCallback)(P2PPacket*);

bool radiolinkSendP2PPacketBroadcast(P2PPacket* p2pp);
void p2pRegisterCB(P2PCallback cb);

#endif /* PB_HOST_RADIOLINK_H */
