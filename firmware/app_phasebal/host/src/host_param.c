/**
 * @file host_param.c
 * Host stand-in for the firmware's parameter registry (param_logic.c): the
 * PARAM_GROUP tables of every module, found by name or by flat index (the TOC
 * order), read and written by the app and by the virtual Crazyflie's client.
 */
#include <stddef.h>
#include <string.h>

#include "host_exports.h"
#include "param.h"

#define MAX_PARAM_GROUPS 32

static struct param_s* paramGroups[MAX_PARAM_GROUPS];
static int paramGroupLen[MAX_PARAM_GROUPS];
static int nParamGroups;

void pbHostRegisterParamGroup(struct param_s* table, int count) {
  if (nParamGroups < MAX_PARAM_GROUPS && count >= 2) {
    paramGroups[nParamGroups] = table;
    paramGroupLen[nParamGroups] = count;
    nParamGroups++;
  }
}

/* Flat index -> (group table, entry); variables only (group markers skipped). */
static struct param_s* paramAt(int index, const char** group) {
  int n = 0;
  for (int g = 0; g < nParamGroups; g++) {
    for (int i = 1; i < paramGroupLen[g] - 1; i++) {
      if (n == index) {
        if (group) {
          *group = paramGroups[g][0].name;
        }
        return &paramGroups[g][i];
      }
      n++;
    }
  }
  return NULL;
}

int32_t pbHostParamCount(void) {
  int n = 0;
  for (int g = 0; g < nParamGroups; g++) {
    n += paramGroupLen[g] - 2;
  }
  return n;
}

/* Param type with the persistent flag (extended type bit 0) moved to bit 8, as PARAM_PERSISTENT. */
int32_t pbHostParamInfo(int32_t index, const char** group, const char** name, int32_t* type) {
  const struct param_s* p = paramAt(index, group);
  if (p == NULL) {
    return -1;
  }
  if (name) {
    *name = p->name;
  }
  if (type) {
    *type = (int32_t)(p->type & ~PARAM_EXTENDED) | ((int32_t)p->extended_type << 8);
  }
  return 0;
}

static int paramSize(uint8_t type) {
  return 1 << (type & PARAM_BYTES_MASK);
}

int32_t pbHostParamRead(int32_t index, uint8_t* out) {
  const struct param_s* p = paramAt(index, NULL);
  if (p == NULL || out == NULL) {
    return -1;
  }
  const int size = paramSize(p->type);
  memcpy(out, p->address, (size_t)size);
  return size;
}

int32_t pbHostParamWrite(int32_t index, const uint8_t* data, int32_t len) {
  struct param_s* p = paramAt(index, NULL);
  if (p == NULL || data == NULL) {
    return -1;
  }
  if (p->type & PARAM_RONLY) {
    return -2;
  }
  const int size = paramSize(p->type);
  if (len != size) {
    return -3;
  }
  memcpy(p->address, data, (size_t)size);
  if (p->callback) {
    p->callback();
  }
  return size;
}

paramVarId_t paramGetVarId(const char* group, const char* name) {
  paramVarId_t id = {0xffffu, 0xffffu};
  const int n = pbHostParamCount();
  for (int i = 0; i < n; i++) {
    const char* g;
    const struct param_s* p = paramAt(i, &g);
    if (p && strcmp(g, group) == 0 && strcmp(p->name, name) == 0) {
      id.id = (uint16_t)i;
      id.index = (uint16_t)i;
      return id;
    }
  }
  return id;
}

int paramGetType(paramVarId_t varid) {
  const struct param_s* p = paramAt(varid.index, NULL);
  return p ? p->type : -1;
}

static double paramValue(const struct param_s* p) {
  switch (p->type & 0x0F) {
    case PARAM_UINT8: return *(uint8_t*)p->address;
    case PARAM_INT8: return *(int8_t*)p->address;
    case PARAM_UINT16: return *(uint16_t*)p->address;
    case PARAM_INT16: return *(int16_t*)p->address;
    case PARAM_UINT32: return *(uint32_t*)p->address;
    case PARAM_INT32: return *(int32_t*)p->address;
    case PARAM_FLOAT: return *(float*)p->address;
    default: return 0.0;
  }
}

static void paramAssign(struct param_s* p, double v) {
  switch (p->type & 0x0F) {
    case PARAM_UINT8: *(uint8_t*)p->address = (uint8_t)v; break;
    case PARAM_INT8: *(int8_t*)p->address = (int8_t)v; break;
    case PARAM_UINT16: *(uint16_t*)p->address = (uint16_t)v; break;
    case PARAM_INT16: *(int16_t*)p->address = (int16_t)v; break;
    case PARAM_UINT32: *(uint32_t*)p->address = (uint32_t)v; break;
    case PARAM_INT32: *(int32_t*)p->address = (int32_t)v; break;
    case PARAM_FLOAT: *(float*)p->address = (float)v; break;
    default: break;
  }
  if (p->callback) {
    p->callback();
  }
}

float paramGetFloat(paramVarId_t varid) {
  const struct param_s* p = paramAt(varid.index, NULL);
  return p ? (float)paramValue(p) : 0.0f;
}

int paramGetInt(paramVarId_t varid) {
  const struct param_s* p = paramAt(varid.index, NULL);
  return p ? (int)paramValue(p) : 0;
}

unsigned int paramGetUint(paramVarId_t varid) {
  const struct param_s* p = paramAt(varid.index, NULL);
  return p ? (unsigned int)paramValue(p) : 0u;
}

/* paramSetInt / paramSetFloat tell a connected client the new value
 * (param_logic.c sends MISC_VALUE_UPDATED): the indices wait here for the
 * virtual Crazyflie to send them (pbHostParamUpdatedPop). */
#define PARAM_UPDATES 32
static uint16_t paramUpdated[PARAM_UPDATES];
static int nParamUpdated;

static void noteParamUpdated(uint16_t index) {
  if (nParamUpdated < PARAM_UPDATES) {
    paramUpdated[nParamUpdated++] = index;
  }
}

int32_t pbHostParamUpdatedPop(void) {
  if (nParamUpdated == 0) {
    return -1;
  }
  const int32_t index = paramUpdated[0];
  memmove(&paramUpdated[0], &paramUpdated[1], sizeof(paramUpdated[0]) * (size_t)(nParamUpdated - 1));
  nParamUpdated--;
  return index;
}

void paramSetInt(paramVarId_t varid, int valuei) {
  struct param_s* p = paramAt(varid.index, NULL);
  if (p) {
    noteParamUpdated(varid.index); /* before the callback, as the firmware sends first */
    paramAssign(p, valuei);
  }
}

void paramSetFloat(paramVarId_t varid, float valuef) {
  struct param_s* p = paramAt(varid.index, NULL);
  if (p) {
    noteParamUpdated(varid.index);
    paramAssign(p, valuef);
  }
}
