#pragma once
/// @file visibility_test_support.h
/// @brief Small helpers of the visibility tests: camera poses, a local I(s), grid ↔ tree copies.

#include "core/mapping/dense_grid.h"
#include "core/visibility/visible_set.h"

#include <gaze/types.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace gaze::test {

/// @brief A camera at `eye` looking at `target` (optical frame: z forward, x right, y down, with the
/// world z axis up in the image). `target` must not lie straight above or below `eye`.
inline gaze_pose_t look_at(const std::array<double, 3> &eye, const std::array<double, 3> &target) {
   std::array<double, 3> z{target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
   const double nz = std::sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
   for (double &c : z) c /= nz;
   std::array<double, 3> x{z[1], -z[0], 0.0};  // z × (0, 0, 1)
   const double nx = std::sqrt(x[0] * x[0] + x[1] * x[1]);
   for (double &c : x) c /= nx;
   const std::array<double, 3> y{z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]};
   // Rotation with columns x, y, z → quaternion (Shepperd).
   const double m00 = x[0], m01 = y[0], m02 = z[0], m10 = x[1], m11 = y[1], m12 = z[1], m20 = x[2], m21 = y[2], m22 = z[2];
   double qw, qx, qy, qz;
   const double trace = m00 + m11 + m22;
   if (trace > 0) {
      const double s = 0.5 / std::sqrt(trace + 1.0);
      qw = 0.25 / s;
      qx = (m21 - m12) * s;
      qy = (m02 - m20) * s;
      qz = (m10 - m01) * s;
   } else if (m00 > m11 && m00 > m22) {
      const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
      qw = (m21 - m12) / s;
      qx = 0.25 * s;
      qy = (m01 + m10) / s;
      qz = (m02 + m20) / s;
   } else if (m11 > m22) {
      const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
      qw = (m02 - m20) / s;
      qx = (m01 + m10) / s;
      qy = 0.25 * s;
      qz = (m12 + m21) / s;
   } else {
      const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
      qw = (m10 - m01) / s;
      qx = (m02 + m20) / s;
      qy = (m12 + m21) / s;
      qz = 0.25 * s;
   }
   gaze_pose_t pose;
   pose.position = {eye[0], eye[1], eye[2]};
   pose.orientation = {qx, qy, qz, qw};
   return pose;
}

/// @brief I(s) of SPEC.md Eqs. 7–12 with OctoMap's default sensor model, clamped (Eq. 8 default).
inline double information_gain(float log_odds) {
   const double l_hit = std::log(0.7 / 0.3), l_miss = std::log(0.4 / 0.6);
   const double l_min = std::log(0.1192 / 0.8808), l_max = std::log(0.971 / 0.029);
   auto p_of = [](double l) { return 1.0 - 1.0 / (1.0 + std::exp(l)); };
   auto entropy = [](double p) { return p <= 0.0 || p >= 1.0 ? 0.0 : -p * std::log(p) - (1.0 - p) * std::log(1.0 - p); };
   const double l = log_odds;
   const double after_hit = std::clamp(l + l_hit, l_min, l_max), after_miss = std::clamp(l + l_miss, l_min, l_max);
   return entropy(p_of(l)) - 0.5 * (entropy(p_of(after_hit)) + entropy(p_of(after_miss)));
}

/// @brief An OcTree holding exactly the grid's known voxels (unknown ones stay absent).
inline void copy_grid_to_tree(const DenseGrid &grid, octomap::OcTree &tree) {
   const auto &lo = grid.min_key();
   const auto &n = grid.size();
   for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
         for (int x = 0; x < n[0]; ++x) {
            const long kx = lo[0] + x, ky = lo[1] + y, kz = lo[2] + z;
            const float v = grid.at(grid.index(kx, ky, kz));
            if (!DenseGrid::known(v)) continue;
            tree.setNodeValue(octomap::OcTreeKey(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                                                 static_cast<octomap::key_type>(kz)),
                              v);
         }
}

} // namespace gaze::test
