/**
 * @file curve.c
 * Contact point, curvature and curve phase of circles and ellipses (docs/FORMULAS.md).
 */
#include "curve.h"

#include <math.h>
#include <string.h>

#include "pb_math.h"
#include "pb_status.h"

/* Aspect ratios outside this range are refused: the tables are checked to
 * 1e-4 rad on 0.2..5 and stay well inside it on 0.1..10. */
#define ASPECT_MIN 0.1f
#define ASPECT_MAX 10.0f
/* Semi-axes outside this range (m) are refused: below it the float geometry
 * underflows, above it no arena holds the curve. */
#define AXIS_MIN 0.01f
#define AXIS_MAX 1000.0f
#define LIMIT_CENTER 1000.0f
#define LIMIT_ROTATION 1000.0f

/* Table nodes are uniform in the "diamond angle" d = sin a / (sin a + cos a)
 * of the in-quadrant eccentric angle a: d needs one division where a needs
 * an arctangent, and P is as smooth in d as in a. */
#define TABLE_STEP (1.0f / (float)PB_PHASE_TABLE_INTERVALS)

/* 5-point Gauss-Legendre on [-1, 1]: the arc-length integrand is analytic,
 * so per-interval error is far below float resolution. */
static const float GL_NODE[5] = {-0.9061798459386640f, -0.5384693101056831f, 0.0f,
                                 0.5384693101056831f, 0.9061798459386640f};
static const float GL_WEIGHT[5] = {0.2369268850561891f, 0.4786286704993665f, 0.5688888888888889f,
                                   0.4786286704993665f, 0.2369268850561891f};

/* |dc/dt| of the ellipse (a cos t, b sin t), m/rad. */
static float arcSpeed(float a, float b, float t) {
  float s, c;
  pbSinCos(t, &s, &c);
  return sqrtf(a * a * s * s + b * b * c * c);
}

int32_t pbCurveCheck(const pbCurveParams_t* p) {
  if (p == 0) {
    return PB_ERR_NULL;
  }
  if (p->kind != PB_CURVE_CIRCLE && p->kind != PB_CURVE_ELLIPSE) {
    return PB_ERR_CURVE_KIND;
  }
  if (p->direction != PB_DIRECTION_CCW && p->direction != PB_DIRECTION_CW) {
    return PB_ERR_CURVE_DIRECTION;
  }
  if (!pbIsFinite(p->a) || !(p->a >= AXIS_MIN && p->a <= AXIS_MAX)) {
    return PB_ERR_CURVE_A;
  }
  if (!pbIsFinite(p->b) || !(p->b >= AXIS_MIN && p->b <= AXIS_MAX)) {
    return PB_ERR_CURVE_B;
  }
  if (p->kind == PB_CURVE_CIRCLE && p->b != p->a) {
    return PB_ERR_CURVE_B;
  }
  const float aspect = p->b / p->a;
  if (!(aspect >= ASPECT_MIN && aspect <= ASPECT_MAX)) {
    return PB_ERR_CURVE_B;
  }
  if (!pbIsFinite(p->centerX) || !pbIsFinite(p->centerY) || fabsf(p->centerX) > LIMIT_CENTER ||
      fabsf(p->centerY) > LIMIT_CENTER) {
    return PB_ERR_CURVE_CENTER;
  }
  if (!pbIsFinite(p->rotation) || fabsf(p->rotation) > LIMIT_ROTATION) {
    return PB_ERR_CURVE_ROTATION;
  }
  return PB_OK;
}

/* Quarter-turn arc length by compensated summation of per-interval
 * quadratures between the eccentric angles of the nodes, then normalised so
 * that P = pi/2 exactly at the end of the quarter. The running arc length is
 * kept in curve->phase until the normalisation: no table-sized stack frame. */
