/**
 * @file baseline_step.h
 * The control step of phase_law.c (pbLawStepWith) with one change: the
 * curve phase is computed on the fly by carlsonPhase (float elliptic
 * integral) instead of the core's phase table. Benchmark code only, to price the table; the
 * harness checks that its output matches pbLawStep to the table's accuracy.
 */
#ifndef BASELINE_STEP_H
#define BASELINE_STEP_H

#include "carlson_phase.h"
#include "phase_law.h"

/** pbLawStep's contract, for an ellipse law, with the phase from cc. */
int32_t baselineLawStep(const pbLaw_t* law, const carlsonCurve_t* cc, pbLawMemory_t* memory,
                        const pbPose_t* pose, const pbPeer_t* peers, int32_t nPeers,
                        pbLawOutput_t* out);

#endif /* BASELINE_STEP_H */
