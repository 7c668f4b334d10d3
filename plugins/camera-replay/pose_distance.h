#pragma once
/// @file pose_distance.h
/// @brief How far apart two camera poses are, and which recorded pose answers a requested one.

#include <gaze/types.h>

#include <cstddef>
#include <vector>

namespace gaze::camera_replay {

/// @brief The translation (metres) and rotation angle (radians, in [0, π]) between two poses.
struct PoseDistance {
   double position = 0.0;
   double angle = 0.0;
};

/// @brief |p_a − p_b| and the angle of the rotation from a to b, 2 · atan2(|v|, |w|) of q_a⁻¹ · q_b
/// (q and −q are the same rotation). Both quaternions are normalised first; they must not be zero.
PoseDistance pose_distance(const gaze_pose_t &a, const gaze_pose_t &b) noexcept;

/// @brief `pose` with its quaternion scaled to unit length (it must not be zero).
gaze_pose_t normalised(const gaze_pose_t &pose) noexcept;

/// @brief How close poses must be to count as the same view.
struct PoseTolerance {
   double position = 1e-3; ///< metres
   double angle = 2e-3;    ///< radians: at 0.5 m, the optical axis moves by 1 mm
};

/// @brief The recorded pose nearest to a requested one.
struct PoseMatch {
   std::size_t index = 0;   ///< into the recorded poses
   PoseDistance distance;
   bool within = false;     ///< within both tolerances
};

/// @brief The nearest of `recorded` (not empty) to `requested`, by the larger of position /
/// tolerance.position and angle / tolerance.angle (a zero tolerance counts as 1e-12), ties to the
/// lower index. Used for matching and for naming the nearest frame when none matches.
PoseMatch nearest_pose(const std::vector<gaze_pose_t> &recorded, const gaze_pose_t &requested,
                       const PoseTolerance &tolerance) noexcept;

} // namespace gaze::camera_replay
