#pragma once
// What the grasp-oneshot tests share: the power demonstration, and a query cloud of a cylinder
// (not the training one) seen from two views through a World, as the learning tool builds clouds.
#include "plugins/grasp-oneshot/demonstration.h"

#include <vector>

namespace gaze::oneshot::test {

inline const DemonstrationFile &power_demo() {
   static const DemonstrationFile demo = load_demonstration(GAZE_TEST_ONESHOT_POWER_DEMO);
   return demo;
}

/// A 30 mm × 110 mm cylinder seen from two sensor origins on one side.
inline const std::vector<FeaturePoint> &two_view_cylinder() {
   static const std::vector<FeaturePoint> cloud = [] {
      DemonstrationFile d = power_demo();
      d.radius = 0.030;
      d.height = 0.11;
      d.views = {Eigen::Vector3d(-0.45, 0.1, 0.3), Eigen::Vector3d(-0.2, 0.45, 0.3)};
      return training_cloud(d);
   }();
   return cloud;
}

} // namespace gaze::oneshot::test
