/**
 * @file param.h
 * Parameter table macros and the internal param API of
 * src/modules/interface/{param.h,param_logic.h} (crazyflie-firmware 2026.08).
 *
 * On the drone (no PB_HOST_PLATFORM) the macros are the firmware's: each
 * group is a static array in section ".param.<group>" that the linker
 * script gathers into the TOC. On the host there is no such linker script,
 * so (PB_HOST_PLATFORM) the same macros build the same static array and add
 * a constructor that hands it to the host registry (host_param.c), which
 * can then be enumerated like the TOC.
 */
#ifndef PB_HOST_PARAM_H
#define PB_HOST_PARAM_H

#include <stdbool.h>
#include <stdint.h>

struct param_s {
  uint8_t type;
  uint8_t extended_type;
  char* name;
  void* address;
  void (*callback)(void);
  void* (*getter)(void);
};

#define PARAM_BYTES_MASK 0x03
#define PARAM_1BYTE 0x00
#define PARAM_2BYTES 0x01
#define PARAM_4BYTES 0x02
#define PARAM_8BYTES 0x03
#define PARAM_TYPE_INT (0x00 << 2)
#define PARAM_TYPE_FLOAT (0x01 << 2)
#define PARAM_SIGNED (0x00 << 3)
#define PARAM_UNSIGNED (0x01 << 3)
#define PARAM_VARIABLE (0x00 << 7)
#define PARAM_GROUP (0x01 << 7)
#define PARAM_EXTENDED (1 << 4)
#define PARAM_CORE (1 << 5)
#define PARAM_RONLY (1 << 6)
#define PARAM_START 1
#define PARAM_STOP 0
#define PARAM_PERSISTENT (1 << 8)

#define PARAM_UINT8 (PARAM_1BYTE | PARAM_TYPE_INT | PARAM_UNSIGNED)
#define PARAM_INT8 (PARAM_1BYTE | PARAM_TYPE_INT | PARAM_SIGNED)
#define PARAM_UINT16 (PARAM_2BYTES | PARAM_TYPE_INT | PARAM_UNSIGNED)
#define PARAM_INT16 (PARAM_2BYTES | PARAM_TYPE_INT | PARAM_SIGNED)
#define PARAM_UINT32 (PARAM_4BYTES | PARAM_TYPE_INT | PARAM_UNSIGNED)
#define PARAM_INT32 (PARAM_4BYTES | PARAM_TYPE_INT | PARAM_SIGNED)
#define PARAM_FLOAT (PARAM_4BYTES | PARAM_TYPE_FLOAT | PARAM_SIGNED)

#define PARAM_ADD_FULL(TYPE, NAME, ADDRESS, CALLBACK, DEFAULT_GETTER)                        \
  {.type = ((TYPE) <= 0xFF) ? ((TYPE)&0xFF) : (((TYPE) | PARAM_EXTENDED) & 0xFF),            \
   .extended_type = (((TYPE)&0xFF00) >> 8),                                                  \
   .name = #NAME,                                                                            \
   .address = (void*)(ADDRESS),                                                              \
   .callback = (void (*)(void))CALLBACK,                                                     \
   .getter = (void* (*)(void))DEFAULT_GETTER},

#define PARAM_ADD(TYPE, NAME, ADDRESS) PARAM_ADD_FULL(TYPE, NAME, ADDRESS, 0, 0)
/* The callback runs in the param task: it must not block. */
#define PARAM_ADD_WITH_CALLBACK(TYPE, NAME, ADDRESS, CALLBACK) \
  PARAM_ADD_FULL(TYPE, NAME, ADDRESS, CALLBACK, 0)
#define PARAM_ADD_CORE(TYPE, NAME, ADDRESS) PARAM_ADD(TYPE | PARAM_CORE, NAME, ADDRESS)

#define PARAM_ADD_GROUP(TYPE, NAME, ADDRESS) \
  {.type = TYPE, .name = #NAME, .address = (void*)(ADDRESS), .callback = 0, .getter = 0},

#ifndef PB_HOST_PLATFORM
#define PARAM_GROUP_START(NAME)                                                         \
  static struct param_s __params_##NAME[] __attribute__((section(".param." #NAME), used)) = { \
      PARAM_ADD_GROUP(PARAM_GROUP | PARAM_START, NAME, 0x0)
#define PARAM_GROUP_STOP(NAME) \
  PARAM_ADD_GROUP(PARAM_GROUP | PARAM_STOP, stop_##NAME, 0x0) \
  };
#else
/** Host registry: add one group's table (host_param.c). */
void pbHostRegisterParamGroup(struct param_s* table, int count);
#define PARAM_GROUP_START(NAME)          \
  static struct param_s __params_##NAME[] = { \
      PARAM_ADD_GROUP(PARAM_GROUP | PARAM_START, NAME, 0x0)
#define PARAM_GROUP_STOP(NAME)                                                    \
  PARAM_ADD_GROUP(PARAM_GROUP | PARAM_STOP, stop_##NAME, 0x0)                     \
  };                                                                              \
  __attribute__((constructor)) static void __params_register_##NAME(void) {       \
    pbHostRegisterParamGroup(__params_##NAME,                                     \
                             (int)(sizeof(__params_##NAME) / sizeof(__params_##NAME[0]))); \
  }
#endif

typedef struct paramVarId_s {
  uint16_t id;
  uint16_t index;
} __attribute__((packed)) paramVarId_t;

#define PARAM_VARID_IS_VALID(varId) (varId.id != 0xffffu)

paramVarId_t paramGetVarId(const char* group, const char* name);
int paramGetType(paramVarId_t varid);
float paramGetFloat(paramVarId_t varid);
int paramGetInt(paramVarId_t varid);
unsigned int paramGetUint(paramVarId_t varid);
void paramSetInt(paramVarId_t varid, int valuei);
void paramSetFloat(paramVarId_t varid, float valuef);

#endif /* PB_HOST_PARAM_H */
