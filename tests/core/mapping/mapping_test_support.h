#pragma once
/// @file mapping_test_support.h
/// @brief A tabletop scene ray-cast analytically into depth frames, and voxel-by-voxel comparisons of
/// occupancy maps; shared by the mapping tests and bench/bench_integrate.cpp.

#include "core/mapping/dense_grid.h"

#include <gaze/types.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace gaze::test {

/// @brief An axis-aligned box [lo, hi].
struct SceneBox {
   std::array<double, 3> lo, hi;
};
/// @brief A capped cylinder with a vertical axis through (x, y), from z0 to z1.
struct SceneCylinder {
   double x, y, radius, z0, z1;
};

/// @brief A table top z = 0 of half-extents table_half about the origin, a floor at floor_z, and boxes
/// and cylinders on the table.
struct TabletopScene {
   std::array<double, 2> table_half{0.5, 0.4};
   double floor_z = -0.75;
   std::vector<SceneBox> boxes;
   std::vector<SceneCylinder> cylinders;

   /// @brief A mug-sized object at the origin: a cylinder r 4 cm, h 10 cm, with a box handle.
   static TabletopScene mug() {
      TabletopScene s;
      s.cylinders.push_back({0.0, 0.0, 0.04, 0.0, 0.10});
      s.boxes.push_back({{0.038, -0.006, 0.025}, {0.075, 0.006, 0.085}});
      return s;
   }

   /// @brief Ray parameter s ≥ 1e-9 of the first hit of o + s·d, or +inf.
   double cast(const std::array<double, 3> &o, const std::array<double, 3> &d) const {
      double best = std::numeric_limits<double>::infinity();
      if (d[2] < 0) {
         const double t = -o[2] / d[2];
         if (std::fabs(o[0] + t * d[0]) <= table_half[0] && std::fabs(o[1] + t * d[1]) <= table_half[1]) best = t;
         else best = (floor_z - o[2]) / d[2];
      }
      for (const SceneBox &b : boxes) {
         double t0 = 0, t1 = best;
         bool hit = true;
         for (int a = 0; a < 3 && hit; ++a) {
            if (d[a] == 0) {
               hit = o[a] >= b.lo[a] && o[a] <= b.hi[a];
               continue;
            }
            double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            hit = t0 <= t1;
         }
         if (hit && t0 > 1e-9 && t0 < best) best = t0;
      }
      for (const SceneCylinder &c : cylinders) {
         const double ox = o[0] - c.x, oy = o[1] - c.y;
         const double qa = d[0] * d[0] + d[1] * d[1], qb = 2 * (ox * d[0] + oy * d[1]),
                      qc = ox * ox + oy * oy - c.radius * c.radius;
         const double disc = qb * qb - 4 * qa * qc;
         if (qa > 0 && disc >= 0) {
            const double t = (-qb - std::sqrt(disc)) / (2 * qa);
            const double z = o[2] + t * d[2];
            if (t > 1e-9 && t < best && z >= c.z0 && z <= c.z1) best = t;
         }
         if (d[2] != 0) {
            const double t = (c.z1 - o[2]) / d[2];
            const double x = o[0] + t * d[0] - c.x, y = o[1] + t * d[1] - c.y;
            if (t > 1e-9 && t < best && x * x + y * y <= c.radius * c.radius) best = t;
         }
      }
      return best;
   }
};

