/**
 * @file curve.h
 * Closed strictly convex curves indexed by heading (docs/FORMULAS.md): for a heading
 * theta, the contact point c(theta) is the one point of the curve whose unit
 * tangent in the travel direction is e^{i theta}. The curve phase psi(theta)
 * is the arc length from the +a vertex, scaled to [0, 2 pi).
 *
 * The arc length of an ellipse is an incomplete elliptic integral. It is
 * tabulated once, in pbCurveInit, over one quarter turn of the eccentric
 * angle t (where it is smooth for any b/a; the rest follows by symmetry),
 * at nodes uniform in the "diamond angle" d = sin t / (sin t + cos t), which
 * the control step gets with one division instead of an arctangent; exact
 * slopes make the cubic Hermite interpolation accurate to float resolution.
 * No elliptic integral is evaluated in the control step.
 *
 * Clockwise travel is the mirror image of counter-clockwise travel about the
 * curve's own x axis; every query mirrors in, evaluates the CCW geometry, and
 * mirrors out, so there is one implementation of the geometry.
 */
#ifndef CURVE_H
#define CURVE_H

#include <math.h>
#include <stdint.h>

/** Intervals of the quarter-turn phase table (65 nodes x 2 floats = 520 bytes). */
#define PB_PHASE_TABLE_INTERVALS 64

typedef enum {
  PB_CURVE_CIRCLE = 0,
  PB_CURVE_ELLIPSE = 1,
} pbCurveKind_t;

typedef enum {
  PB_DIRECTION_CCW = 1,
  PB_DIRECTION_CW = -1,
} pbDirection_t;

/** What a mission says about its curve. */
typedef struct {
  int32_t kind;       /**< pbCurveKind_t */
  int32_t direction;  /**< pbDirection_t: travel direction */
  float a;            /**< m, semi-axis along the curve's own x axis (circle: radius) */
  float b;            /**< m, semi-axis along the curve's own y axis (circle: must equal a) */
  float centerX;      /**< m, world frame */
  float centerY;      /**< m, world frame */
  float rotation;     /**< rad, the curve's x axis from the world x axis */
} pbCurveParams_t;

/** A configured curve; built once by pbCurveInit, read-only afterwards. */
typedef struct {
  pbCurveParams_t params;
  float cosRot, sinRot;   /**< rotation of the curve's frame */
  float perimeter;        /**< m, exact (complete elliptic integral) */
  float kappaMax;         /**< 1/m, largest curvature */
  float kappaMin;         /**< 1/m, smallest curvature */
  /** Quarter-turn table of P = 2 pi sigma / perimeter at diamond angles d = k / INTERVALS. */
  float phase[PB_PHASE_TABLE_INTERVALS + 1];
  /** dP/dd at the same nodes, exact, times the node step 1 / INTERVALS. */
  float phaseSlope[PB_PHASE_TABLE_INTERVALS + 1];
} pbCurve_t;

/** The geometry of the curve at one heading. */
typedef struct {
  float contactX;   /**< m, world frame */
  float contactY;   /**< m, world frame */
  float kappa;      /**< 1/m, curvature (> 0 for either direction) */
  float phase;      /**< rad in [0, 2 pi), increasing along the travel direction */
} pbCurvePoint_t;

/** Check curve parameters without building anything: PB_OK or the offending field's status. */
int32_t pbCurveCheck(const pbCurveParams_t* params);

/** Largest curvature (1/m) of checked curve parameters: max(a,b) / min(a,b)^2. */
float pbCurveKappaMax(const pbCurveParams_t* params);

/**
 * Check the curve parameters and build the phase table.
 * @return PB_OK, or the status naming the offending field.
 */
int32_t pbCurveInit(pbCurve_t* curve, const pbCurveParams_t* params);

/**
 * Geometry in the curve's local frame: centre at the origin, x along the
 * a axis, and mirrored for clockwise travel so that travel is always CCW.
 */
typedef struct {
  float contactX, contactY;  /**< m, local frame */
  float kappa;               /**< 1/m */
  float phase;               /**< rad in [0, 2 pi) */
  float cosTheta, sinTheta;  /**< local heading's unit vector */
} pbCurveLocal_t;

/** Contact point and curvature only (no phase): what a hold prediction needs. */
typedef struct {
  float contactX, contactY;  /**< m, local frame */
  float kappa;               /**< 1/m */
} pbCurveShape_t;

/**
 * Contact point (m, local frame) and curvature (1/m) of a curve of kind `kind` with semi-axes
 * a, b (m) at the local heading whose sine and cosine are s and c: the one statement of this
 * geometry (docs/FORMULAS.md, ellipse geometry), inline because every curve evaluation of the
 * control step runs it. The semi-axes come in as values so that the stores to the outputs do
 * not make the compiler read them again.
 */
static inline __attribute__((always_inline)) void pbCurveShapeOf(int32_t kind, float a, float b,
                                                                 float s, float c,
                                                                 float* contactX,
                                                                 float* contactY, float* kappa) {
  if (kind == PB_CURVE_CIRCLE) {
    *contactX = a * s;
    *contactY = -a * c;
    *kappa = 1.0f / a;
    return;
  }
  const float a2 = a * a;
  const float b2 = b * b;
  /* Support function h: distance from the centre to the tangent line. */
  const float h = sqrtf(a2 * s * s + b2 * c * c);
  *contactX = a2 * s / h;
  *contactY = -b2 * c / h;
  *kappa = h * h * h / (a2 * b2);
}

/** World pose (m, m, rad) to the local frame (m, m, rad). */
void pbCurveToLocal(const pbCurve_t* curve, float x, float y, float theta, float* xl, float* yl,
                    float* thetal);

/** Local point (m) back to the world frame (m). */
void pbCurveFromLocal(const pbCurve_t* curve, float xl, float yl, float* x, float* y);

/** Contact point, curvature and phase for a local heading thetal (rad). */
void pbCurveEvalLocal(const pbCurve_t* curve, float thetal, pbCurveLocal_t* out);

/** Contact point and curvature for a local heading thetal (rad), without the phase table. */
void pbCurveShapeLocal(const pbCurve_t* curve, float thetal, pbCurveShape_t* out);

/** pbCurveShapeLocal for the local heading whose sine and cosine are s, c. */
void pbCurveShapeAt(const pbCurve_t* curve, float s, float c, pbCurveShape_t* out);

/** Contact point, curvature and curve phase for a world heading theta (rad). */
void pbCurveEval(const pbCurve_t* curve, float theta, pbCurvePoint_t* out);

/** Curve phase (rad, [0, 2 pi)) of a world heading theta (rad). */
float pbCurvePhase(const pbCurve_t* curve, float theta);

#endif /* CURVE_H */