static void buildPhaseTable(pbCurve_t* curve) {
  const float a = curve->params.a;
  const float b = curve->params.b;
  float sum = 0.0f;
  float carry = 0.0f;
  float angle = 0.0f; /* eccentric angle of node i */
  curve->phase[0] = 0.0f;
  for (int i = 0; i < PB_PHASE_TABLE_INTERVALS; i++) {
    const float d = (float)(i + 1) * TABLE_STEP;
    const float next = pbAtan2(d, 1.0f - d);
    const float mid = 0.5f * (angle + next);
    const float half = 0.5f * (next - angle);
    float piece = 0.0f;
    for (int q = 0; q < 5; q++) {
      piece += GL_WEIGHT[q] * arcSpeed(a, b, mid + half * GL_NODE[q]);
    }
    piece *= half;
    /* Kahan summation: 64 pieces would otherwise lose ~1e-5 relative. */
    const float y = piece - carry;
    const float t = sum + y;
    carry = (t - sum) - y;
    sum = t;
    curve->phase[i + 1] = sum;
    angle = next;
  }
  const float quarter = sum;
  curve->perimeter = 4.0f * quarter;
  const float toPhase = PB_HALF_PI / quarter;
  for (int i = 0; i <= PB_PHASE_TABLE_INTERVALS; i++) {
    const float d = (float)i * TABLE_STEP;
    /* dP/dd = dP/da * da/dd, da/dd = 1 / ((1 - d)^2 + d^2). */
    const float angleRate = 1.0f / ((1.0f - d) * (1.0f - d) + d * d);
    const float nodeAngle = pbAtan2(d, 1.0f - d);
    curve->phase[i] *= toPhase;
    curve->phaseSlope[i] = arcSpeed(a, b, nodeAngle) * toPhase * angleRate * TABLE_STEP;
  }
  curve->phase[PB_PHASE_TABLE_INTERVALS] = PB_HALF_PI;
}

float pbCurveKappaMax(const pbCurveParams_t* params) {
  const float big = fmaxf(params->a, params->b);
  const float small = fminf(params->a, params->b);
  return big / (small * small);
}

int32_t pbCurveInit(pbCurve_t* curve, const pbCurveParams_t* params) {
  if (curve == 0 || params == 0) {
    return PB_ERR_NULL;
  }
  memset(curve, 0, sizeof(*curve));
  const int32_t status = pbCurveCheck(params);
  if (status != PB_OK) {
    return status;
  }
  curve->params = *params;
  pbSinCos(params->rotation, &curve->sinRot, &curve->cosRot);
  const float big = fmaxf(params->a, params->b);
  const float small = fminf(params->a, params->b);
  curve->kappaMax = pbCurveKappaMax(params);
  curve->kappaMin = small / (big * big);
  if (params->kind == PB_CURVE_CIRCLE) {
    curve->perimeter = PB_TWO_PI * params->a;
  } else {
    buildPhaseTable(curve);
  }
  return PB_OK;
}

/* Cubic Hermite between nodes y0, y1 with slopes pre-scaled by the node
 * step (d0, d1), at s in [0, 1], in Horner form (4 multiply-adds). */
static float hermite(float y0, float d0, float y1, float d1, float s) {
  const float rise = y1 - y0;
  return y0 + s * (d0 + s * ((3.0f * rise - 2.0f * d0 - d1) + s * (d0 + d1 - 2.0f * rise)));
}

/* P at the in-quadrant point (x, y), x, y >= 0 not both 0, from the table. */
static float quarterPhase(const pbCurve_t* curve, float x0, float y0) {
  const float x = (y0 / (x0 + y0)) * (float)PB_PHASE_TABLE_INTERVALS;
  if (!(x >= 0.0f)) {
    return x; /* NaN in (from the angle helpers), NaN out: no float-to-int of NaN */
  }
  int32_t i = (int32_t)x;
  if (i < 0) {
    i = 0;
  } else if (i > PB_PHASE_TABLE_INTERVALS - 1) {
    i = PB_PHASE_TABLE_INTERVALS - 1;
  }
  return hermite(curve->phase[i], curve->phaseSlope[i], curve->phase[i + 1],
                 curve->phaseSlope[i + 1], x - (float)i);
}

