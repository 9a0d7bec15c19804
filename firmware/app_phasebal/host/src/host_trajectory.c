/**
 * @file host_trajectory.c
 * Host model of the high-level commander's trajectories (see host_trajectory.h).
 *
 * Formats, as cflib writes them and the firmware reads them:
 *  - poly4d piece: float x[8], y[8], z[8], yaw[8] (coefficients of t^0..t^7),
 *    float duration (s): 132 bytes, little-endian;
 *  - compressed: int16 start x, y, z (mm), yaw (0.1 deg); then pieces of
 *    uint8 types (2 bits per axis x, y, z, yaw: 0, 1, 3 or 7 Bezier control
 *    points after the previous piece's end), uint16 duration (ms), int16
 *    control points; a piece of duration 0 (or the end of memory) ends it.
 * Evaluation follows pptraj.c: a time scale stretches every piece; relative
 * starts shift (and with relative yaw rotate about the origin) the pieces;
 * reversed runs the pieces backwards with their position shift only; past
 * the end the last point is held with zero velocity.
 */
#define _GNU_SOURCE
#include "host_trajectory.h"

#include <errno.h>
#include <math.h>
#include <string.h>

#define PP_SIZE 8
#define POLY4D_BYTES 132u
#define HOST_PI 3.14159265358979323846

typedef struct {
  double p[4][PP_SIZE]; /* x, y, z, yaw coefficients of t^0..t^7 */
  double duration;      /* s */
} poly4d_t;

typedef struct {
  uint8_t location, type;
  uint32_t offset;
  uint8_t nPieces;
} definition_t;

typedef enum { RUN_NONE = 0, RUN_PIECEWISE, RUN_COMPRESSED, RUN_PLANNED } runKind_t;

static uint8_t memory[PB_TRAJ_MEMORY_SIZE];
static definition_t definitions[PB_TRAJ_DEFINITIONS];

static struct {
  runKind_t kind;
  double tBegin, timescale;
  bool reversed;
  uint32_t offset;   /* of the first piece (piecewise) or of the start record (compressed) */
  uint8_t nPieces;
  double shift[3], shiftYaw;
  /* compressed playhead: the current piece, its start (s, relative) and where it lies */
  poly4d_t piece;
  double pieceStart;
  uint32_t pieceAt;  /* offset of its header; 0 once the data has ended */
  double totalDuration;
} run;

static poly4d_t planned; /* the spiral's one piece */

bool pbTrajMemWrite(uint32_t offset, const uint8_t* data, uint32_t length) {
  if (data == NULL || (uint64_t)offset + length > PB_TRAJ_MEMORY_SIZE) {
    return false;
  }
  memcpy(&memory[offset], data, length);
  return true;
}

bool pbTrajMemRead(uint32_t offset, uint8_t* out, uint32_t length) {
  if (out == NULL || (uint64_t)offset + length > PB_TRAJ_MEMORY_SIZE) {
    return false;
  }
  memcpy(out, &memory[offset], length);
  return true;
}

int pbTrajDefine(uint8_t id, uint8_t location, uint8_t type, uint32_t offset, uint8_t nPieces) {
  if (id >= PB_TRAJ_DEFINITIONS) {
    return ENOEXEC;
  }
  definitions[id] = (definition_t){location, type, offset, nPieces};
  return 0;
}

/* --- polynomials ------------------------------------------------------------------------ */
static double polyval(const double c[PP_SIZE], double t) {
  double v = 0.0;
  for (int i = PP_SIZE - 1; i >= 0; i--) {
    v = v * t + c[i];
  }
  return v;
}

static double polyder(const double c[PP_SIZE], double t) {
  double v = 0.0;
  for (int i = PP_SIZE - 1; i >= 1; i--) {
    v = v * t + i * c[i];
  }
  return v;
}

static void readPiece(uint32_t at, poly4d_t* piece) {
  float f[33];
  memcpy(f, &memory[at], sizeof(f));
  for (int axis = 0; axis < 4; axis++) {
    for (int i = 0; i < PP_SIZE; i++) {
      piece->p[axis][i] = f[axis * PP_SIZE + i];
    }
  }
  piece->duration = f[32];
}

