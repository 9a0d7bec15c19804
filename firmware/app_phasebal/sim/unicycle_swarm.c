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

/* Unicycle at speed v holding turn rate u for dt: an exact circular arc. */
static void propagate(pbSimAgent_t* agent, double v, double dt) {
  const double u = (double)agent->u;
  const double theta1 = agent->theta + u * dt;
  if (fabs(u * dt) > 1e-9) {
    agent->x += v / u * (sin(theta1) - sin(agent->theta));
    agent->y -= v / u * (cos(theta1) - cos(agent->theta));
  } else {
    agent->x += v * dt * cos(agent->theta + 0.5 * u * dt);
    agent->y += v * dt * sin(agent->theta + 0.5 * u * dt);
  }
  agent->theta = wrapPi(theta1);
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
                 int32_t substeps, const float* noise, float* record) {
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
  const double dt = 1.0 / ((double)law->config.rateHz * (double)substeps);
  pbPose_t measured[PB_MAX_AGENTS];
  pbPeer_t peers[PB_MAX_AGENTS];
  for (int32_t step = 0; step < nSteps; step++) {
    for (int32_t k = 0; k < nAgents; k++) {
      const float* n = noise ? &noise[((int64_t)step * nAgents + k) * 3] : 0;
      measured[k].x = (float)agents[k].x + (n ? n[0] : 0.0f);
      measured[k].y = (float)agents[k].y + (n ? n[1] : 0.0f);
      measured[k].theta = (float)agents[k].theta + (n ? n[2] : 0.0f);
      peers[k].phase = pbCurvePhase(&law->curve, measured[k].theta);
      peers[k].ageS = 0.0f;
    }
    for (int32_t k = 0; k < nAgents; k++) {
      pbLawOutput_t out;
      const int32_t status = pbLawStep(law, &measured[k], agents[k].u, peers, nAgents, &out);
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
