/**
 * @file carlson_phase.h
 * The baseline the phase table is measured against: the ellipse's curve
 * phase computed on the fly from the incomplete elliptic integral of the
 * second kind, in float, through Carlson's symmetric integrals R_F and R_D
 * (the approach of the source paper, with the eccentric angle taken by
 * atan2 as docs/FORMULAS.md requires). Benchmark code only: the core does not use it.
 */
#ifndef CARLSON_PHASE_H
#define CARLSON_PHASE_H

#include "curve.h"

/** Carlson's R_F(x, y, z), float; x, y, z >= 0, at most one of them 0. */
float carlsonRF(float x, float y, float z);

/** Carlson's R_D(x, y, z), float; x, y >= 0 (not both 0), z > 0. */
float carlsonRD(float x, float y, float z);

/** E(phi | m) for |phi| <= pi/2 and any m < 1 (negative m allowed), float. */
float carlsonEllipticE(float phi, float m);

/** What the on-the-fly phase needs, fixed once per curve. */
typedef struct {
  float a;           /**< m, semi-axis along the local x axis */
  float b;           /**< m, semi-axis along the local y axis */
  float parameter;   /**< m = 1 - a^2/b^2 (negative when a > b) */
  float halfArc;     /**< m, b E(m): arc length of half a turn */
  float toPhase;     /**< rad/m, 2 pi / perimeter */
} carlsonCurve_t;

/** Fix the constants of an ellipse (a, b in m); the perimeter is 4 b E(m). */
void carlsonCurveInit(carlsonCurve_t* cc, float a, float b);

/** Curve phase (rad, [0, 2 pi)) of the eccentric angle t (rad, any value < 1e4). */
float carlsonPhase(const carlsonCurve_t* cc, float t);

#endif /* CARLSON_PHASE_H */