/* Position, velocity (per unit of the polynomial's own time) and yaw at u. */
static pbTrajEval_t evalPiece(const poly4d_t* piece, double u, double timeDilation) {
  pbTrajEval_t ev;
  for (int axis = 0; axis < 3; axis++) {
    ev.pos[axis] = polyval(piece->p[axis], u);
    ev.vel[axis] = polyder(piece->p[axis], u) * timeDilation;
  }
  ev.yaw = polyval(piece->p[3], u);
  ev.valid = true;
  return ev;
}

static double normalizeRadians(double a) {
  return a - 2.0 * HOST_PI * floor((a + HOST_PI) / (2.0 * HOST_PI));
}

static void transform(pbTrajEval_t* ev, const double shift[3], double rotation) {
  const double r = normalizeRadians(rotation), c = cos(r), s = sin(r);
  const double px = ev->pos[0], py = ev->pos[1], vx = ev->vel[0], vy = ev->vel[1];
  ev->pos[0] = c * px - s * py + shift[0];
  ev->pos[1] = s * px + c * py + shift[1];
  ev->pos[2] += shift[2];
  ev->vel[0] = c * vx - s * vy;
  ev->vel[1] = s * vx + c * vy;
  ev->yaw += r;
}

/* piecewise_eval / piecewise_eval_reversed at time tr since the start. */
static pbTrajEval_t evalPiecewise(double tr) {
  const double s = run.timescale;
  poly4d_t piece;
  for (int k = 0; k < run.nPieces; k++) {
    const int cursor = run.reversed ? run.nPieces - 1 - k : k;
    readPiece(run.offset + (uint32_t)cursor * POLY4D_BYTES, &piece);
    if (tr <= piece.duration * s) {
      pbTrajEval_t ev;
      if (run.reversed) {
        ev = evalPiece(&piece, piece.duration - tr / s, -1.0 / s);
        for (int i = 0; i < 3; i++) {
          ev.pos[i] += run.shift[i];
        }
      } else {
        ev = evalPiece(&piece, tr / s, 1.0 / s);
        transform(&ev, run.shift, run.shiftYaw);
      }
      return ev;
    }
    tr -= piece.duration * s;
  }
  pbTrajEval_t ev;
  if (run.reversed) {
    readPiece(run.offset, &piece);
    ev = evalPiece(&piece, 0.0, 0.0);
    for (int i = 0; i < 3; i++) {
      ev.pos[i] += run.shift[i];
    }
  } else {
    readPiece(run.offset + (uint32_t)(run.nPieces - 1) * POLY4D_BYTES, &piece);
    ev = evalPiece(&piece, piece.duration, 0.0);
    transform(&ev, run.shift, run.shiftYaw);
  }
  memset(ev.vel, 0, sizeof(ev.vel));
  return ev;
}

/* --- compressed trajectories ------------------------------------------------------------- */
static const uint8_t controlPoints[4] = {0, 1, 3, 7};
#define DISTANCE_SCALE 1000.0
#define ANGLE_SCALE (1800.0 / HOST_PI)

static bool readInt16(uint32_t at, int16_t* v) {
  if (at + 2u > PB_TRAJ_MEMORY_SIZE) {
    return false;
  }
  *v = (int16_t)(memory[at] | (memory[at + 1] << 8));
  return true;
}

/* Bezier control points cp[0..n-1] over duration d -> coefficients of t^0..t^7 (polybezier). */
static void bezierToPoly(double c[PP_SIZE], const double* cp, int n, double d) {
  static const double binom[8][8] = {
      {1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1}, {1, 5, 10, 10, 5, 1},
      {1, 6, 15, 20, 15, 6, 1}, {1, 7, 21, 35, 35, 21, 7, 1}};
  memset(c, 0, sizeof(double) * PP_SIZE);
  const int deg = n - 1;
  double scale = 1.0;
  for (int k = 0; k <= deg; k++) {
    double sum = 0.0;
    for (int i = 0; i <= k; i++) {
      sum += (((k - i) % 2) ? -1.0 : 1.0) * binom[k][i] * cp[i];
    }
    c[k] = binom[deg][k] * sum / scale;
    scale *= d;
  }
}

