/**
 * @file host_trajectory.h
 * Host model of the high-level commander's trajectories (crazyflie-firmware
 * 2026.08 crtp_commander_high_level.c, planner.c, pptraj.c,
 * pptraj_compressed.c): the 4 KB trajectory memory that cflib's
 * upload_trajectory writes, the 31 trajectory definitions, piecewise poly4d
 * and compressed trajectories (relative, reversed, time-scaled as the
 * firmware allows), and the spiral segment. Positions in m, yaw in rad, time
 * in s on the planner's clock.
 */
#ifndef PB_HOST_TRAJECTORY_H
#define PB_HOST_TRAJECTORY_H

#include <stdbool.h>
#include <stdint.h>

#define PB_TRAJ_MEMORY_SIZE 4096u   /* TRAJECTORY_MEMORY_SIZE */
#define PB_TRAJ_DEFINITIONS 31u     /* NUM_TRAJECTORY_DEFINITIONS */
#define PB_TRAJ_TYPE_POLY4D 0u
#define PB_TRAJ_TYPE_POLY4D_COMPRESSED 1u
#define PB_TRAJ_LOCATION_MEM 1u

/** One evaluation: position (m), velocity (m/s), yaw (rad). */
typedef struct {
  double pos[3], vel[3], yaw;
  bool valid;   /* every number finite */
} pbTrajEval_t;

/** Memory handler of MEM_TYPE_TRAJ: false when out of range, as the firmware. */
bool pbTrajMemWrite(uint32_t offset, const uint8_t* data, uint32_t length);
bool pbTrajMemRead(uint32_t offset, uint8_t* out, uint32_t length);

/** COMMAND_DEFINE_TRAJECTORY: 0, or ENOEXEC for an id out of range. */
int pbTrajDefine(uint8_t id, uint8_t location, uint8_t type, uint32_t offset, uint8_t nPieces);

/**
 * COMMAND_START_TRAJECTORY(_2) from setpoint (pos, yaw) at time t: 0 and
 * *started when the trajectory runs; 0 and !*started for an undefined id
 * (the firmware does nothing and says 0); ENOEXEC for a compressed one with
 * a time scale other than 1 or reversed; EINVAL for a definition that does not
 * fit the memory or a non-finite or non-positive time scale (the firmware
 * would read past its memory).
 */
int pbTrajStart(uint8_t id, float timescale, bool relativePosition, bool relativeYaw,
                bool reversed, const double pos[3], double yaw, double t, bool* started);

/**
 * COMMAND_SPIRAL from setpoint (pos, vel, yaw) at time t (planner.c's
 * plan_spiral_from: one 7th-order piece, angle within +-2 pi, radii >= 0).
 * Returns 0, or EINVAL for a non-positive duration.
 */
int pbTrajSpiral(bool sideways, bool clockwise, float angle, float r0, float rF, float ascent,
                 float duration, const double pos[3], const double vel[3], double yaw, double t);

/** The running trajectory (or spiral) at time t. */
pbTrajEval_t pbTrajEvaluate(double t);
/** True once t is past its end (plan_is_finished). */
bool pbTrajFinished(double t);

#endif /* PB_HOST_TRAJECTORY_H */
