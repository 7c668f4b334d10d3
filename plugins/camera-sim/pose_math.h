#pragma once
/// @file pose_math.h
/// @brief Rotations from gaze quaternions and the pose checks of the simulated camera.

#include <gaze/types.h>

#include <array>
#include <string>

namespace gaze::camera_sim {

/// @brief Largest accepted deviation of |q| from 1 (the host's rule, gaze/types.h).
constexpr double kUnitQuaternionTolerance = 1e-3;

/// @brief A row-major 3 × 3 rotation matrix.
using Rotation = std::array<double, 9>;

/// @brief R(q) of a quaternion x y z w, normalised first (it must not be zero).
Rotation rotation_of(const gaze_quat_t &q) noexcept;

/// @brief R · v.
inline std::array<double, 3> rotate(const Rotation &r, double x, double y, double z) noexcept {
   return {r[0] * x + r[1] * y + r[2] * z, r[3] * x + r[4] * y + r[5] * z, r[6] * x + r[7] * y + r[8] * z};
}

/// @brief Rᵀ · v.
inline std::array<double, 3> rotate_back(const Rotation &r, double x, double y, double z) noexcept {
   return {r[0] * x + r[3] * y + r[6] * z, r[1] * x + r[4] * y + r[7] * z, r[2] * x + r[5] * y + r[8] * z};
}

/// @brief Returns "" when `pose` is finite with |q| within kUnitQuaternionTolerance of 1, else the
/// reason, naming the field under `what` ("camera_pose.orientation: ...").
std::string pose_problem(const gaze_pose_t &pose, const std::string &what);

/// @brief Throws std::invalid_argument with pose_problem()'s text when there is one.
void check_pose(const gaze_pose_t &pose, const std::string &what);

/// @brief Throws std::invalid_argument unless the intrinsics describe a usable pinhole camera
/// (positive size up to 16384², finite positive focal lengths, finite centre, 0 ≤ min < max range).
void check_intrinsics(const gaze_intrinsics_t &intrinsics);

} // namespace gaze::camera_sim
