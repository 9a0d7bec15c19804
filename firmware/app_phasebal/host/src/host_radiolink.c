/**
 * @file host_radiolink.c
 * Host stand-in for the firmware's P2P radio (radiolink.c): broadcasts queue
 * for the simulation to carry to the other drones (pbHostP2PPop); packets the
 * simulation delivers reach the one registered callback at their tick, in the
 * syslink task's place (the app task is blocked then). No ack, no retry.
 */
#include <stddef.h>
#include <string.h>

#include "host_state.h"
#include "radiolink.h"

#define P2P_QUEUE 128

typedef struct {
  P2PPacket packet;
  uint32_t tick;
} p2pEntry_t;

static P2PCallback p2pCallback;
static p2pEntry_t p2pOut[P2P_QUEUE];
static int p2pOutLen;
static p2pEntry_t p2pIn[P2P_QUEUE];
static int p2pInLen;

bool radiolinkSendP2PPacketBroadcast(P2PPacket* p) {
  if (p != NULL && p->size <= P2P_MAX_DATA_SIZE && p2pOutLen < P2P_QUEUE) {
    p2pOut[p2pOutLen].packet = *p;
    p2pOut[p2pOutLen].tick = hostState.tick;
    p2pOutLen++;
  }
  return true; /* as the firmware: no ack, always true */
}

void p2pRegisterCB(P2PCallback cb) {
  p2pCallback = cb;
}

/* Oldest outgoing packet: raw = port byte then data; returns size (data bytes) or -1. */
int32_t pbHostP2PPop(uint8_t* raw, uint32_t* tick) {
  if (p2pOutLen == 0 || raw == NULL) {
    return -1;
  }
  const p2pEntry_t e = p2pOut[0];
  memmove(&p2pOut[0], &p2pOut[1], sizeof(p2pOut[0]) * (size_t)(p2pOutLen - 1));
  p2pOutLen--;
  memcpy(raw, e.packet.raw, (size_t)e.packet.size + 1u);
  if (tick) {
    *tick = e.tick;
  }
  return e.packet.size;
}

int32_t pbHostP2POutCount(void) {
  return p2pOutLen;
}

/* Queue a packet (raw = port byte then data, len = data bytes) for delivery at atTick. */
int32_t pbHostP2PDeliver(const uint8_t* raw, int32_t len, uint8_t rssi, uint32_t atTick) {
  if (raw == NULL || len < 0 || len > P2P_MAX_DATA_SIZE || p2pInLen >= P2P_QUEUE) {
    return -1;
  }
  p2pEntry_t* e = &p2pIn[p2pInLen++];
  memset(e, 0, sizeof(*e));
  e->packet.size = (uint8_t)len;
  e->packet.rssi = rssi;
  memcpy(e->packet.raw, raw, (size_t)len + 1u);
  e->tick = atTick;
  return 0;
}

void hostRadiolinkDeliverDue(void) {
  int kept = 0;
  for (int i = 0; i < p2pInLen; i++) {
    if ((int32_t)(hostState.tick - p2pIn[i].tick) >= 0) {
      if (p2pCallback) {
        P2PPacket copy = p2pIn[i].packet;
        p2pCallback(&copy); /* the syslink task's context: the app task is blocked */
      }
    } else {
      p2pIn[kept++] = p2pIn[i];
    }
  }
  p2pInLen = kept;
}
