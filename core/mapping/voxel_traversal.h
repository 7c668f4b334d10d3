#pragma once
/// @file voxel_traversal.h
/// @brief Internal to DenseIntegrator: our 3D DDA (Amanatides & Woo) over OctoMap keys.

#include "core/mapping/scan_volume.h"

#include <limits>

namespace gaze::mapping {

/// @brief One ray o + t·d, t ∈ [0, 1], from the sensor origin to the end of its free part.
struct Ray {
   double origin[3];
   double direction[3];  ///< end − origin
};

/// @brief Visits the voxels of `ray` from the voxel `start` (a voxel the ray passes, in the key box of
/// `start` and `end`) up to, not including, the voxel `end` that holds the ray's end: calls
/// visit(key, index) for each, where `index` starts at `start_index` and moves by `stride` per axis
/// step, and `key` is tracked only when kWithKeys. With kLimited, stops before the first voxel the ray
/// enters after t_stop.
///
/// @note Boundary crossings are computed from the origin (t_max = (boundary − o) / d), so a traversal
/// started part-way along a ray takes the same steps as one from the origin, up to rounding.
/// @note It counts the steps per axis, so it ends exactly at `end` whatever the rounding; ties go to
/// the later axis, as in OctoMap's computeRayKeys. The step is branch-free: the next axis is as good as
/// random, and a mispredicted branch per step cost four times the rest of the step.
template <bool kWithKeys, bool kLimited, class Visit>
void traverse(const Ray &ray, const Key &start, const Key &end, double resolution, double t_stop, const long stride[3],
              long start_index, Visit &&visit) {
   int step[3], remaining[3];
   long index_step[3];
   double t_max[3], t_delta[3];
   int total = 0;
   constexpr double kNever = std::numeric_limits<double>::infinity();
   for (int a = 0; a < 3; ++a) {
      const double d = ray.direction[a];
      if (end[a] > start[a]) {
         step[a] = 1;
         remaining[a] = end[a] - start[a];
         t_max[a] = ((start[a] - kKeyOffset + 1) * resolution - ray.origin[a]) / d;
         t_delta[a] = resolution / d;
      } else if (end[a] < start[a]) {
         step[a] = -1;
         remaining[a] = start[a] - end[a];
         t_max[a] = ((start[a] - kKeyOffset) * resolution - ray.origin[a]) / d;
         t_delta[a] = -resolution / d;
      } else {
         step[a] = 0;
         remaining[a] = 0;
         t_max[a] = kNever;
         t_delta[a] = kNever;
      }
      index_step[a] = step[a] * stride[a];
      total += remaining[a];
   }
   if (total == 0) return;  // the end lies in the start voxel: nothing before it (OctoMap's rule)
   Key k = start;
   long index = start_index;
   visit(k, index);
   double t0 = t_max[0], t1 = t_max[1], t2 = t_max[2];
   int r0 = remaining[0], r1 = remaining[1], r2 = remaining[2];
   for (int s = 1; s < total; ++s) {
      const bool x_before_y = t0 < t1;
      const double t_xy = x_before_y ? t0 : t1;
      const bool z = !(t_xy < t2);
      if (kLimited && (z ? t2 : t_xy) > t_stop) return;
      const bool x = x_before_y && !z, y = !x_before_y && !z;
      index += x ? index_step[0] : (y ? index_step[1] : index_step[2]);
      if (kWithKeys) {
         k[0] += x ? step[0] : 0;
         k[1] += y ? step[1] : 0;
         k[2] += z ? step[2] : 0;
      }
      r0 -= x;
      r1 -= y;
      r2 -= z;
      // An axis that has made all its steps never steps again.
      t0 = x ? (r0 == 0 ? kNever : t0 + t_delta[0]) : t0;
      t1 = y ? (r1 == 0 ? kNever : t1 + t_delta[1]) : t1;
      t2 = z ? (r2 == 0 ? kNever : t2 + t_delta[2]) : t2;
      visit(k, index);
   }
}

} // namespace gaze::mapping
