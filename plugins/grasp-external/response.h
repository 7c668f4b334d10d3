#pragma once
/// @file response.h
/// @brief The response of protocol gaze.grasp-external/1 (docs/grasp-external.md), read and checked
/// field by field, and its grasps as the ABI's gaze_grasp_t.

#include "plugins/grasp-external/hand_shape.h"

#include <gaze/types.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace gaze::external {

/// @brief A response that breaks the protocol; the message starts with the path of the bad field,
/// e.g. `response.grasps[3].trajectory[1].joints[4]: expected a number, got "x"`.
class ProtocolError : public std::runtime_error {
public:
   using std::runtime_error::runtime_error;
};

/// @brief One grasp of a response, owning its arrays; normals and quaternions normalised, contact
/// weights scaled to sum to 1.
struct PlannedGrasp {
   struct Waypoint {
      gaze_pose_t wrist{};
      std::vector<double> joints;
   };
   std::string grasp_type;
   std::vector<Waypoint> trajectory;
   std::vector<double> squeeze_joints;  ///< empty: none
   double log_likelihood = 0.0;
   double quality = 0.0;    ///< NaN when the planner sent null or nothing
   double clearance = 0.0;  ///< likewise
   std::vector<gaze_contact_t> contacts;
   std::vector<gaze_vec3_t> link_normals;
};

/// @brief A response read: either the planner's error message or its grasps, best first.
struct Response {
   bool is_error = false;
   std::string error;  ///< the planner's message when is_error
   std::vector<PlannedGrasp> grasps;
   size_t dropped = 0;  ///< grasps beyond max_grasps, left out after ranking
};

/// @brief Reads and checks `text` against `hand`, ranks the grasps by log_likelihood (highest
/// first, a stable sort: ties keep the planner's order) and keeps the best `max_grasps`.
/// @throws ProtocolError naming the field.
Response read_response(const std::string &text, const HandShape &hand, uint32_t max_grasps);

/// @brief A gaze_grasp_t that points into a PlannedGrasp (valid while both live unchanged).
class GraspView {
public:
   explicit GraspView(const PlannedGrasp &grasp);
   GraspView(const GraspView &) = delete;
   GraspView &operator=(const GraspView &) = delete;
   const gaze_grasp_t &get() const noexcept { return grasp_; }

private:
   std::vector<gaze_waypoint_t> waypoints_;
   gaze_grasp_t grasp_{};
};

} // namespace gaze::external
