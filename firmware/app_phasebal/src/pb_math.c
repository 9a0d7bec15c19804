/**
 * @file pb_math.c
 * Bounded-domain float sine/cosine and arctangent (see pb_math.h for why).
 */
#include "pb_math.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

/* pi/2 split for Cody-Waite reduction: hi and mid have few significant bits,
 * so k * hi and k * mid are exact for |k| < 2^13 (|x| < 1e4). */
static const float PIO2_HI = 1.5703125f;
static const float PIO2_MID = 4.839897155761719e-4f;
static const float PIO2_LO = -1.6292068494294654e-7f;
static const float TWO_OVER_PI = 0.636619772367581343f;

bool pbIsFinite(float x) {
  uint32_t bits;
  memcpy(&bits, &x, sizeof(bits));
  /* Exponent all ones: inf or NaN. Checked on the bits so that it holds
   * under any floating-point optimisation flags. */
  return (bits & 0x7f800000u) != 0x7f800000u;
}

void pbSinCos(float x, float* s, float* c) {
  if (!(fabsf(x) < PB_MATH_DOMAIN)) {
    /* NaN, infinite or out of domain: no plausible angle comes out of it
     * (the float-to-int conversion below would be undefined, too). */
    *s = NAN;
    *c = NAN;
    return;
  }
  const float kf = x * TWO_OVER_PI;
  const int32_t k = (int32_t)(kf >= 0.0f ? kf + 0.5f : kf - 0.5f);
  const float fk = (float)k;
  const float r = ((x - fk * PIO2_HI) - fk * PIO2_MID) - fk * PIO2_LO;
  const float r2 = r * r;
  /* Taylor coefficients; on |r| <= pi/4 the first omitted terms are < 2e-9. */
  const float sr = r + r * r2 * (-1.6666667163e-01f + r2 * (8.3333337680e-03f +
                   r2 * (-1.9841270114e-04f + r2 * 2.7557314297e-06f)));
  const float cr = 1.0f + r2 * (-0.5f + r2 * (4.1666667908e-02f + r2 * (-1.3888889225e-03f +
                   r2 * (2.4801587642e-05f + r2 * -2.7557314297e-07f))));
  switch (k & 3) {
    case 0: *s = sr;  *c = cr;  break;
    case 1: *s = cr;  *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
  }
}

/* atan on |w| <= tan(pi/8): Taylor series to w^15, first omitted term < 2e-8. */
static float atanSmall(float w) {
  const float w2 = w * w;
  return w + w * w2 * (-1.0f / 3.0f + w2 * (1.0f / 5.0f + w2 * (-1.0f / 7.0f + w2 * (1.0f / 9.0f +
         w2 * (-1.0f / 11.0f + w2 * (1.0f / 13.0f + w2 * (-1.0f / 15.0f)))))));
}

float pbAtan2(float y, float x) {
  if (!pbIsFinite(x) || !pbIsFinite(y)) {
    /* NaN stays NaN; an infinite side has no meaningful angle for a pose. */
    return NAN;
  }
  const float ax = fabsf(x);
  const float ay = fabsf(y);
  if (ax == 0.0f && ay == 0.0f) {
    return 0.0f;
  }
  const bool steep = ay > ax;
  const float z = steep ? ax / ay : ay / ax; /* in [0, 1] */
  /* Reduce [tan(pi/8), 1] to |w| <= tan(pi/8): atan z = pi/4 + atan((z-1)/(z+1)). */
  float a;
  if (z > 0.41421356237f) {
    a = 0.25f * PB_PI + atanSmall((z - 1.0f) / (z + 1.0f));
  } else {
    a = atanSmall(z);
  }
  if (steep) {
    a = PB_HALF_PI - a;
  }
  if (x < 0.0f) {
    a = PB_PI - a;
  }
  return (y < 0.0f) ? -a : a;
}

float pbWrapTwoPi(float x) {
  /* Outside the documented domain (and for NaN or inf) the float-to-int
   * conversion below would be undefined, and 0 would be a plausible heading:
   * answer NaN, which every caller treats as an error. */
  if (!(fabsf(x) < PB_MATH_DOMAIN)) {
    return NAN;
  }
  /* Floor by truncation (one VCVT): newlib's floorf is a software routine. */
  const float q = x * (1.0f / PB_TWO_PI);
  float k = (float)(int32_t)q;
  if (k > q) {
    k -= 1.0f;
  }
  float w = x - PB_TWO_PI * k;
  /* Rounding can land exactly on 2 pi or a hair below 0. */
  if (w >= PB_TWO_PI || w < 0.0f) {
    w = 0.0f;
  }
  return w;
}

float pbWrapPi(float x) {
  return pbWrapTwoPi(x + PB_PI) - PB_PI;
}