/// @brief The optical-frame pose (z forward, x right, y down) of a camera at `eye` looking at `target`.
inline gaze_pose_t look_at(const std::array<double, 3> &eye, const std::array<double, 3> &target) {
   auto normalized = [](std::array<double, 3> v) {
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      return std::array<double, 3>{v[0] / n, v[1] / n, v[2] / n};
   };
   auto cross = [](const std::array<double, 3> &a, const std::array<double, 3> &b) {
      return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
   };
   const auto z = normalized({target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]});
   const auto x = normalized(cross(z, {0, 0, 1}));
   const auto y = cross(z, x);
   // Rotation matrix with columns x, y, z → quaternion (Shepperd).
   const double m00 = x[0], m01 = y[0], m02 = z[0], m10 = x[1], m11 = y[1], m12 = z[1], m20 = x[2], m21 = y[2], m22 = z[2];
   gaze_quat_t q;
   const double trace = m00 + m11 + m22;
   if (trace > 0) {
      const double s = 0.5 / std::sqrt(trace + 1.0);
      q = {(m21 - m12) * s, (m02 - m20) * s, (m10 - m01) * s, 0.25 / s};
   } else if (m00 > m11 && m00 > m22) {
      const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
      q = {0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s};
   } else if (m11 > m22) {
      const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
      q = {(m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s};
   } else {
      const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
      q = {(m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s};
   }
   return gaze_pose_t{{eye[0], eye[1], eye[2]}, q};
}

/// @brief A depth image of the scene; owns its pixels, `frame` points into them.
struct RenderedFrame {
   std::vector<float> depth;
   gaze_depth_frame_t frame{};
};

/// @brief Renders the scene through `intrinsics` from `pose`; misses and out-of-range depths are 0.
inline RenderedFrame render(const TabletopScene &scene, const gaze_intrinsics_t &k, const gaze_pose_t &pose) {
   const gaze_quat_t &q = pose.orientation;
   // Rotation matrix of the quaternion (x, y, z, w).
   const double r[3][3] = {{1 - 2 * (q.y * q.y + q.z * q.z), 2 * (q.x * q.y - q.z * q.w), 2 * (q.x * q.z + q.y * q.w)},
                           {2 * (q.x * q.y + q.z * q.w), 1 - 2 * (q.x * q.x + q.z * q.z), 2 * (q.y * q.z - q.x * q.w)},
                           {2 * (q.x * q.z - q.y * q.w), 2 * (q.y * q.z + q.x * q.w), 1 - 2 * (q.x * q.x + q.y * q.y)}};
   RenderedFrame out;
   out.depth.assign(static_cast<size_t>(k.width) * k.height, 0.0f);
   const std::array<double, 3> o{pose.position.x, pose.position.y, pose.position.z};
   for (uint32_t v = 0; v < k.height; ++v)
      for (uint32_t u = 0; u < k.width; ++u) {
         const double c[3] = {(u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0};
         const std::array<double, 3> d{r[0][0] * c[0] + r[0][1] * c[1] + r[0][2] * c[2],
                                       r[1][0] * c[0] + r[1][1] * c[1] + r[1][2] * c[2],
                                       r[2][0] * c[0] + r[2][1] * c[1] + r[2][2] * c[2]};
         const double s = scene.cast(o, d);  // with d's optical z = 1, s is the depth
         if (s >= k.min_range && s <= k.max_range) out.depth[static_cast<size_t>(v) * k.width + u] = static_cast<float>(s);
      }
   out.frame.intrinsics = k;
   out.frame.camera_pose = pose;
   out.frame.depth = out.depth.data();
   out.frame.row_stride = k.width * sizeof(float);
   return out;
}

/// @brief A camera `distance` from `target` at `elevation` above the horizon and `azimuth` about z.
inline gaze_pose_t orbit_pose(const std::array<double, 3> &target, double distance, double azimuth, double elevation) {
   const std::array<double, 3> eye{target[0] + distance * std::cos(elevation) * std::cos(azimuth),
                                   target[1] + distance * std::cos(elevation) * std::sin(azimuth),
                                   target[2] + distance * std::sin(elevation)};
   return look_at(eye, target);
}

/// @brief The intrinsics of the Carmine scaled by `scale` (0.25 → 160 × 120).
inline gaze_intrinsics_t scaled_carmine(double scale) {
   return gaze_intrinsics_t{static_cast<uint32_t>(640 * scale), static_cast<uint32_t>(480 * scale), 583.0 * scale,
                            579.0 * scale, (640 * scale - 1) / 2, (480 * scale - 1) / 2, 0.35, 1.4};
}

// ---- comparing maps ----------------------------------------------------------------------------------

/// @brief A voxel's class in a map: 0 unknown, 1 free, 2 occupied.
inline int voxel_class(const octomap::OcTree &tree, const octomap::OcTreeKey &key) {
   const octomap::OcTreeNode *node = tree.search(key, 0);
   if (!node) return 0;
   return tree.isNodeOccupied(node) ? 2 : 1;
}

/// @brief Calls f(key, node) for every voxel of every leaf of the tree (pruned leaves expanded).
template <class F>
void for_each_voxel(const octomap::OcTree &tree, F &&f) {
   for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      const int shift = 16 - static_cast<int>(it.getDepth());
      const octomap::OcTreeKey k = it.getKey();
      const int side = 1 << shift;
      const int x0 = (k[0] >> shift) << shift, y0 = (k[1] >> shift) << shift, z0 = (k[2] >> shift) << shift;
      for (int z = z0; z < z0 + side; ++z)
         for (int y = y0; y < y0 + side; ++y)
            for (int x = x0; x < x0 + side; ++x)
               f(octomap::OcTreeKey(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                                    static_cast<octomap::key_type>(z)),
                 &*it);
   }
}

/// @brief How two maps' classified voxel sets differ.
struct ClassDifference {
   uint64_t classified = 0;       ///< voxels known (free or occupied) in either map
   uint64_t differing = 0;        ///< of those, classified differently (incl. known in one map only)
   uint64_t free_a = 0, free_b = 0, free_only_a = 0, free_only_b = 0;
   uint64_t occupied_a = 0, occupied_b = 0, occupied_only_a = 0, occupied_only_b = 0;
   uint64_t equal_values = 0;     ///< voxels known in both with identical log-odds
   double percent() const { return classified ? 100.0 * differing / classified : 0.0; }
   /// @brief |free_a Δ free_b| / |free_a ∪ free_b| in %.
   double free_percent() const {
      const uint64_t uni = free_a + free_only_b;
      return uni ? 100.0 * (free_only_a + free_only_b) / uni : 0.0;
   }
   double occupied_percent() const {
      const uint64_t uni = occupied_a + occupied_only_b;
      return uni ? 100.0 * (occupied_only_a + occupied_only_b) / uni : 0.0;
   }
};

/// @brief Compares the maps voxel by voxel over every voxel either of them knows.
inline ClassDifference compare_classes(const octomap::OcTree &a, const octomap::OcTree &b) {
   ClassDifference d;
   for_each_voxel(a, [&](const octomap::OcTreeKey &key, const octomap::OcTreeNode *na) {
      const int ca = a.isNodeOccupied(na) ? 2 : 1;
      const octomap::OcTreeNode *nb = b.search(key, 0);
      const int cb = nb ? (b.isNodeOccupied(nb) ? 2 : 1) : 0;
      ++d.classified;
      if (ca != cb) ++d.differing;
      if (nb && nb->getLogOdds() == na->getLogOdds()) ++d.equal_values;
      if (ca == 1) {
         ++d.free_a;
         if (cb != 1) ++d.free_only_a;
      } else {
         ++d.occupied_a;
         if (cb != 2) ++d.occupied_only_a;
      }
   });
   for_each_voxel(b, [&](const octomap::OcTreeKey &key, const octomap::OcTreeNode *nb) {
      const int cb = b.isNodeOccupied(nb) ? 2 : 1;
      const int ca = voxel_class(a, key);
      if (ca == 0) {
         ++d.classified;
         ++d.differing;
      }
      if (cb == 1) {
         ++d.free_b;
         if (ca != 1) ++d.free_only_b;
      } else {
         ++d.occupied_b;
         if (ca != 2) ++d.occupied_only_b;
      }
   });
   return d;
}

/// @brief Voxels of the grid whose value differs from tree.search(key) (a missing node must be NaN),
/// comparing floats exactly; also counts the grid's known voxels.
struct GridTreeMismatch {
   uint64_t voxels = 0, known = 0, mismatches = 0;
};
inline GridTreeMismatch compare_grid_tree(const DenseGrid &grid, const octomap::OcTree &tree) {
   GridTreeMismatch m;
   const auto &lo = grid.min_key();
   const auto &n = grid.size();
   for (int z = lo[2]; z < lo[2] + n[2]; ++z)
      for (int y = lo[1]; y < lo[1] + n[1]; ++y)
         for (int x = lo[0]; x < lo[0] + n[0]; ++x) {
            const float g = grid.at(grid.index(x, y, z));
            const octomap::OcTreeNode *node =
                tree.search(octomap::OcTreeKey(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                                               static_cast<octomap::key_type>(z)),
                            0);
            ++m.voxels;
            if (DenseGrid::known(g)) ++m.known;
            const bool same = node ? (DenseGrid::known(g) && g == node->getLogOdds()) : !DenseGrid::known(g);
            if (!same) ++m.mismatches;
         }
   return m;
}

} // namespace gaze::test
