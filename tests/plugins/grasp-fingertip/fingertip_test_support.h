#pragma once
// What the grasp-fingertip tests share: the shipped hand and synthetic clouds (a sphere, a
// cylinder standing on z = 0) with exact outward normals.
#include "core/grasp/grasp_contacts.h"
#include "core/hand/hand_model.h"
#include "tests/plugins/robot-sim/can_cloud.h"

#include <cmath>
#include <vector>

namespace gaze::fingertip::test {

inline const HandModel &hand() {
   static const HandModel h = HandModel::load(GAZE_TEST_HAND_FILE);
   return h;
}

/// A sphere of `radius` about `centre`, about `count` points on a Fibonacci lattice.
inline GraspCloud sphere_cloud(const Eigen::Vector3d &centre, double radius, int count = 1500) {
   std::vector<Eigen::Vector3d> positions, normals;
   const double golden = M_PI * (3.0 - std::sqrt(5.0));
   for (int i = 0; i < count; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / count, r = std::sqrt(1.0 - z * z), phi = golden * i;
      const Eigen::Vector3d n(r * std::cos(phi), r * std::sin(phi), z);
      positions.push_back(centre + radius * n);
      normals.push_back(n);
   }
   return make_grasp_cloud(std::move(positions), std::move(normals));
}

/// The side and top of a vertical cylinder of `radius` and `height` standing on z = 0 at the origin,
/// points about `spacing` apart.
inline GraspCloud cylinder_cloud(double radius, double height, double spacing = 0.004) {
   std::vector<Eigen::Vector3d> positions, normals;
   sim::can_cloud(radius, height, spacing, positions, normals);
   return make_grasp_cloud(std::move(positions), std::move(normals));
}

/// The index of the cloud point nearest `p`.
inline uint32_t nearest(const GraspCloud &cloud, const Eigen::Vector3d &p) {
   uint32_t best = 0;
   for (uint32_t i = 1; i < cloud.size(); ++i)
      if ((cloud.positions[i] - p).squaredNorm() < (cloud.positions[best] - p).squaredNorm()) best = i;
   return best;
}

} // namespace gaze::fingertip::test
