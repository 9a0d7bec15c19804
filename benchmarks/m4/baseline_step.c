/**
 * @file baseline_step.c
 * The core's own control step (pbLawStepWith) with one change: the curve is
 * evaluated by evalLocal below, whose phase is the elliptic integral
 * computed on the fly (carlsonPhase) instead of the core's phase table.
 */
#include "baseline_step.h"

#include <math.h>

#include "pb_math.h"
#include "pb_status.h"

/* The Carlson constants of the curve being stepped (benchmark code, one law at a time). */
static const carlsonCurve_t* carlson;

/* pbCurveEvalLocal for an ellipse, the phase by the elliptic integral. */
static void evalLocal(const pbCurve_t* curve, float thetal, pbCurveLocal_t* out) {
  float s, c;
  pbSinCos(thetal, &s, &c);
  out->sinTheta = s;
  out->cosTheta = c;
  const float a = curve->params.a;
  const float b = curve->params.b;
  const float a2 = a * a;
  const float b2 = b * b;
  const float h = sqrtf(a2 * s * s + b2 * c * c);
  out->contactX = a2 * s / h;
  out->contactY = -b2 * c / h;
  out->kappa = h * h * h / (a2 * b2);
  out->phase = carlsonPhase(carlson, pbAtan2(-b * c, a * s));
}

int32_t baselineLawStep(const pbLaw_t* law, const carlsonCurve_t* cc, pbLawMemory_t* memory,
                        const pbPose_t* pose, const pbPeer_t* peers, int32_t nPeers,
                        pbLawOutput_t* out) {
  if (cc == 0) {
    return PB_ERR_NULL;
  }
  carlson = cc;
  return pbLawStepWith(law, evalLocal, memory, pose, peers, nPeers, out);
}
