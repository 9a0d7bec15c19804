/**
 * @file pb_status.c
 * Field names are the mission-file keys, so an error reads the same on the
 * drone's console, in the ground station and in the mission file.
 */
#include "pb_status.h"

typedef struct {
  int32_t status;
  const char* field;
  const char* message;
} pbStatusText_t;

static const pbStatusText_t STATUS_TEXT[] = {
  {PB_OK, "", "ok"},
  {PB_ERR_CURVE_KIND, "curve.kind", "unknown curve kind: use \"circle\" or \"ellipse\""},
  {PB_ERR_CURVE_DIRECTION, "curve.direction", "unknown direction: use \"ccw\" or \"cw\""},
  {PB_ERR_CURVE_A, "curve.a", "semi-axis a (circle: radius) must be finite, 0.01..1000 m, and b/a within 0.1..10"},
  {PB_ERR_CURVE_B, "curve.b", "semi-axis b must be finite, 0.01..1000 m, b/a within 0.1..10, and equal to a for a circle"},
  {PB_ERR_CURVE_CENTER, "curve.center", "centre must be finite and within 1000 m of the origin"},
  {PB_ERR_CURVE_ROTATION, "curve.rotation_deg", "rotation must be finite and at most 1000 rad (57295 deg) in magnitude"},
  {PB_ERR_KC, "law.Kc", "barrier gain Kc must be finite, > 0 and at most 4 * delta (it is a length; a stiffer barrier pins e and stalls balancing)"},
  {PB_ERR_K, "law.K", "coupling gain K must be finite and within -4..4 (> 0 balances, < 0 synchronizes; beyond 4 the coupling saturates the turn rate)"},
  {PB_ERR_DELTA, "law.delta", "tube half-width delta must be finite and within 0.001..10 m"},
  {PB_ERR_SPEED, "law.speed", "speed must be finite, > 0 and at most 3 m/s (a Crazyflie in a lab)"},
  {PB_ERR_U_MAX, "law.u_max", "u_max must be finite, at most 100 rad/s and >= speed * max curvature, or the tube guarantee is lost"},
  {PB_ERR_RATE, "law.rate_hz", "control rate must be finite and within 1..1000 Hz"},
  {PB_ERR_N_AGENTS, "agents", "swarm size N must be between 1 and 64"},
  {PB_ERR_HARMONICS, "law.harmonics", "harmonics must be \"splay\" or an integer from 0 to 32"},
  {PB_ERR_PEER_TIMEOUT, "law.peer_timeout_s", "peer timeout must be finite, > 0 and at most 10 s"},
  {PB_ERR_SAMPLED_CORRECTION, "law.sampled_correction", "sampled correction must be 0 or 1"},
  {PB_ERR_RATE_LOW, "law.rate_hz", "control rate too low for this ellipse, speed and delta: a hold would leave more than 0.1 % of delta of sampling residual (raise rate_hz, or lower speed)"},
  {PB_ERR_SPEED_LATENCY, "law.speed", "too fast for this ellipse and delta: 25 ms of measurement latency would move e by more than 10 % of delta (lower speed, or raise delta)"},
  {PB_ERR_NULL, "pointer", "a required pointer argument is NULL"},
  {PB_ERR_POSE, "pose", "pose must be finite with |x|, |y|, |theta| < 10000"},
  {PB_ERR_MEMORY, "memory", "the law's memory must hold 0..32 finite turn rates (reset it with pbLawMemoryReset)"},
  {PB_ERR_PEER_COUNT, "peers", "peer count must be 0..64 with a peer table given"},
  {PB_ERR_NOT_CONFIGURED, "law", "the law has no valid configuration yet"},
  {PB_ERR_NON_FINITE, "u", "the step computed a non-finite or out-of-range turn rate, phase or zeta; nothing was applied"},
};

static const pbStatusText_t* lookup(int32_t status) {
  for (unsigned i = 0; i < sizeof(STATUS_TEXT) / sizeof(STATUS_TEXT[0]); i++) {
    if (STATUS_TEXT[i].status == status) {
      return &STATUS_TEXT[i];
    }
  }
  return 0;
}

const char* pbStatusField(int32_t status) {
  const pbStatusText_t* t = lookup(status);
  return t ? t->field : "unknown";
}

const char* pbStatusMessage(int32_t status) {
  const pbStatusText_t* t = lookup(status);
  return t ? t->message : "unknown status code";
}
