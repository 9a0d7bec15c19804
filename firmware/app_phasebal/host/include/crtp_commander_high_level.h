/**
 * @file crtp_commander_high_level.h
 * Declarations of the high-level commander calls of
 * src/modules/interface/crtp_commander_high_level.h (crazyflie-firmware 2026.08).
 * All return 0 on success.
 */
#ifndef PB_HOST_CRTP_COMMANDER_HIGH_LEVEL_H
#define PB_HOST_CRTP_COMMANDER_HIGH_LEVEL_H

#include <stdbool.h>
#include <stdint.h>

#include "stabilizer_types.h"

bool crtpCommanderHighLevelIsStopped();
int crtpCommanderHighLevelTakeoff(const float absoluteHeight_m, const float duration_s);
int crtpCommanderHighLevelTakeoffYaw(const float absoluteHeight_m, const float duration_s, const float yaw);
int crtpCommanderHighLevelLand(const float absoluteHeight_m, const float duration_s);
int crtpCommanderHighLevelLandYaw(const float absoluteHeight_m, const float duration_s, const float yaw);
int crtpCommanderHighLevelStop();
int crtpCommanderHighLevelGoTo(const float x, const float y, const float z, const float yaw,
                               const float duration_s, const bool relative);
int crtpCommanderHighLevelGoTo2(const float x, const float y, const float z, const float yaw,
                                const float duration_s, const bool relative, const bool linear);
bool crtpCommanderHighLevelIsTrajectoryFinished();
int crtpCommanderHighLevelDefineTrajectory(const uint8_t trajectoryId, const uint8_t type,
                                           const uint32_t offset, const uint8_t nPieces);
int crtpCommanderHighLevelStartTrajectory(const uint8_t trajectoryId, const float timeScale,
                                          const bool relativePosition, const bool relativeYaw,
                                          const bool reversed);

#endif /* PB_HOST_CRTP_COMMANDER_HIGH_LEVEL_H */
