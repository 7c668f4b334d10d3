#pragma once
/// @file owned_grasp.h
/// @brief A deep copy of a gaze_grasp_t: the host keeps grasps that synthesizers push (their buffers
/// are valid only during the push) and lends them out as gaze_grasp_t views.

#include <gaze/types.h>

#include <string>
#include <vector>

namespace gaze {

/// @brief One grasp with every array it points to owned. Copying is deep; `view()` stays valid until
/// the object is changed or destroyed.
class OwnedGrasp {
public:
   /// @brief Copies `grasp` and everything it points to (call check_grasp first: NULL with a count is
   /// not checked here).
   explicit OwnedGrasp(const gaze_grasp_t &grasp);
   OwnedGrasp(const OwnedGrasp &other);
   OwnedGrasp &operator=(const OwnedGrasp &other);
   /// Moves re-point the view: a short grasp_type lives inside the string, not on the heap.
   OwnedGrasp(OwnedGrasp &&other) noexcept;
   OwnedGrasp &operator=(OwnedGrasp &&other) noexcept;

   /// @brief The grasp as the ABI's struct, pointing into this object.
   const gaze_grasp_t &view() const noexcept { return view_; }

private:
   struct Waypoint {
      gaze_pose_t wrist{};
      std::vector<double> joints;
      std::vector<gaze_primitive_t> primitives;
   };
   void copy_from(const gaze_grasp_t &grasp);
   void link_view();

   std::string grasp_type_;
   std::vector<Waypoint> waypoints_;
   std::vector<gaze_waypoint_t> waypoint_views_;
   std::vector<double> squeeze_;
   std::vector<gaze_contact_t> contacts_;
   std::vector<gaze_vec3_t> link_normals_;
   gaze_grasp_t view_{};
};

} // namespace gaze
