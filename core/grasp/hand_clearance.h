#pragma once
/// @file hand_clearance.h
/// @brief The signed clearance between the hand's collision primitives and the object's cloud:
/// the smallest signed distance from a cloud point to a primitive's surface, negative for the
/// deepest penetration (docs/grasp-quality.md).
///
/// Distances are exact for the three primitive shapes of gaze_primitive_t: sphere |x − c| − r,
/// capsule (distance to the axis segment) − r, box the signed distance to its surface (outside: the
/// Euclidean distance to the box; inside: minus the distance to the nearest face).

#include <gaze/types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace gaze {

struct PosedPrimitive;

/// @brief The clearance of a hand configuration against a cloud.
struct HandClearance {
   /// @brief min over points and primitives of the signed distance, metres; +∞ when there is no
   /// point or no primitive (nothing can collide).
   double clearance = std::numeric_limits<double>::infinity();
   int64_t point = -1;       ///< index of the point that attains it, −1 when none
   int64_t primitive = -1;   ///< index of the primitive that attains it, −1 when none
   size_t penetrating_points = 0;  ///< points strictly inside at least one primitive
};

/// @brief Signed distance from `point` to the surface of `primitive`: > 0 outside, < 0 inside.
double signed_distance(const PosedPrimitive &primitive, const Eigen::Vector3d &point) noexcept;

/// @brief The clearance of the primitives (world frame, as HandModel::primitives() returns them)
/// against `count` cloud points (x y z floats, 3 per point).
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT naming the index for a non-finite point, an unknown
/// shape, a bad pose (check_pose) or a size that is not finite, a radius ≤ 0 or a negative
/// half-length / half-extent; NULL positions with count > 0. [thread-safe]
HandClearance hand_clearance(const std::vector<gaze_primitive_t> &primitives, const float *xyz, size_t count);

/// @brief PosedPrimitive of an ABI primitive, checked as hand_clearance(); `what` names it.
PosedPrimitive posed_primitive(const gaze_primitive_t &primitive, const std::string &what);

} // namespace gaze
