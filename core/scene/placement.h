#pragma once
/// @file placement.h
/// @brief The seeded randomisation of the object's pose (docs/scene.md, "Placement"): a yaw about the
/// world z axis and a horizontal offset within a disc, the same for the same seed on every run.

#include <gaze/types.h>

#include <cstdint>

namespace gaze {

/// @brief A placement: yaw uniform in [yaw_min, yaw_max] (radians), offset uniform over the disc of
/// radius `offset` (metres) about the written position, both drawn from `seed`.
struct ObjectPlacement {
   uint64_t seed = 0;
   double yaw_min = -3.14159265358979323846;
   double yaw_max = 3.14159265358979323846;
   double offset = 0.0;
};

/// @brief What a placement draws: the yaw (rad) and the horizontal offset (m) it adds.
struct PlacementDraw {
   double yaw = 0.0;
   double dx = 0.0, dy = 0.0;
};

/// @brief The draw of `placement`: splitmix64 from `seed` gives u1, u2, u3 in [0, 1) (the top 53 bits
/// of each output over 2^53); yaw = yaw_min + u1 (yaw_max − yaw_min), ρ = offset √u2, φ = 2π u3,
/// (dx, dy) = ρ (cos φ, sin φ).
PlacementDraw placement_draw(const ObjectPlacement &placement) noexcept;

/// @brief `pose` moved by the draw: position + (dx, dy, 0), orientation q_z(yaw) ⊗ q, i.e. turned
/// about the world's vertical axis through the object's origin (an object at rest stays at rest).
gaze_pose_t placed_pose(const gaze_pose_t &pose, const ObjectPlacement &placement) noexcept;

} // namespace gaze