/* The piece whose header is at `at`, starting where `prev` ended; false past the end. */
static bool loadCompressedPiece(uint32_t at, const double prevPos[3], double prevYaw,
                                poly4d_t* piece, uint32_t* next) {
  memset(piece, 0, sizeof(*piece));
  int16_t raw;
  if (at == 0u || at + 3u > PB_TRAJ_MEMORY_SIZE || !readInt16(at + 1u, &raw) || raw == 0) {
    /* ended: hold the last point (a constant polynomial) */
    for (int i = 0; i < 3; i++) {
      piece->p[i][0] = prevPos[i];
    }
    piece->p[3][0] = prevYaw;
    *next = 0u;
    return false;
  }
  const uint8_t types = memory[at];
  piece->duration = (uint16_t)raw / 1000.0;
  uint32_t ptr = at + 3u;
  for (int axis = 0; axis < 4; axis++) {
    const int n = controlPoints[(types >> (2 * axis)) & 0x03] + 1;
    double cp[PP_SIZE];
    cp[0] = axis < 3 ? prevPos[axis] : prevYaw;
    for (int i = 1; i < n; i++) {
      int16_t v;
      if (!readInt16(ptr, &v)) {
        v = 0;
      }
      ptr += 2u;
      cp[i] = v / (axis < 3 ? DISTANCE_SCALE : ANGLE_SCALE);
    }
    bezierToPoly(piece->p[axis], cp, n, piece->duration);
  }
  *next = ptr;
  return true;
}

static void compressedRewind(void) {
  int16_t v[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; i++) {
    (void)readInt16(run.offset + 2u * (uint32_t)i, &v[i]);
  }
  const double pos[3] = {v[0] / DISTANCE_SCALE, v[1] / DISTANCE_SCALE, v[2] / DISTANCE_SCALE};
  uint32_t next;
  run.pieceAt = run.offset + 8u;
  run.pieceStart = 0.0;
  if (!loadCompressedPiece(run.pieceAt, pos, v[3] / ANGLE_SCALE, &run.piece, &next)) {
    run.pieceAt = 0u;
  }
}

static void compressedAdvance(void) {
  const pbTrajEval_t end = evalPiece(&run.piece, run.piece.duration, 1.0);
  uint32_t next = 0u;
  const uint32_t header = run.pieceAt;
  /* the next header follows this piece's control points */
  poly4d_t tmp;
  const double zero[3] = {0.0, 0.0, 0.0};
  (void)loadCompressedPiece(header, zero, 0.0, &tmp, &next);
  run.pieceStart += run.piece.duration;
  run.pieceAt = next;
  if (!loadCompressedPiece(next, end.pos, end.yaw, &run.piece, &next)) {
    run.pieceAt = 0u;
  }
}

static double compressedDuration(void) {
  double total = 0.0;
  uint32_t at = run.offset + 8u;
  const double zero[3] = {0.0, 0.0, 0.0};
  poly4d_t piece;
  for (int guard = 0; guard < (int)PB_TRAJ_MEMORY_SIZE && at != 0u; guard++) {
    uint32_t next;
    if (!loadCompressedPiece(at, zero, 0.0, &piece, &next)) {
      break;
    }
    total += piece.duration;
    at = next;
  }
  return total;
}

static pbTrajEval_t evalCompressed(double tr) {
  if (tr < run.pieceStart) {
    compressedRewind();
  }
  for (int guard = 0; guard < (int)PB_TRAJ_MEMORY_SIZE && run.pieceAt != 0u &&
                      tr >= run.pieceStart + run.piece.duration;
       guard++) {
    compressedAdvance();
  }
  pbTrajEval_t ev = evalPiece(&run.piece, tr - run.pieceStart, 1.0);
  for (int i = 0; i < 3; i++) {
    ev.pos[i] += run.shift[i];
  }
  return ev;
}

/* --- starting ------------------------------------------------------------------------------ */
static double shortestSignedAngle(double from, double to) {
  return normalizeRadians(to - from);
}

