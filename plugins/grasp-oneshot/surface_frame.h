#pragma once
/// @file surface_frame.h
/// @brief The local frame of a surface point (Kopicki et al. 2016, §4.1): z along the normal, x along
/// the principal direction of the larger curvature k1, y = z × x; when the k1 direction is missing or
/// (nearly) parallel to the normal, x falls back to the world axis least aligned with the normal.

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

/// @brief The frame as an isometry with origin `point`.
Eigen::Isometry3d surface_pose(const Eigen::Vector3d &point, const SurfaceFrame &frame) noexcept;

} // namespace gaze::oneshot
