/**
 * @file pb_status.h
 * Status codes of the phasebal core. Every rejected configuration names the
 * field that caused it, so that the ground station can tell the user what to
 * fix.
 */
#ifndef PB_STATUS_H
#define PB_STATUS_H

#include <stdint.h>

typedef enum {
  PB_OK = 0,
  /* Configuration fields (pbLawConfig_t / pbCurveParams_t). */
  PB_ERR_CURVE_KIND = 1,
  PB_ERR_CURVE_DIRECTION = 2,
  PB_ERR_CURVE_A = 3,
  PB_ERR_CURVE_B = 4,
  PB_ERR_CURVE_CENTER = 5,
  PB_ERR_CURVE_ROTATION = 6,
  PB_ERR_KC = 7,
  PB_ERR_K = 8,
  PB_ERR_DELTA = 9,
  PB_ERR_SPEED = 10,
  PB_ERR_U_MAX = 11,
  PB_ERR_RATE = 12,
  PB_ERR_N_AGENTS = 13,
  PB_ERR_HARMONICS = 14,
  PB_ERR_PEER_TIMEOUT = 15,
  PB_ERR_SAMPLED_CORRECTION = 16,
  PB_ERR_RATE_LOW = 17,
  PB_ERR_SPEED_LATENCY = 18,
  /* Run-time inputs of a control step. */
  PB_ERR_NULL = 32,
  PB_ERR_POSE = 33,
  PB_ERR_MEMORY = 34,
  PB_ERR_PEER_COUNT = 35,
  PB_ERR_NOT_CONFIGURED = 36,
  PB_ERR_NON_FINITE = 37,
} pbStatus_t;

/** Name of the configuration field or input a status refers to ("" for PB_OK). */
const char* pbStatusField(int32_t status);

/** One-line explanation of a status, saying what would fix it. */
const char* pbStatusMessage(int32_t status);

#endif /* PB_STATUS_H */