int pbTrajStart(uint8_t id, float timescale, bool relativePosition, bool relativeYaw,
                bool reversed, const double pos[3], double yaw, double t, bool* started) {
  *started = false;
  if (id >= PB_TRAJ_DEFINITIONS || definitions[id].location != PB_TRAJ_LOCATION_MEM) {
    return 0; /* not defined: the firmware does nothing and answers 0 */
  }
  const definition_t* def = &definitions[id];
  if (def->type == PB_TRAJ_TYPE_POLY4D) {
    if (!(timescale > 0.0f) || !isfinite(timescale) || def->nPieces == 0 ||
        (uint64_t)def->offset + (uint64_t)def->nPieces * POLY4D_BYTES > PB_TRAJ_MEMORY_SIZE) {
      return EINVAL;
    }
    run.kind = RUN_PIECEWISE;
    run.nPieces = def->nPieces;
  } else if (def->type == PB_TRAJ_TYPE_POLY4D_COMPRESSED) {
    if (timescale != 1.0f || reversed) {
      return ENOEXEC;
    }
    if ((uint64_t)def->offset + 8u > PB_TRAJ_MEMORY_SIZE) {
      return EINVAL;
    }
    run.kind = RUN_COMPRESSED;
  } else {
    return 0; /* an unknown type: nothing happens, as in the firmware */
  }
  run.offset = def->offset;
  run.timescale = timescale;
  run.reversed = reversed && run.kind == RUN_PIECEWISE;
  run.tBegin = t;
  memset(run.shift, 0, sizeof(run.shift));
  run.shiftYaw = 0.0;
  if (run.kind == RUN_COMPRESSED) {
    compressedRewind();
    run.totalDuration = compressedDuration();
  }
  if (relativePosition) {
    const pbTrajEval_t init = run.kind == RUN_COMPRESSED ? evalCompressed(0.0) : evalPiecewise(0.0);
    for (int i = 0; i < 3; i++) {
      run.shift[i] = pos[i] - init.pos[i];
    }
    if (relativeYaw && run.kind == RUN_PIECEWISE) {
      run.shiftYaw = shortestSignedAngle(normalizeRadians(init.yaw), normalizeRadians(yaw));
    }
  }
  *started = true;
  return 0;
}

/* --- the spiral (planner.c plan_spiral_from) ----------------------------------------------- */
/* Coefficients of the 7th-order piece with position, velocity, acceleration given and zero
 * jerk at both ends of [0, T] (piecewise_plan_7th_order_no_jerk). */
static void plan7thNoJerk(double c[PP_SIZE], double T, double p0, double v0, double a0,
                          double p1, double v1, double a1) {
  c[0] = p0;
  c[1] = v0;
  c[2] = a0 / 2.0;
  c[3] = 0.0;
  double m[4][5] = {
      {pow(T, 4), pow(T, 5), pow(T, 6), pow(T, 7), p1 - (p0 + v0 * T + c[2] * T * T)},
      {4 * pow(T, 3), 5 * pow(T, 4), 6 * pow(T, 5), 7 * pow(T, 6), v1 - (v0 + a0 * T)},
      {12 * T * T, 20 * pow(T, 3), 30 * pow(T, 4), 42 * pow(T, 5), a1 - a0},
      {24 * T, 60 * T * T, 120 * pow(T, 3), 210 * pow(T, 4), 0.0},
  };
  for (int col = 0; col < 4; col++) { /* Gaussian elimination with partial pivoting */
    int best = col;
    for (int r = col + 1; r < 4; r++) {
      if (fabs(m[r][col]) > fabs(m[best][col])) {
        best = r;
      }
    }
    for (int k = 0; k < 5; k++) {
      const double tmp = m[col][k];
      m[col][k] = m[best][k];
      m[best][k] = tmp;
    }
    for (int r = 0; r < 4; r++) {
      if (r != col) {
        const double f = m[r][col] / m[col][col];
        for (int k = col; k < 5; k++) {
          m[r][k] -= f * m[col][k];
        }
      }
    }
  }
  for (int i = 0; i < 4; i++) {
    c[4 + i] = m[i][4] / m[i][i];
  }
}

