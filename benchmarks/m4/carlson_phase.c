/**
 * @file carlson_phase.c
 * Float R_F / R_D by Carlson's duplication theorem, iterated until the
 * relative spread of the arguments is below ERRTOL, then a fifth-order
 * series (Carlson 1995). ERRTOL 0.08 (R_F) and 0.05 (R_D) are the classic
 * single-precision choices: truncation error ~1e-7 relative.
 *
 * Arc length from the +a vertex (docs/FORMULAS.md): sigma(t) = b E(t | 1 - a^2/b^2);
 * E(phi + k pi) = 2 k E(m) + E(phi), with E odd in phi.
 */
#include "carlson_phase.h"

#include <math.h>

#include "pb_math.h"

#define RF_ERRTOL 0.08f
#define RD_ERRTOL 0.05f

static float max3Abs(float a, float b, float c) {
  float m = fabsf(a);
  if (fabsf(b) > m) {
    m = fabsf(b);
  }
  if (fabsf(c) > m) {
    m = fabsf(c);
  }
  return m;
}

float carlsonRF(float x, float y, float z) {
  float ave, dx, dy, dz;
  for (;;) {
    ave = (x + y + z) * (1.0f / 3.0f);
    dx = (ave - x) / ave;
    dy = (ave - y) / ave;
    dz = (ave - z) / ave;
    if (max3Abs(dx, dy, dz) <= RF_ERRTOL) {
      break;
    }
    const float sx = sqrtf(x);
    const float sy = sqrtf(y);
    const float sz = sqrtf(z);
    const float lambda = sx * (sy + sz) + sy * sz;
    x = 0.25f * (x + lambda);
    y = 0.25f * (y + lambda);
    z = 0.25f * (z + lambda);
  }
  const float e2 = dx * dy - dz * dz;
  const float e3 = dx * dy * dz;
  return (1.0f + ((1.0f / 24.0f) * e2 - 0.1f - (3.0f / 44.0f) * e3) * e2 + (1.0f / 14.0f) * e3) /
         sqrtf(ave);
}

float carlsonRD(float x, float y, float z) {
  float sum = 0.0f;
  float fac = 1.0f;
  float ave, dx, dy, dz;
  for (;;) {
    ave = 0.2f * (x + y + 3.0f * z);
    dx = (ave - x) / ave;
    dy = (ave - y) / ave;
    dz = (ave - z) / ave;
    if (max3Abs(dx, dy, dz) <= RD_ERRTOL) {
      break;
    }
    const float sx = sqrtf(x);
    const float sy = sqrtf(y);
    const float sz = sqrtf(z);
    const float lambda = sx * (sy + sz) + sy * sz;
    sum += fac / (sz * (z + lambda));
    fac *= 0.25f;
    x = 0.25f * (x + lambda);
    y = 0.25f * (y + lambda);
    z = 0.25f * (z + lambda);
  }
  const float c1 = 3.0f / 14.0f;
  const float c2 = 1.0f / 6.0f;
  const float c3 = 9.0f / 22.0f;
  const float c4 = 3.0f / 26.0f;
  const float c5 = 0.25f * c3;
  const float c6 = 1.5f * c4;
  const float ea = dx * dy;
  const float eb = dz * dz;
  const float ec = ea - eb;
  const float ed = ea - 6.0f * eb;
  const float ee = ed + ec + ec;
  return 3.0f * sum +
         fac * (1.0f + ed * (-c1 + c5 * ed - c6 * dz * ee) + dz * (c2 * ee + dz * (-c3 * ec + dz * c4 * ea))) /
             (ave * sqrtf(ave));
}

float carlsonEllipticE(float phi, float m) {
  float s, c;
  pbSinCos(phi, &s, &c);
  const float x = c * c;
  const float y = 1.0f - m * s * s;
  if (s == 0.0f) {
    return 0.0f;
  }
  return s * carlsonRF(x, y, 1.0f) - (m * (1.0f / 3.0f)) * s * s * s * carlsonRD(x, y, 1.0f);
}

void carlsonCurveInit(carlsonCurve_t* cc, float a, float b) {
  cc->a = a;
  cc->b = b;
  cc->parameter = 1.0f - (a * a) / (b * b);
  cc->halfArc = 2.0f * b * carlsonEllipticE(PB_HALF_PI, cc->parameter);
  cc->toPhase = PB_PI / cc->halfArc;
}

float carlsonPhase(const carlsonCurve_t* cc, float t) {
  const float turns = t * (1.0f / PB_PI);
  const float k = floorf(turns + 0.5f);
  const float phi = t - k * PB_PI;
  const float sigma = k * cc->halfArc + cc->b * carlsonEllipticE(phi, cc->parameter);
  return pbWrapTwoPi(sigma * cc->toPhase);
}
