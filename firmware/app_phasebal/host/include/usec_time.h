/**
 * @file usec_time.h
 * Declaration of usecTimestamp (src/hal/interface/usec_time.h).
 */
#ifndef PB_HOST_USEC_TIME_H
#define PB_HOST_USEC_TIME_H

#include <stdint.h>

uint64_t usecTimestamp(void);

#endif /* PB_HOST_USEC_TIME_H */
