#pragma once
/// @file reach_trajectory.h
/// @brief The benchmarks' reach-to-grasp trajectory of the DLR-HIT II-like hand around the mug at the
/// origin (radius 4 cm, height 10 cm): 50 waypoints, open hand 15 cm back along the approach (the
/// finger direction, world +x) to a power grasp; contacts at the fingertip spheres.

#include "core/hand/hand_model.h"
#include "core/views/camera_frame.h"

#include <gaze/types.h>

#include <Eigen/Geometry>

#include <vector>

namespace gaze::bench {

struct Trajectory {
   std::vector<std::vector<double>> joints;
   std::vector<gaze_waypoint_t> waypoints;
   std::vector<gaze_contact_t> contacts;
   gaze_trajectory_t trajectory{};
};

/// 50 waypoints: open hand 15 cm back along the approach → power grasp around the mug.
inline Trajectory approach(const gaze::HandModel &hand) {
   Trajectory t;
   const size_t n = 50;
   // Palm axes in the world: fingers (z) along +x, palm normal and thumb side (x) along +y, y up.
   Eigen::Matrix3d r;
   r.col(0) = Eigen::Vector3d(0, 1, 0);
   r.col(1) = Eigen::Vector3d(0, 0, 1);
   r.col(2) = Eigen::Vector3d(1, 0, 0);
   const gaze_quat_t q = gaze::quaternion_from_rotation(r);
   // The mug's axis sits 4.5 cm in front of the finger plane and 14 cm out along the fingers.
   const Eigen::Vector3d grasp(-0.14, -0.045, 0.055), pre = grasp - Eigen::Vector3d(0.15, 0, 0);
   std::vector<double> open(hand.joint_count(), 0.0), closed(hand.joint_count(), 0.0);
   for (size_t f = 0; f < 5; ++f) {
      open[3 * f + 1] = 0.1;  // a slight pre-shape
      closed[3 * f + 1] = f == 0 ? 0.5 : 0.75;
      closed[3 * f + 2] = f == 0 ? 0.4 : 0.55;
   }
   t.joints.resize(n);
   for (size_t i = 0; i < n; ++i) {
      const double s = static_cast<double>(i) / (n - 1);
      t.joints[i].resize(hand.joint_count());
      for (size_t j = 0; j < hand.joint_count(); ++j) t.joints[i][j] = (1 - s) * open[j] + s * closed[j];
      gaze_waypoint_t w{};
      w.wrist.position = gaze::to_vec3((1 - s) * pre + s * grasp);
      w.wrist.orientation = q;
      w.joints = t.joints[i].data();
      w.joint_count = static_cast<uint32_t>(hand.joint_count());
      t.waypoints.push_back(w);
   }
   t.trajectory.waypoints = t.waypoints.data();
   t.trajectory.waypoint_count = static_cast<uint32_t>(n);
   for (const gaze_primitive_t &p : hand.primitives(t.waypoints.back().wrist, t.joints.back()))
      if (p.shape == GAZE_PRIMITIVE_SPHERE) t.contacts.push_back({0.2, p.pose.position, {1, 0, 0}, p.link, 0});
   return t;
}

} // namespace gaze::bench
