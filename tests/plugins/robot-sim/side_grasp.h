#pragma once
/// @file side_grasp.h
/// @brief A two-waypoint power grasp from the side for the lift test's sanity checks and bench: the
/// wrist's +z (along the fingers) horizontal along world +x, its +y (across the fingers) pointing down
/// so the thumb is the lowest digit, the object's vertical axis at (cx, ·, cz) in the wrist frame,
/// i.e. between the finger roots (x ≈ 0) and the thumb (x ≈ 0.065 m). The pre-grasp is the same
/// pose `backoff` metres back along −z with the hand open (all joints 0).

#include "core/hand/hand_model.h"

#include <gaze/types.h>

#include <Eigen/Geometry>

#include <vector>

namespace gaze::sim {

struct SideGrasp {
   std::vector<double> open, closed;
   gaze_waypoint_t waypoints[2]{};
   gaze_grasp_t grasp{};
};

struct SideGraspParams {
   double cx = 0.047;      ///< object axis, wrist x (palm normal), m
   double cz = 0.16;       ///< object axis, wrist z (along the fingers), m
   double height = 0.075;  ///< world height of the wrist origin, m
   double backoff = 0.10;  ///< pre-grasp distance along −z, m
   double flex = 0.6;      ///< proximal and middle flexion targets of the grasp, rad
   double thumb_flex = 0.6;
   Eigen::Vector3d object_axis = Eigen::Vector3d::Zero();  ///< world xy of the object's axis (z ignored)
};

/// @brief Fills `g` (it keeps pointers into itself: do not copy it after the call).
inline void make_side_grasp(const HandModel &hand, const SideGraspParams &p, SideGrasp &g) {
   Eigen::Matrix3d r;
   r.col(0) = Eigen::Vector3d(0, -1, 0);  // palm normal: world −y
   r.col(1) = Eigen::Vector3d(0, 0, -1);  // across the fingers: down
   r.col(2) = Eigen::Vector3d(1, 0, 0);   // along the fingers: world +x
   Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
   wrist.linear() = r;
   wrist.translation() = Eigen::Vector3d(p.object_axis.x(), p.object_axis.y(), p.height) - r.col(0) * p.cx - r.col(2) * p.cz;
   Eigen::Isometry3d pre = wrist;
   pre.translation() -= r.col(2) * p.backoff;
   const size_t n = hand.joint_count();
   g.open.assign(n, 0.0);
   g.closed.assign(n, 0.0);
   for (size_t i = 0; i < n; ++i) {
      const bool flexion = std::abs(hand.links()[hand.actuated_links()[i]].joint.axis.z()) < 0.5;
      if (flexion) g.closed[i] = hand.joint_name(i).rfind("thumb", 0) == 0 ? p.thumb_flex : p.flex;
   }
   g.waypoints[0].wrist = to_pose(pre);
   g.waypoints[0].joints = g.open.data();
   g.waypoints[0].joint_count = static_cast<uint32_t>(n);
   g.waypoints[1].wrist = to_pose(wrist);
   g.waypoints[1].joints = g.closed.data();
   g.waypoints[1].joint_count = static_cast<uint32_t>(n);
   g.grasp.grasp_type = "power";
   g.grasp.trajectory.waypoints = g.waypoints;
   g.grasp.trajectory.waypoint_count = 2;
   g.grasp.quality = 0.0;
   g.grasp.clearance = 0.0;
}

} // namespace gaze::sim
