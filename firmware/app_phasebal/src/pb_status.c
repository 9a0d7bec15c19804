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
  {PB_ERR_CURVE_A, "curve.a", "semi-axis a (circle: radius) must be finite and > 0, and b/a within 0.1..10"},
  {PB_ERR_CURVE_B, "curve.b", "semi-axis b must be finite and > 0, b/a within 0.1..10, and equal to a for a circle"},
  {PB_ERR_CURVE_CENTER, "curve.center", "centre must be finite and within 1000 m of the origin"},
  {PB_ERR_CURVE_ROTATION, "curve.rotation_deg", "rotation must be finite and at most 1000 rad (57295 deg) in magnitude"},
  {PB_ERR_KC, "law.Kc", "barrier gain Kc must be finite and > 0 (it is a length: scale it with the curve)"},
  {PB_ERR_K, "law.K", "coupling gain K must be finite (> 0 balances, < 0 synchronizes)"},
  {PB_ERR_DELTA, "law.delta", "tube half-width delta must be finite and > 0"},
  {PB_ERR_SPEED, "law.speed", "speed must be finite and > 0"},
  {PB_ERR_U_MAX, "law.u_max", "u_max must be finite and >= speed * max curvature, or the tube guarantee is lost"},
  {PB_ERR_RATE, "law.rate_hz", "control rate must be finite, > 0 and <= 1000 Hz"},
  {PB_ERR_N_AGENTS, "agents", "swarm size N must be between 1 and 64"},
  {PB_ERR_HARMONICS, "law.harmonics", "harmonics must be \"splay\" or an integer from 0 to 32"},
  {PB_ERR_PEER_TIMEOUT, "law.peer_timeout_s", "peer timeout must be finite and > 0"},
  {PB_ERR_SAMPLED_CORRECTION, "law.sampled_correction", "sampled correction must be 0 or 1"},
  {PB_ERR_NULL, "pointer", "a required pointer argument is NULL"},
  {PB_ERR_POSE, "pose", "pose must be finite with |x|, |y|, |theta| < 10000"},
  {PB_ERR_U_APPLIED, "u_applied", "applied turn rate must be finite"},
  {PB_ERR_PEER_COUNT, "peers", "peer count must be 0..64 with a peer table given"},
  {PB_ERR_NOT_CONFIGURED, "law", "the law has no valid configuration yet"},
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
