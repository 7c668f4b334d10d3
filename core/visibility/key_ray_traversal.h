#pragma once
/// @file key_ray_traversal.h
/// @brief Amanatides–Woo 3D DDA over OctoMap keys, with OctoMap's own arithmetic, so that it visits
/// exactly the keys of octomap::OcTreeBaseImpl::computeRayKeys (1.9.x) for the same float segment.
///
/// @note What is replicated, and why it matters for exact agreement with the naive reference:
/// keys are floor(coordinate · (1 / resolution)) + 32768; the direction is (end − origin) in float,
/// divided by its float length; tMax starts at the voxel face in the step direction,
/// keyToCoord(key) + (float)(±resolution / 2), minus the origin, over the direction (double);
/// the next axis is chosen with strict `<` (ties go to the later axis: z before y before x); the walk
/// ends on reaching the end key or when the current voxel's exit lies beyond the segment's length.
/// computeRayKeys leaves the end voxel out; for_each_ray_key() appends it, so a segment visits every
/// voxel it touches, its end voxel included.

#include "core/mapping/dense_grid.h"
#include "core/visibility/ray_camera.h"

#include <array>
#include <cmath>
#include <limits>

namespace gaze {

/// @brief The state of one walk. A key is an int per axis (OctoMap key value, 32768 at the origin).
class KeyRayTraversal {
public:
   KeyRayTraversal(const RaySegment &s, double resolution) noexcept : resolution_(resolution) {
      const double factor = 1.0 / resolution;
      valid_ = true;
      for (int a = 0; a < 3; ++a) {
         const double o = std::floor(factor * static_cast<double>(s.origin[a]));
         const double e = std::floor(factor * static_cast<double>(s.end[a]));
         // Out of OctoMap's key range (or not finite): computeRayKeys refuses the segment. Checked before
         // the cast, which would overflow for huge coordinates.
         if (!(std::fabs(o) < DenseGrid::kKeyOffset + 1.0) || !(std::fabs(e) < DenseGrid::kKeyOffset + 1.0)) {
            valid_ = false;
            key_[a] = key_end_[a] = 0;
            continue;
         }
         key_[a] = static_cast<int>(o) + DenseGrid::kKeyOffset;
         key_end_[a] = static_cast<int>(e) + DenseGrid::kKeyOffset;
         if (key_[a] < 0 || key_[a] >= 2 * DenseGrid::kKeyOffset || key_end_[a] < 0 || key_end_[a] >= 2 * DenseGrid::kKeyOffset)
            valid_ = false;
      }
      single_ = key_ == key_end_;
      if (!valid_ || single_) {
         length_ = 0.0f;
         for (int a = 0; a < 3; ++a) {
            step_[a] = 0;
            t_max_[a] = t_delta_[a] = std::numeric_limits<double>::max();
         }
         return;
      }
      float d[3];
      for (int a = 0; a < 3; ++a) d[a] = s.end[a] - s.origin[a];
      const float norm_sq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      length_ = static_cast<float>(std::sqrt(static_cast<double>(norm_sq)));
      for (int a = 0; a < 3; ++a) d[a] /= length_;
      for (int a = 0; a < 3; ++a) {
         direction_[a] = d[a];
         step_[a] = d[a] > 0.0f ? 1 : (d[a] < 0.0f ? -1 : 0);
         if (step_[a] != 0) {
            double border = (static_cast<double>(key_[a] - DenseGrid::kKeyOffset) + 0.5) * resolution;
            border += static_cast<float>(step_[a] * resolution * 0.5);
            t_max_[a] = (border - static_cast<double>(s.origin[a])) / static_cast<double>(d[a]);
            t_delta_[a] = resolution / std::fabs(static_cast<double>(d[a]));
         } else {
            t_max_[a] = std::numeric_limits<double>::max();
            t_delta_[a] = std::numeric_limits<double>::max();
         }
      }
      origin_ = {static_cast<double>(s.origin[0]), static_cast<double>(s.origin[1]), static_cast<double>(s.origin[2])};
   }

   /// @brief Whether both end points have keys in OctoMap's range (computeRayKeys fails otherwise).
   bool valid() const noexcept { return valid_; }
   /// @brief Whether origin and end share a voxel (the walk is that one voxel).
   bool single() const noexcept { return single_; }
   const std::array<int, 3> &key() const noexcept { return key_; }
   const std::array<int, 3> &key_end() const noexcept { return key_end_; }
   const std::array<int, 3> &step() const noexcept { return step_; }
   /// @brief Segment length, float as OctoMap computes it; t is measured along the unit direction.
   float length() const noexcept { return length_; }
   /// @brief The float unit direction, widened.
   const std::array<double, 3> &direction() const noexcept { return direction_; }
   const std::array<double, 3> &origin() const noexcept { return origin_; }
   /// @brief Per axis: the t of the next face crossing, and the t between crossings.
   const std::array<double, 3> &t_max() const noexcept { return t_max_; }
   const std::array<double, 3> &t_delta() const noexcept { return t_delta_; }
   /// @brief Where the walk leaves the current voxel.
   double exit_t() const noexcept { return std::min(std::min(t_max_[0], t_max_[1]), t_max_[2]); }

   /// @brief Steps into the next voxel; returns the axis crossed.
   int advance() noexcept {
      int dim;
      if (t_max_[0] < t_max_[1])
         dim = t_max_[0] < t_max_[2] ? 0 : 2;
      else
         dim = t_max_[1] < t_max_[2] ? 1 : 2;
      key_[dim] += step_[dim];
      t_max_[dim] += t_delta_[dim];
      return dim;
   }

   /// @brief Takes every face crossing before `t` at once: the state becomes the one the walk has in the
   /// voxel that contains the point at t. Used to skip the stretch outside the dense grid.
   /// @note tMax becomes tMax0 + n · tDelta instead of n repeated additions: the difference is a few
   /// ulps, far below the float rounding of the segment itself.
   void skip_to(double t) noexcept {
      for (int a = 0; a < 3; ++a) {
         if (step_[a] == 0 || !(t_max_[a] < t)) continue;
         const double n = std::floor((t - t_max_[a]) / t_delta_[a]) + 1.0;
         key_[a] += step_[a] * static_cast<int>(n);
         t_max_[a] += n * t_delta_[a];
      }
   }

private:
   double resolution_;
   bool valid_ = false, single_ = false;
   std::array<int, 3> key_{}, key_end_{}, step_{};
   std::array<double, 3> t_max_{}, t_delta_{};
   std::array<double, 3> direction_{}, origin_{};
   float length_ = 0.0f;
};

/// @brief Calls `visit(key)` for each voxel of the segment in order, as computeRayKeys lists them and
/// then the end voxel; stops early when `visit` returns false. Visits nothing for an invalid segment.
template <class Visit>
void for_each_ray_key(const RaySegment &s, double resolution, Visit &&visit) {
   KeyRayTraversal walk(s, resolution);
   if (!walk.valid()) return;
   if (walk.single()) {
      visit(walk.key_end());
      return;
   }
   if (!visit(walk.key())) return;
   for (;;) {
      walk.advance();
      if (walk.key() == walk.key_end()) break;
      if (walk.exit_t() > walk.length()) break;
      if (!visit(walk.key())) return;
   }
   visit(walk.key_end());
}

} // namespace gaze
