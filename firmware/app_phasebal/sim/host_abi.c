/**
 * @file host_abi.c
 * Sizes of the structs the Python binding mirrors, so that a binding built
 * against another layout refuses to load instead of reading garbage.
 */
#include <stddef.h>
#include <stdint.h>

#include "phase_law.h"
#include "unicycle_swarm.h"

int32_t pbHostSizeof(int32_t which) {
  switch (which) {
    case 0: return (int32_t)sizeof(pbCurveParams_t);
    case 1: return (int32_t)sizeof(pbCurve_t);
    case 2: return (int32_t)sizeof(pbLawConfig_t);
    case 3: return (int32_t)sizeof(pbLaw_t);
    case 4: return (int32_t)sizeof(pbPose_t);
    case 5: return (int32_t)sizeof(pbPeer_t);
    case 6: return (int32_t)sizeof(pbLawOutput_t);
    case 7: return (int32_t)sizeof(pbCurvePoint_t);
    case 8: return (int32_t)sizeof(pbSimAgent_t);
    case 9: return (int32_t)sizeof(pbLawMemory_t);
    case 10: return (int32_t)sizeof(pbLawLimits_t);
    default: return -1;
  }
}
