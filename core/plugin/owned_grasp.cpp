#include "core/plugin/owned_grasp.h"

#include <utility>

namespace gaze {

OwnedGrasp::OwnedGrasp(const gaze_grasp_t &grasp) { copy_from(grasp); }

OwnedGrasp::OwnedGrasp(const OwnedGrasp &other) { copy_from(other.view()); }

OwnedGrasp &OwnedGrasp::operator=(const OwnedGrasp &other) {
   if (this != &other) {
      OwnedGrasp copy(other);
      *this = std::move(copy);
   }
   return *this;
}

OwnedGrasp::OwnedGrasp(OwnedGrasp &&other) noexcept { *this = std::move(other); }

OwnedGrasp &OwnedGrasp::operator=(OwnedGrasp &&other) noexcept {
   grasp_type_ = std::move(other.grasp_type_);
   waypoints_ = std::move(other.waypoints_);
   waypoint_views_ = std::move(other.waypoint_views_);
   squeeze_ = std::move(other.squeeze_);
   contacts_ = std::move(other.contacts_);
   link_normals_ = std::move(other.link_normals_);
   view_ = other.view_;
   link_view();
   return *this;
}

void OwnedGrasp::copy_from(const gaze_grasp_t &g) {
   grasp_type_ = g.grasp_type ? g.grasp_type : "";
   const gaze_trajectory_t &t = g.trajectory;
   waypoints_.resize(t.waypoint_count);
   for (uint32_t i = 0; i < t.waypoint_count; ++i) {
      const gaze_waypoint_t &w = t.waypoints[i];
      waypoints_[i].wrist = w.wrist;
      waypoints_[i].joints.assign(w.joints, w.joints + w.joint_count);
      waypoints_[i].primitives.assign(w.primitives, w.primitives + w.primitive_count);
   }
   squeeze_.assign(t.squeeze_joints, t.squeeze_joints + t.squeeze_joint_count);
   contacts_.assign(g.contacts, g.contacts + g.contact_count);
   link_normals_.assign(g.link_normals, g.link_normals + g.link_normal_count);
   view_ = g;
   link_view();
}

void OwnedGrasp::link_view() {
   waypoint_views_.resize(waypoints_.size());
   for (size_t i = 0; i < waypoints_.size(); ++i) {
      Waypoint &w = waypoints_[i];
      gaze_waypoint_t &v = waypoint_views_[i];
      v.wrist = w.wrist;
      v.joints = w.joints.empty() ? nullptr : w.joints.data();
      v.joint_count = static_cast<uint32_t>(w.joints.size());
      v.primitives = w.primitives.empty() ? nullptr : w.primitives.data();
      v.primitive_count = static_cast<uint32_t>(w.primitives.size());
   }
   view_.grasp_type = grasp_type_.c_str();
   view_.trajectory.waypoints = waypoint_views_.empty() ? nullptr : waypoint_views_.data();
   view_.trajectory.waypoint_count = static_cast<uint32_t>(waypoint_views_.size());
   view_.trajectory.squeeze_joints = squeeze_.empty() ? nullptr : squeeze_.data();
   view_.trajectory.squeeze_joint_count = static_cast<uint32_t>(squeeze_.size());
   view_.contacts = contacts_.empty() ? nullptr : contacts_.data();
   view_.contact_count = static_cast<uint32_t>(contacts_.size());
   view_.link_normals = link_normals_.empty() ? nullptr : link_normals_.data();
   view_.link_normal_count = static_cast<uint32_t>(link_normals_.size());
}

} // namespace gaze
