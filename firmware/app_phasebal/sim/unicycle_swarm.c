/**
 * @file unicycle_swarm.c
 * Exact-arc zero-order-hold propagation of N unicycles under the C law.
 */
#include "unicycle_swarm.h"

#include <math.h>

#include "pb_math.h"
#include "pb_status.h"

#define SIM_PI 3.14159265358979323846

static double wrapPi(double a) {
  return a - 2.0 * SIM_PI * floor((a + SIM_PI) / (2.0 * SIM_PI));
}

/* Unicycle at speed v holding turn rate u for dt (negative: backwards in
 * time): an exact circular arc. */
static void arc(double* x, double* y, double* theta, double u, double v, double dt) {
  const double theta1 = *theta + u * dt;
  if (fabs(u * dt) > 1e-9) {
    *x += v / u * (sin(theta1) - sin(*theta));
    *y -= v / u * (cos(theta1) - cos(*theta));
  } else {
    *x += v * dt * cos(*theta + 0.5 * u * dt);
    *y += v * dt * sin(*theta + 0.5 * u * dt);
  }
  *theta = theta1;
}

static void propagate(pbSimAgent_t* agent, double v, double dt) {
  arc(&agent->x, &agent->y, &agent->theta, (double)agent->u, v, dt);
  agent->theta = wrapPi(agent->theta);
}

/* The true pose `latency` seconds ago: back along the held arcs, newest
 * first, each one control period; before them the agent was at rest. */
static void delayedPose(const pbSimAgent_t* agent, double v, double period, double latency,
                        double* x, double* y, double* theta) {
  *x = agent->x;
  *y = agent->y;
  *theta = agent->theta;
  const pbLawMemory_t* m = &agent->memory;
  double left = latency;
  int32_t index = m->newest;
  for (int32_t j = 0; j < m->count && left > 0.0; j++) {
    const double piece = (left < period) ? left : period;
    arc(x, y, theta, (double)m->u[index], v, -piece);
    left -= piece;
    index = (index > 0) ? index - 1 : PB_LAW_HISTORY - 1;
  }
  *theta = wrapPi(*theta);
}

static void recordRow(const pbLaw_t* law, const pbSimAgent_t* agent, float* r) {
  const pbPose_t truth = {(float)agent->x, (float)agent->y, (float)agent->theta};
  r[PB_SIM_X] = truth.x;
  r[PB_SIM_Y] = truth.y;
  r[PB_SIM_THETA] = truth.theta;
  r[PB_SIM_PSI] = pbCurvePhase(&law->curve, truth.theta);
  r[PB_SIM_U] = agent->u;
  r[PB_SIM_E] = pbLawTubeError(law, &truth);
}

int32_t pbSimRun(const pbLaw_t* law, pbSimAgent_t* agents, int32_t nAgents, int32_t nSteps,
                 int32_t substeps, const float* noise, float latencyS, float* record) {
  if (law == 0 || agents == 0) {
    return PB_ERR_NULL;
  }
  if (!law->configured) {
    return PB_ERR_NOT_CONFIGURED;
  }
  if (nAgents < 1 || nAgents > PB_MAX_AGENTS || nSteps < 0 || substeps < 1 ||
      substeps > PB_SIM_MAX_SUBSTEPS) {
    return PB_ERR_PEER_COUNT;
  }
  const double v = (double)law->config.speed;
  const double period = 1.0 / (double)law->config.rateHz;
  const double dt = period / (double)substeps;
  /* Written so that NaN fails; the memory reaches PB_LAW_HISTORY periods back. */
  if (!(latencyS >= 0.0f && (double)latencyS <= PB_LAW_HISTORY * period)) {
    return PB_ERR_MEMORY;
  }
  pbPose_t measured[PB_MAX_AGENTS];
  pbPeer_t peers[PB_MAX_AGENTS];
  for (int32_t step = 0; step < nSteps; step++) {
    for (int32_t k = 0; k < nAgents; k++) {
      const float* n = noise ? &noise[((int64_t)step * nAgents + k) * 3] : 0;
      double x, y, theta;
      delayedPose(&agents[k], v, period, (double)latencyS, &x, &y, &theta);
      measured[k].x = (float)x + (n ? n[0] : 0.0f);
      measured[k].y = (float)y + (n ? n[1] : 0.0f);
      measured[k].theta = (float)theta + (n ? n[2] : 0.0f);
      peers[k].phase = pbCurvePhase(&law->curve, measured[k].theta);
      peers[k].ageS = 0.0f;
    }
    for (int32_t k = 0; k < nAgents; k++) {
      pbLawOutput_t out;
      const int32_t status = pbLawStep(law, &agents[k].memory, &measured[k], peers, nAgents, &out);
      if (status != PB_OK) {
        return status;
      }
      agents[k].u = out.u;
    }
    for (int32_t sub = 0; sub < substeps; sub++) {
      for (int32_t k = 0; k < nAgents; k++) {
        if (record) {
          const int64_t row = ((int64_t)step * substeps + sub) * nAgents + k;
          recordRow(law, &agents[k], &record[row * PB_SIM_FIELDS]);
        }
        propagate(&agents[k], v, dt);
      }
    }
  }
  return PB_OK;
}
