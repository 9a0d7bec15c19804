/**
 * @file pb_wire_host_abi.c
 * Host-only entry points for the Python tests (ctypes): struct sizes, so that
 * the Python mirrors can check they match this build. Not built for the drone.
 */
#include <stddef.h>

#include "pb_wire.h"

/** Bytes of a codec struct: 0 pbWireMessage_t, 1 its body, 2 body offset,
 *  3 pbWireConfigAssembly_t, 4 pbMissionConfig_t, 5 pbWireSender_t; -1 if unknown. */
int32_t pbWireHostSizeof(int32_t which);

int32_t pbWireHostSizeof(int32_t which) {
  switch (which) {
    case 0: return (int32_t)sizeof(pbWireMessage_t);
    case 1: return (int32_t)sizeof(((pbWireMessage_t*)0)->body);
    case 2: return (int32_t)offsetof(pbWireMessage_t, body);
    case 3: return (int32_t)sizeof(pbWireConfigAssembly_t);
    case 4: return (int32_t)sizeof(pbMissionConfig_t);
    case 5: return (int32_t)sizeof(pbWireSender_t);
    default: return -1;
  }
}
