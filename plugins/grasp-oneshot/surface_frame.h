#pragma once
/// @file surface_frame.h
/// @brief The local frame of a surface point (Kopicki et al. 2016, §4.1): z along the normal, x along
/// the principal direction of the larger curvature k1, y = z × x; when the k1 direction is missing or
/// (nearly) parallel to the normal, x falls back to the world axis least aligned with the normal.
///
/// The k1 direction has no sign of its own. Kopicki's query turns every kernel by 0 or π about the
/// normal for it, which makes a grasp and the same grasp turned over (the power grasp's thumb on top
/// instead of lowest) equally likely. Under gravity they are different grasps, and the world's up
/// (+z, which the ABI guarantees: gaze/types.h, "z axis points up from the table") gives the sign:
/// x is chosen so that the one of x, y
/// nearer the vertical points up. Where the tangent plane is nearly horizontal (both within
/// kGravitySigned of it) that sign is noise, and the query still turns by 0 or π.

#include <Eigen/Geometry>

namespace gaze::oneshot {

/// @brief A point's frame: rotation columns (x, y, z), and whether x came from the k1 direction.
struct SurfaceFrame {
   Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
   bool from_curvature = false;
};

/// @brief Below this length of the k1 direction projected on the tangent plane, the fallback is used.
inline constexpr double kDegenerateDirection = 1e-3;

/// @brief The frame of a point with unit `normal` and k1 direction `direction` (any length; NaN or
/// zero selects the fallback). The normal must be finite and non-zero (it is normalised).
SurfaceFrame surface_frame(const Eigen::Vector3d &normal, const Eigen::Vector3d &direction) noexcept;

/// @brief Below this vertical component of both tangent axes the gravity sign is not trusted.
inline constexpr double kGravitySigned = 0.3;

/// @brief Whether the frame's sign is set by gravity: one of its tangent axes (columns 0, 1) has a
/// vertical component of at least kGravitySigned.
bool gravity_signed(const Eigen::Matrix3d &rotation) noexcept;

/// @brief The frame as an isometry with origin `point`.
Eigen::Isometry3d surface_pose(const Eigen::Vector3d &point, const SurfaceFrame &frame) noexcept;

} // namespace gaze::oneshot
