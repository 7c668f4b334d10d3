#pragma once
/// @file hand_test_support.h
/// @brief Small hands, trajectories and maps for the hand and swept-volume tests.

#include "core/hand/hand_model.h"
#include "core/mapping/dense_grid.h"

#include <gaze/types.h>

#include <nlohmann/json.hpp>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace gaze::test {

/// @brief A three-joint finger on a box palm: j1 (z), j2 (−y), j3 coupled to j2 with ratio 0.5, then
/// a fixed fingertip link. Every shape appears.
inline nlohmann::json test_hand_json() {
   return nlohmann::json::parse(R"({
     "format": "gaze.hand/1",
     "name": "test_hand",
     "links": [
       {"name": "base", "collision": [{"shape": "box", "half_extents": [0.02, 0.015, 0.01]}]},
       {"name": "link1", "parent": "base",
        "joint": {"name": "j1", "type": "revolute", "origin": {"xyz": [0, 0, 0.02]}, "axis": [0, 0, 1],
                  "limits": {"lower": -1, "upper": 1}},
        "collision": [{"shape": "capsule", "radius": 0.008, "half_length": 0.02,
                       "origin": {"xyz": [0.02, 0, 0], "rpy": [0, 1.5707963267948966, 0]}}]},
       {"name": "link2", "parent": "link1",
        "joint": {"name": "j2", "type": "revolute", "origin": {"xyz": [0.04, 0, 0]}, "axis": [0, -1, 0],
                  "limits": {"lower": 0, "upper": 1.5}},
        "collision": [{"shape": "capsule", "radius": 0.007, "half_length": 0.015,
                       "origin": {"xyz": [0.015, 0, 0], "rpy": [0, 1.5707963267948966, 0]}}]},
       {"name": "link3", "parent": "link2",
        "joint": {"name": "j3", "type": "revolute", "origin": {"xyz": [0.03, 0, 0]}, "axis": [0, -1, 0],
                  "limits": {"lower": 0, "upper": 1.5}, "coupling": {"joint": "j2", "ratio": 0.5}},
        "collision": [{"shape": "box", "half_extents": [0.01, 0.006, 0.005], "origin": {"xyz": [0.01, 0, 0]}}]},
       {"name": "tip", "parent": "link3",
        "joint": {"name": "tip_fixed", "type": "fixed", "origin": {"xyz": [0.02, 0, 0]}},
        "collision": [{"shape": "sphere", "radius": 0.007}]}
     ]})");
}

/// @brief A hand that is one sphere of `radius` at the wrist (no joints).
inline HandModel sphere_hand(double radius) {
   nlohmann::json d = {{"format", "gaze.hand/1"}, {"name", "sphere"},
                       {"links", {{{"name", "ball"}, {"collision", {{{"shape", "sphere"}, {"radius", radius}}}}}}}};
   return HandModel::from_json(d, "sphere hand");
}

inline gaze_pose_t pose_at(double x, double y, double z, const Eigen::Quaterniond &q = Eigen::Quaterniond::Identity()) {
   const Eigen::Quaterniond u = q.normalized();
   return {{x, y, z}, {u.x(), u.y(), u.z(), u.w()}};
}

/// @brief Owns the waypoints and joint vectors a gaze_trajectory_t points into.
struct TrajectoryBuffer {
   std::vector<gaze_pose_t> wrists;
   std::vector<std::vector<double>> joints;
   std::vector<std::vector<gaze_primitive_t>> primitives;
   std::vector<gaze_waypoint_t> waypoints;

   void add(const gaze_pose_t &wrist, std::vector<double> q = {}, std::vector<gaze_primitive_t> prims = {}) {
      wrists.push_back(wrist);
      joints.push_back(std::move(q));
      primitives.push_back(std::move(prims));
   }
   gaze_trajectory_t trajectory() {
      waypoints.clear();
      for (size_t i = 0; i < wrists.size(); ++i) {
         gaze_waypoint_t w{};
         w.wrist = wrists[i];
         w.joints = joints[i].empty() ? nullptr : joints[i].data();
         w.joint_count = static_cast<uint32_t>(joints[i].size());
         w.primitives = primitives[i].empty() ? nullptr : primitives[i].data();
         w.primitive_count = static_cast<uint32_t>(primitives[i].size());
         waypoints.push_back(w);
      }
      gaze_trajectory_t t{};
      t.waypoints = waypoints.data();
      t.waypoint_count = static_cast<uint32_t>(waypoints.size());
      return t;
   }
};

/// @brief A tree and a dense grid over [lo, hi] holding the same values: each voxel unknown,
/// free or occupied at random (log-odds drawn inside OctoMap's clamps), the grid read back from the
/// tree so both hold identical floats.
struct RandomMap {
   octomap::OcTree tree;
   DenseGrid grid;
   RandomMap(double resolution, const std::array<double, 3> &lo, const std::array<double, 3> &hi, unsigned seed)
       : tree(resolution), grid(resolution, lo, hi) {
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      const auto &k0 = grid.min_key();
      const auto &n = grid.size();
      for (int z = 0; z < n[2]; ++z)
         for (int y = 0; y < n[1]; ++y)
            for (int x = 0; x < n[0]; ++x) {
               const double c = u(rng);
               if (c < 0.3) continue;  // unknown
               const float value = c < 0.8 ? static_cast<float>(-2.0 + 1.9 * u(rng)) : static_cast<float>(0.1 + 3.4 * u(rng));
               tree.setNodeValue(octomap::OcTreeKey(static_cast<octomap::key_type>(k0[0] + x), static_cast<octomap::key_type>(k0[1] + y),
                                                    static_cast<octomap::key_type>(k0[2] + z)),
                                 value, true);
            }
      tree.updateInnerOccupancy();
      for (int z = 0; z < n[2]; ++z)
         for (int y = 0; y < n[1]; ++y)
            for (int x = 0; x < n[0]; ++x) {
               const octomap::OcTreeKey key(static_cast<octomap::key_type>(k0[0] + x), static_cast<octomap::key_type>(k0[1] + y),
                                            static_cast<octomap::key_type>(k0[2] + z));
               if (const octomap::OcTreeNode *node = tree.search(key)) grid.at(grid.index(key[0], key[1], key[2])) = node->getLogOdds();
            }
   }
};

} // namespace gaze::test