int pbTrajSpiral(bool sideways, bool clockwise, float angle, float r0, float rF, float ascent,
                 float duration, const double pos[3], const double vel[3], double yaw, double t) {
  (void)vel;
  if (!(duration > 0.0f)) {
    return EINVAL;
  }
  const double phi = fmax(fmin((double)angle, 2.0 * HOST_PI), -2.0 * HOST_PI);
  const double ra = fmax((double)r0, 0.0), rb = fmax((double)rF, 0.0), T = (double)duration;
  const double rise = (double)ascent;
  const double sense = clockwise ? 1.0 : -1.0;
  const double omz = -sense * phi / T, dz = rise / T, dr = (rb - ra) / T;
  const double phi0 = normalizeRadians(yaw), phiF = phi0 - sense * phi;
  const double c0 = cos(phi0), s0 = sin(phi0), cF = cos(phiF), sF = sin(phiF);
  double xc, yc, dx0, ddx0, xF, dxF, ddxF, dy0, ddy0, yF, dyF, ddyF;
  if (sideways) {
    xc = pos[0] + sense * ra * c0;
    yc = pos[1] + sense * ra * s0;
    dx0 = sense * (ra * s0 * omz - dr * c0);
    ddx0 = sense * (ra * c0 * omz * omz + 2 * dr * s0 * omz);
    xF = -sense * rb * cF;
    dxF = sense * (rb * sF * omz - dr * cF);
    ddxF = sense * (rb * cF * omz * omz + 2 * dr * sF * omz);
    dy0 = sense * (-ra * c0 * omz - dr * s0);
    ddy0 = sense * (ra * s0 * omz * omz - 2 * dr * c0 * omz);
    yF = -sense * rb * sF;
    dyF = sense * (-rb * cF * omz - dr * sF);
    ddyF = sense * (rb * sF * omz * omz - 2 * dr * cF * omz);
  } else {
    xc = pos[0] + sense * ra * s0;
    yc = pos[1] - sense * ra * c0;
    dx0 = -sense * (ra * c0 * omz + dr * s0);
    ddx0 = sense * (ra * s0 * omz * omz - 2 * dr * c0 * omz);
    xF = -sense * rb * sF;
    dxF = -sense * (rb * cF * omz + dr * sF);
    ddxF = sense * (rb * sF * omz * omz - 2 * dr * cF * omz);
    dy0 = sense * (-ra * s0 * omz + dr * c0);
    ddy0 = sense * (-ra * c0 * omz * omz - 2 * dr * s0 * omz);
    yF = sense * rb * cF;
    dyF = sense * (-rb * sF * omz + dr * cF);
    ddyF = sense * (-rb * cF * omz * omz - 2 * dr * sF * omz);
  }
  planned.duration = T;
  plan7thNoJerk(planned.p[0], T, pos[0], dx0, ddx0, xc + xF, dxF, ddxF);
  plan7thNoJerk(planned.p[1], T, pos[1], dy0, ddy0, yc + yF, dyF, ddyF);
  plan7thNoJerk(planned.p[2], T, pos[2], dz, 0.0, pos[2] + rise, dz, 0.0);
  plan7thNoJerk(planned.p[3], T, phi0, omz, 0.0, phiF, omz, 0.0);
  run.kind = RUN_PLANNED;
  run.tBegin = t;
  run.timescale = 1.0;
  run.reversed = false;
  return 0;
}

/* --- evaluation ---------------------------------------------------------------------------- */
pbTrajEval_t pbTrajEvaluate(double t) {
  pbTrajEval_t ev = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.0, false};
  const double tr = t - run.tBegin;
  if (run.kind == RUN_PIECEWISE) {
    ev = evalPiecewise(tr);
  } else if (run.kind == RUN_COMPRESSED) {
    ev = evalCompressed(tr);
  } else if (run.kind == RUN_PLANNED) {
    ev = evalPiece(&planned, fmin(tr, planned.duration), 1.0);
    if (tr >= planned.duration) {
      memset(ev.vel, 0, sizeof(ev.vel));
    }
  } else {
    return ev;
  }
  ev.valid = isfinite(ev.yaw);
  for (int i = 0; i < 3; i++) {
    ev.valid = ev.valid && isfinite(ev.pos[i]) && isfinite(ev.vel[i]);
  }
  return ev;
}

bool pbTrajFinished(double t) {
  const double tr = t - run.tBegin;
  if (run.kind == RUN_PIECEWISE) {
    double total = 0.0;
    poly4d_t piece;
    for (int k = 0; k < run.nPieces; k++) {
      readPiece(run.offset + (uint32_t)k * POLY4D_BYTES, &piece);
      total += piece.duration;
    }
    return tr >= total * run.timescale;
  }
  if (run.kind == RUN_COMPRESSED) {
    return tr >= run.totalDuration;
  }
  if (run.kind == RUN_PLANNED) {
    return tr >= planned.duration;
  }
  return true;
}