/* Curve phase of the contact point (a cos t, b sin t) given as the signed
 * pair (X, Y) = (a sin theta, -b cos theta) ~ (cos t, sin t). By the
 * ellipse's quarter-wave symmetry, P(pi - t) = pi - P(t) and
 * P(t + pi) = P(t) + pi, every quadrant reads the table at (|X|, |Y|):
 * no wrap, no branch jump. */
static float ellipsePhase(const pbCurve_t* curve, float x, float y) {
  const float p = quarterPhase(curve, fabsf(x), fabsf(y));
  if (y >= 0.0f) {
    return (x >= 0.0f) ? p : PB_PI - p;
  }
  const float phase = (x < 0.0f) ? PB_PI + p : PB_TWO_PI - p;
  return (phase >= PB_TWO_PI) ? 0.0f : phase;
}

void pbCurveToLocal(const pbCurve_t* curve, float x, float y, float theta, float* xl, float* yl,
                    float* thetal) {
  const float dx = x - curve->params.centerX;
  const float dy = y - curve->params.centerY;
  const float mirror = (float)curve->params.direction;
  *xl = curve->cosRot * dx + curve->sinRot * dy;
  *yl = mirror * (-curve->sinRot * dx + curve->cosRot * dy);
  *thetal = mirror * (theta - curve->params.rotation);
}

void pbCurveFromLocal(const pbCurve_t* curve, float xl, float yl, float* x, float* y) {
  const float yb = (float)curve->params.direction * yl;
  *x = curve->params.centerX + curve->cosRot * xl - curve->sinRot * yb;
  *y = curve->params.centerY + curve->sinRot * xl + curve->cosRot * yb;
}

void pbCurveEvalLocal(const pbCurve_t* curve, float thetal, pbCurveLocal_t* out) {
  float s, c;
  pbSinCos(thetal, &s, &c);
  out->sinTheta = s;
  out->cosTheta = c;
  const float a = curve->params.a;
  if (curve->params.kind == PB_CURVE_CIRCLE) {
    pbCurveShapeOf(PB_CURVE_CIRCLE, a, a, s, c, &out->contactX, &out->contactY, &out->kappa);
    out->phase = pbWrapTwoPi(thetal - PB_HALF_PI);
    return;
  }
  const float b = curve->params.b;
  pbCurveShapeOf(PB_CURVE_ELLIPSE, a, b, s, c, &out->contactX, &out->contactY, &out->kappa);
  out->phase = ellipsePhase(curve, a * s, -b * c);
}

void pbCurveShapeLocal(const pbCurve_t* curve, float thetal, pbCurveShape_t* out) {
  float s, c;
  pbSinCos(thetal, &s, &c);
  pbCurveShapeAt(curve, s, c, out);
}

void pbCurveShapeAt(const pbCurve_t* curve, float s, float c, pbCurveShape_t* out) {
  pbCurveShapeOf(curve->params.kind, curve->params.a, curve->params.b, s, c, &out->contactX,
                 &out->contactY, &out->kappa);
}

void pbCurveEval(const pbCurve_t* curve, float theta, pbCurvePoint_t* out) {
  float xl, yl, thetal;
  pbCurveToLocal(curve, curve->params.centerX, curve->params.centerY, theta, &xl, &yl, &thetal);
  pbCurveLocal_t local;
  pbCurveEvalLocal(curve, thetal, &local);
  pbCurveFromLocal(curve, local.contactX, local.contactY, &out->contactX, &out->contactY);
  out->kappa = local.kappa;
  out->phase = local.phase;
}

float pbCurvePhase(const pbCurve_t* curve, float theta) {
  pbCurvePoint_t point;
  pbCurveEval(curve, theta, &point);
  return point.phase;
}
