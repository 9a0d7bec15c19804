/**
 * @file log.h
 * Log table macros and the internal log API of src/modules/interface/log.h
 * (crazyflie-firmware 2026.08). As in param.h, PB_HOST_PLATFORM replaces the
 * linker section by a constructor that registers the table with the host.
 */
#ifndef PB_HOST_LOG_H
#define PB_HOST_LOG_H

#include <stdbool.h>
#include <stdint.h>

typedef uint16_t logVarId_t;

static inline bool logVarIdIsValid(logVarId_t varId) {
  return varId != 0xffffu;
}

logVarId_t logGetVarId(const char* group, const char* name);
int logGetType(logVarId_t varid);
float logGetFloat(logVarId_t varid);
int logGetInt(logVarId_t varid);
unsigned int logGetUint(logVarId_t varid);

struct log_s {
  uint8_t type;
  char* name;
  void* address;
};

#define LOG_UINT8 1
#define LOG_UINT16 2
#define LOG_UINT32 3
#define LOG_INT8 4
#define LOG_INT16 5
#define LOG_INT32 6
#define LOG_FLOAT 7
#define LOG_FP16 8

#define LOG_CORE 0x20
#define LOG_GROUP 0x80
#define LOG_BY_FUNCTION 0x40
#define LOG_START 1
#define LOG_STOP 0

#define LOG_ADD(TYPE, NAME, ADDRESS) {.type = TYPE, .name = #NAME, .address = (void*)(ADDRESS)},
#define LOG_ADD_CORE(TYPE, NAME, ADDRESS) LOG_ADD(TYPE | LOG_CORE, NAME, ADDRESS)
#define LOG_ADD_GROUP(TYPE, NAME, ADDRESS) {.type = TYPE, .name = #NAME, .address = (void*)(ADDRESS)},

#ifndef PB_HOST_PLATFORM
#define LOG_GROUP_START(NAME)                                                                    \
  static const struct log_s __logs_##NAME[] __attribute__((section(".log." #NAME), used)) = { \
      LOG_ADD_GROUP(LOG_GROUP | LOG_START, NAME, 0x0)
#define LOG_GROUP_STOP(NAME) \
  LOG_ADD_GROUP(LOG_GROUP | LOG_STOP, stop_##NAME, 0x0) \
  };
#else
/** Host registry: add one group's table (host_log.c). */
void pbHostRegisterLogGroup(const struct log_s* table, int count);
#define LOG_GROUP_START(NAME)                 \
  static const struct log_s __logs_##NAME[] = { \
      LOG_ADD_GROUP(LOG_GROUP | LOG_START, NAME, 0x0)
#define LOG_GROUP_STOP(NAME)                                                          \
  LOG_ADD_GROUP(LOG_GROUP | LOG_STOP, stop_##NAME, 0x0)                               \
  };                                                                                  \
  __attribute__((constructor)) static void __logs_register_##NAME(void) {             \
    pbHostRegisterLogGroup(__logs_##NAME, (int)(sizeof(__logs_##NAME) / sizeof(__logs_##NAME[0]))); \
  }
#endif

#endif /* PB_HOST_LOG_H */
