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

/* pbCurveEvalLocal for an ellipse, the phase by the elliptic integral: the core's own
 * contact point and curvature (pbCurveShapeOf), so that only the phase differs. */
static void evalLocal(const pbCurve_t* curve, float thetal, pbCurveLocal_t* out) {
  float s, c;
  pbSinCos(thetal, &s, &c);
  out->sinTheta = s;
  out->cosTheta = c;
  const float a = curve->params.a;
  const float b = curve->params.b;
  pbCurveShapeOf(PB_CURVE_ELLIPSE, a, b, s, c, &out->contactX, &out->contactY, &out->kappa);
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
