#pragma once
/// @file pose_check.h
/// @brief Argument checks for poses and views shared by every entry point that takes them.

#include <gaze/types.h>

#include <string>

namespace gaze {

/// @brief Largest accepted deviation of |q| from 1; producers keep 1e-6.
constexpr double kQuaternionNormTolerance = 1e-3;

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `what` when the pose is not finite or its
/// quaternion is not unit length within kQuaternionNormTolerance.
void check_pose(const gaze_pose_t &pose, const std::string &what);

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT unless the intrinsics describe a usable pinhole camera.
void check_intrinsics(const gaze_intrinsics_t &intrinsics, const std::string &what);

} // namespace gaze
