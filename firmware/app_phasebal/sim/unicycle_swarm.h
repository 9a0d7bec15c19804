/**
 * @file unicycle_swarm.h
 * Host-only simulator: N unicycles at constant speed, each under the C law
 * sampled at the configured rate with a zero-order hold, propagated along
 * exact circular arcs between samples. The plant is integrated in double
 * (it is physics, not drone code); the controller is the float law itself.
 *
 * Communication is ideal here: every agent sees every other agent's phase,
 * computed from that agent's measured pose at the same instant (age 0).
 * The app-in-the-loop simulation models beacons, loss and latency.
 *
 * Measurement latency: the pose the law is given at a sample is the true
 * pose latencyS earlier (the true state propagated backwards along the arcs
 * flown with the turn rates held; before the first sample the agent was at
 * rest at its start pose, as a Crazyflie hovers there).
 */
#ifndef UNICYCLE_SWARM_H
#define UNICYCLE_SWARM_H

#include <stdint.h>

#include "phase_law.h"

/** Telemetry fields recorded per agent per step, in this order. */
enum {
  PB_SIM_X = 0,     /**< m, true position at the sample instant */
  PB_SIM_Y,         /**< m */
  PB_SIM_THETA,     /**< rad, true heading, wrapped to [-pi, pi) */
  PB_SIM_PSI,       /**< rad, curve phase of the true heading */
  PB_SIM_U,         /**< rad/s, turn rate commanded at this sample */
  PB_SIM_E,         /**< m, |e| of the true pose */
  PB_SIM_FIELDS
};

/** Most record rows per control period. */
#define PB_SIM_MAX_SUBSTEPS 100

/** True state of one simulated agent. */
typedef struct {
  double x, y, theta;     /**< m, m, rad */
  float u;                /**< rad/s, turn rate currently held */
  pbLawMemory_t memory;   /**< the law's memory of this agent (zero at the start) */
} pbSimAgent_t;

/**
 * Advance the swarm by nSteps control periods, each flown in `substeps`
 * equal pieces of exact arc and recorded at the start of each piece, so that
 * a slow control loop can still be recorded densely.
 * @param substeps 1..PB_SIM_MAX_SUBSTEPS
 * @param noise    nSteps * nAgents * 3 pose-measurement errors (m, m, rad), or NULL
 * @param latencyS s, age of the measured pose, 0..PB_LAW_HISTORY control periods
 * @param record   nSteps * substeps * nAgents * PB_SIM_FIELDS floats, or NULL
 * @return PB_OK or the first law status that was not PB_OK
 */
int32_t pbSimRun(const pbLaw_t* law, pbSimAgent_t* agents, int32_t nAgents, int32_t nSteps,
                 int32_t substeps, const float* noise, float latencyS, float* record);

#endif /* UNICYCLE_SWARM_H */
