/**
 * @file pb_math.h
 * Single-precision helpers for the control step.
 *
 * The step calls sine/cosine once per peer and one arctangent; newlib's
 * general-purpose versions cost several times what these bounded-domain
 * polynomials do on a Cortex-M4F, and the step budget (1,500 instructions
 * for N = 10) does not allow them. Accuracy is a few float ulps, far below
 * the 1e-4 rad the phase tables promise.
 */
#ifndef PB_MATH_H
#define PB_MATH_H

#include <stdbool.h>

#define PB_PI 3.14159265358979323846f
#define PB_TWO_PI 6.28318530717958647692f
#define PB_HALF_PI 1.57079632679489661923f

/** Largest |x| (rad) the angle helpers accept; beyond it (and for NaN or inf) they answer NaN. */
#define PB_MATH_DOMAIN 1e4f

/** True for a finite float (neither NaN nor +-inf). */
bool pbIsFinite(float x);

/** sin(x) and cos(x) together, rad, for |x| < PB_MATH_DOMAIN (else both NaN). */
void pbSinCos(float x, float* s, float* c);

/** atan2(y, x) in (-pi, pi], rad; returns 0 for (0, 0), NaN if either input is NaN or inf. */
float pbAtan2(float y, float x);

/** x wrapped into [0, 2 pi), rad, for |x| < PB_MATH_DOMAIN (else NaN). */
float pbWrapTwoPi(float x);

/** x wrapped into [-pi, pi), rad, for |x + pi| < PB_MATH_DOMAIN (else NaN). */
float pbWrapPi(float x);

#endif /* PB_MATH_H */
