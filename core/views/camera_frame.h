#pragma once
/// @file camera_frame.h
/// @brief Camera frames: quaternion ↔ rotation matrix, the optical axis of a pose, and look_at.
///
/// Conventions (docs/views-and-entropy.md): a pose maps child → world, p_world = R(q) p_child + t;
/// quaternions are stored x, y, z, w (gaze_quat_t, Eigen's coefficient order); a camera's child frame
/// is the optical frame, z forward along the optical axis, x right and y down in the image. The world
/// z axis points up from the table.

#include <gaze/types.h>

#include <Eigen/Core>

namespace gaze {

/// @brief The world's up direction, the default up hint of look_at.
inline constexpr gaze_vec3_t kWorldUp = {0.0, 0.0, 1.0};

/// @brief The vector as an Eigen column.
inline Eigen::Vector3d to_eigen(const gaze_vec3_t &v) noexcept { return {v.x, v.y, v.z}; }
/// @brief The Eigen column as a gaze_vec3_t.
inline gaze_vec3_t to_vec3(const Eigen::Vector3d &v) noexcept { return {v.x(), v.y(), v.z()}; }

/// @brief R(q), whose columns are the child frame's axes in the world frame. `q` is normalised first,
/// so a quaternion accepted by check_pose (|q| within 1e-3 of 1) gives an orthonormal matrix.
/// Throws GAZE_ERROR_INVALID_ARGUMENT if `q` is not finite or is zero.
Eigen::Matrix3d rotation_matrix(const gaze_quat_t &q);

/// @brief The unit quaternion of a rotation matrix, with the sign fixed so that w ≥ 0 (and, when
/// w = 0, the first non-zero of x, y, z positive): q and −q are the same rotation, and one fixed
/// representative makes round trips and files reproducible.
/// Throws GAZE_ERROR_INVALID_ARGUMENT unless `rotation` is finite, orthonormal within 1e-6 and has
/// determinant +1.
gaze_quat_t quaternion_from_rotation(const Eigen::Matrix3d &rotation);

/// @brief `q` scaled to unit length with the sign rule of quaternion_from_rotation. Throws
/// GAZE_ERROR_INVALID_ARGUMENT if `q` is not finite or is zero.
gaze_quat_t canonical_quaternion(const gaze_quat_t &q);

/// @brief The camera's optical axis (its frame's z axis) in the world frame: the viewing direction
/// v_k of Eq. 2 under `view_direction = optical_axis`.
Eigen::Vector3d optical_axis(const gaze_pose_t &pose);

/// @brief The camera pose at `eye` whose optical axis points at `target`, with the image's down
/// direction (y) as close to −`up_hint` as the axis allows, so with the default hint the image is
/// upright and y has a downward world component.
/// @note When the optical axis is parallel to the hint (within 1e-6 rad, e.g. the eye directly above
/// the target), the hint is replaced by the world axis least aligned with the optical axis, x before
/// y before z: looking straight down with the default hint, the image's up is world +x. The frame is
/// always finite and orthonormal.
/// Throws GAZE_ERROR_INVALID_ARGUMENT naming eye, target or up_hint when one is not finite, when
/// eye and target coincide, or when up_hint is zero.
gaze_pose_t look_at(const gaze_vec3_t &eye, const gaze_vec3_t &target, const gaze_vec3_t &up_hint = kWorldUp);

} // namespace gaze
