#pragma once
/// @file hand_collision.h
/// @brief Collision checks of grasp candidates through FCL: the hand against itself, and the hand
/// against obstacles (Γ's points as small spheres, occupied voxels as boxes), at one configuration
/// or along a reach-to-grasp trajectory. Unknown space is not FCL's to judge (RELIABILITY.md): the
/// map's unknown voxels are the swept-volume estimate's business (core/hand/swept_volume.h).

#include "core/hand/hand_model.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace gaze {

/// @brief Obstacles that do not move during a plan, in one FCL broad-phase tree. Immutable once
/// built, so queries are [thread-safe].
class ObstacleSet {
public:
   ObstacleSet();
   ~ObstacleSet();
   ObstacleSet(ObstacleSet &&) noexcept;
   ObstacleSet &operator=(ObstacleSet &&) noexcept;

   /// @brief Each of `count` points (x y z floats) as a sphere of `radius` metres (> 0): a cloud's
   /// surface samples, thickened by about half their spacing so a finger cannot slip between them.
   /// Non-finite points are skipped. @throws Error GAZE_ERROR_INVALID_ARGUMENT for a bad radius.
   static ObstacleSet from_points(const float *xyz, size_t count, double radius);
   /// @brief Each centre (x y z doubles) as an axis-aligned cube of edge `size` (occupied voxels).
   static ObstacleSet from_voxels(const double *centres, size_t count, double size);

   size_t size() const noexcept;
   bool empty() const noexcept { return size() == 0; }

   struct Impl;
   const Impl &impl() const noexcept { return *impl_; }

private:
   std::unique_ptr<Impl> impl_;
};

/// @brief What one configuration of the hand hits.
struct CollisionReport {
   bool colliding = false;
   double max_penetration = 0.0;     ///< deepest overlap found, metres (0 when not colliding)
   double total_penetration = 0.0;   ///< sum of the deepest overlap of each colliding primitive
   uint32_t colliding_primitives = 0;
   std::vector<uint32_t> links;      ///< links with a colliding primitive, ascending, unique
};

/// @brief A pair of the hand's links whose primitives are never tested against each other.
using LinkPair = std::pair<int, int>;

/// @brief The hand's primitives as FCL shapes, with the link pairs that self-collision skips.
/// Immutable after construction: [thread-safe].
class HandCollision {
public:
   /// @brief Builds the shapes of `hand` (which must outlive this object). Link pairs skipped by
   /// self-collision: a link and its parent, and any pair whose primitives overlap with every joint
   /// at 0 (they touch by design, like URDF/SRDF's "default" disabled pairs).
   explicit HandCollision(const HandModel &hand);
   ~HandCollision();
   HandCollision(const HandCollision &) = delete;
   HandCollision &operator=(const HandCollision &) = delete;

   const HandModel &hand() const noexcept { return hand_; }
   /// @brief The skipped pairs (first < second), ascending.
   const std::vector<LinkPair> &skipped_pairs() const noexcept { return skipped_; }

   /// @brief Self-collision at `wrist` with `joints` (joint_count() values, unchecked).
   CollisionReport self_collision(const Eigen::Isometry3d &wrist, const double *joints) const;
   /// @brief The hand at `wrist` with `joints` against `obstacles`.
   CollisionReport against(const ObstacleSet &obstacles, const Eigen::Isometry3d &wrist, const double *joints) const;
   /// @brief The hand swept along waypoints (wrist, joints) against `obstacles`: configurations spaced
   /// so that no primitive point travels more than `step` metres between two checks
   /// (HandModel::travel_bound), the first and last included. Reports the worst configuration's
   /// penetration and the union of the links hit; `first_hit` is the index of the first colliding
   /// segment or −1.
   CollisionReport along(const ObstacleSet &obstacles, const std::vector<Eigen::Isometry3d> &wrists,
                         const std::vector<std::vector<double>> &joints, double step, int *first_hit = nullptr) const;

private:
   struct Shapes;
   const HandModel &hand_;
   std::unique_ptr<Shapes> shapes_;
   std::vector<LinkPair> skipped_;
   std::vector<std::vector<bool>> skip_;  ///< by link index
};

} // namespace gaze
