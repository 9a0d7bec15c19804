/**
 * @file host_log.c
 * Host stand-in for the firmware's log registry (log.c): the LOG_GROUP tables
 * of every module, found by name or by flat index (the TOC order), read by the
 * app (logGetFloat) and by the virtual Crazyflie's log blocks.
 */
#include <stddef.h>
#include <string.h>

#include "host_exports.h"
#include "log.h"

#define MAX_LOG_GROUPS 32

static const struct log_s* logGroups[MAX_LOG_GROUPS];
static int logGroupLen[MAX_LOG_GROUPS];
static int nLogGroups;

void pbHostRegisterLogGroup(const struct log_s* table, int count) {
  if (nLogGroups < MAX_LOG_GROUPS && count >= 2) {
    logGroups[nLogGroups] = table;
    logGroupLen[nLogGroups] = count;
    nLogGroups++;
  }
}

static const struct log_s* logAt(int index, const char** group) {
  int n = 0;
  for (int g = 0; g < nLogGroups; g++) {
    for (int i = 1; i < logGroupLen[g] - 1; i++) {
      if (n == index) {
        if (group) {
          *group = logGroups[g][0].name;
        }
        return &logGroups[g][i];
      }
      n++;
    }
  }
  return NULL;
}

int32_t pbHostLogCount(void) {
  int n = 0;
  for (int g = 0; g < nLogGroups; g++) {
    n += logGroupLen[g] - 2;
  }
  return n;
}

int32_t pbHostLogInfo(int32_t index, const char** group, const char** name, int32_t* type) {
  const struct log_s* l = logAt(index, group);
  if (l == NULL) {
    return -1;
  }
  if (name) {
    *name = l->name;
  }
  if (type) {
    *type = l->type;
  }
  return 0;
}

static int logSize(uint8_t type) {
  switch (type & 0x0F) {
    case LOG_UINT8: case LOG_INT8: return 1;
    case LOG_UINT16: case LOG_INT16: case LOG_FP16: return 2;
    default: return 4;
  }
}

int32_t pbHostLogRead(int32_t index, uint8_t* out) {
  const struct log_s* l = logAt(index, NULL);
  if (l == NULL || out == NULL) {
    return -1;
  }
  const int size = logSize(l->type);
  memcpy(out, l->address, (size_t)size);
  return size;
}

logVarId_t logGetVarId(const char* group, const char* name) {
  const int n = pbHostLogCount();
  for (int i = 0; i < n; i++) {
    const char* g;
    const struct log_s* l = logAt(i, &g);
    if (l && strcmp(g, group) == 0 && strcmp(l->name, name) == 0) {
      return (logVarId_t)i;
    }
  }
  return 0xffffu;
}

int logGetType(logVarId_t varid) {
  const struct log_s* l = logAt(varid, NULL);
  return l ? l->type : -1;
}

static double logValue(logVarId_t varid) {
  const struct log_s* l = logAt(varid, NULL);
  if (l == NULL) {
    return 0.0;
  }
  switch (l->type & 0x0F) {
    case LOG_UINT8: return *(uint8_t*)l->address;
    case LOG_INT8: return *(int8_t*)l->address;
    case LOG_UINT16: return *(uint16_t*)l->address;
    case LOG_INT16: return *(int16_t*)l->address;
    case LOG_UINT32: return *(uint32_t*)l->address;
    case LOG_INT32: return *(int32_t*)l->address;
    case LOG_FLOAT: return *(float*)l->address;
    default: return 0.0;
  }
}

float logGetFloat(logVarId_t varid) { return (float)logValue(varid); }
int logGetInt(logVarId_t varid) { return (int)logValue(varid); }
unsigned int logGetUint(logVarId_t varid) { return (unsigned int)logValue(varid); }
