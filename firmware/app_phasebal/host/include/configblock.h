/**
 * @file configblock.h
 * Declaration of configblockGetRadioAddress (src/utils/interface/configblock.h).
 */
#ifndef PB_HOST_CONFIGBLOCK_H
#define PB_HOST_CONFIGBLOCK_H

#include <stdint.h>

uint64_t configblockGetRadioAddress(void);

#endif /* PB_HOST_CONFIGBLOCK_H */
