/**
 * @file host_app_channel.c
 * Host stand-in for the firmware's app channel (app_channel.c, CRTP port 13
 * channel 2): the client's packets queue for the app (at most the firmware's
 * rx queue length; one more sets the overflow flag), the app's for the client.
 */
#include <stddef.h>
#include <string.h>

#include "app_channel.h"
#include "host_state.h"

#define APP_QUEUE 64
#define APP_RX_QUEUE 16 /* firmware app-channel rx queue length */

typedef struct {
  uint8_t len;
  uint8_t data[APPCHANNEL_MTU];
} appPacket_t;

static appPacket_t appRx[APP_RX_QUEUE];
static int appRxLen;
static bool appOverflow;
static appPacket_t appTx[APP_QUEUE];
static int appTxLen;

static bool rxHasPacket(void) {
  return appRxLen > 0;
}

int appchannelSendDataPacket(void* data, size_t length) {
  if (data == NULL || length > APPCHANNEL_MTU || appTxLen >= APP_QUEUE) {
    return 0;
  }
  appTx[appTxLen].len = (uint8_t)length;
  memcpy(appTx[appTxLen].data, data, length);
  appTxLen++;
  return 1;
}

void appchannelSendDataPacketBlock(void* data, size_t length) {
  (void)appchannelSendDataPacket(data, length);
}

size_t appchannelReceiveDataPacket(void* buffer, size_t max_length, int timeout_ms) {
  if (appRxLen == 0 && timeout_ms != 0) {
    /* forever (timeout < 0): only a packet wakes it */
    hostTaskWaitQueue(timeout_ms < 0 ? 0xffffffffu : hostState.tick + (uint32_t)timeout_ms,
                      rxHasPacket);
  }
  if (appRxLen == 0 || buffer == NULL) {
    return 0;
  }
  const appPacket_t p = appRx[0];
  memmove(&appRx[0], &appRx[1], sizeof(appRx[0]) * (size_t)(appRxLen - 1));
  appRxLen--;
  const size_t n = p.len < max_length ? p.len : max_length;
  memcpy(buffer, p.data, n);
  return n;
}

bool appchannelHasOverflowOccurred() {
  const bool o = appOverflow;
  appOverflow = false;
  return o;
}

int32_t pbHostAppPush(const uint8_t* data, int32_t len) {
  if (data == NULL || len <= 0 || len > APPCHANNEL_MTU) {
    return -1;
  }
  if (appRxLen >= APP_RX_QUEUE) {
    appOverflow = true;
    return -2;
  }
  appRx[appRxLen].len = (uint8_t)len;
  memcpy(appRx[appRxLen].data, data, (size_t)len);
  appRxLen++;
  return 0;
}

int32_t pbHostAppPop(uint8_t* data) {
  if (appTxLen == 0 || data == NULL) {
    return -1;
  }
  const appPacket_t p = appTx[0];
  memmove(&appTx[0], &appTx[1], sizeof(appTx[0]) * (size_t)(appTxLen - 1));
  appTxLen--;
  memcpy(data, p.data, p.len);
  return p.len;
}
