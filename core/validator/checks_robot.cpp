// The behaviour check of robots: is_reachable answers the same for the same pose; execute_grasp of a
// grasp that closes the validation hand on air, far from anything, gives an outcome the host accepts
// (core/plugin/robot_call.h), the same for the same seed when the robot is deterministic; and a grasp
// whose joint vector has the wrong length is refused, not executed.
#include "core/validator/checks.h"

#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "core/plugin/plugin_host.h"
#include "core/plugin/robot_call.h"
#include "core/validator/check.h"
#include "core/validator/hosted_plugin.h"
#include "core/validator/validation_world.h"
#include "core/validator/view_sets.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace gaze::validator {

namespace {

[[noreturn]] void fail_with(const Error &e) { fail_check(std::string(e.what()) + " [" + status_name(e.status()) + "]"); }

/// Open at the pre-grasp (each joint at the limit nearest 0), half closed at the grasp, 10 cm apart,
/// 1 m above and beside the origin: no object of a sensible scene is there.
struct AirGrasp {
   std::vector<double> open, closed;
   gaze_waypoint_t waypoints[2]{};
   gaze_grasp_t grasp{};

   explicit AirGrasp(const HandModel &hand) {
      for (size_t i = 0; i < hand.joint_count(); ++i) {
         open.push_back(std::min(std::max(0.0, hand.lower(i)), hand.upper(i)));
         closed.push_back(0.5 * (hand.lower(i) + hand.upper(i)));
      }
      waypoints[0] = {look_at({0.6, 0.6, 1.0}, {0.6, 0.6, 0.0}), open.data(), static_cast<uint32_t>(open.size()), 0, nullptr};
      waypoints[1] = {look_at({0.6, 0.6, 0.9}, {0.6, 0.6, 0.0}), closed.data(), static_cast<uint32_t>(closed.size()), 0, nullptr};
      grasp.grasp_type = "validation";
      grasp.trajectory.waypoints = waypoints;
      grasp.trajectory.waypoint_count = 2;
      grasp.quality = grasp.clearance = 0.0;
   }
};

void check_reachability(const ComponentInstance &robot) {
   for (const gaze_view_t &view : random_view_set(8, 0x5eed).views) {
      bool first = false, second = false;
      try {
         first = robot_is_reachable(robot, view.pose);
         second = robot_is_reachable(robot, view.pose);
      } catch (const Error &e) {
         fail_with(e);
      }
      if (first != second)
         fail_check(robot.id() + ": is_reachable answered " + std::to_string(first) + " then " + std::to_string(second) +
                    " for the same pose (view " + std::to_string(view.index) + ")");
   }
}

} // namespace

std::string check_robot_execute(const std::string &path) {
   HostedPlugin plugin(path);
   const auto records = plugin.of_kind(GAZE_KIND_ROBOT);
   if (records.empty()) skip_check("the plugin offers no robot component");
   const HandModel *hand = validation_world().hand();
   if (!hand) skip_check("no hand file to build grasps from (pass --hand FILE or set GAZE_DATA_PATH)");
   std::string refusals;
   for (const ComponentRecord *record : records) {
      const std::string id = record->descriptor->id;
      std::unique_ptr<ComponentInstance> robot;
      try {
         robot = plugin.host().create(id, nullptr);
      } catch (const Error &e) {
         skip_check("the host cannot create " + id + ", see `create-destroy`: " + e.what());
      }
      check_reachability(*robot);
      AirGrasp air(*hand);
      gaze_grasp_outcome_t a{}, b{};
      try {
         a = robot_execute_grasp(*robot, air.grasp, 5);
      } catch (const Error &e) {
         fail_check(std::string(e.what()) + " [" + status_name(e.status()) + "] (a grasp of the validation hand " + hand->name() +
                    ", " + std::to_string(hand->joint_count()) + " joints, closing on air; pass --hand with the robot's own hand)");
      }
      if (has_feature(*record->descriptor, GAZE_FEATURE_DETERMINISTIC)) {
         try {
            b = robot_execute_grasp(*robot, air.grasp, 5);
         } catch (const Error &e) {
            fail_with(e);
         }
         if (std::memcmp(&a, &b, sizeof a) != 0)
            fail_check(id + ": lists \"deterministic\" but two executions of the same grasp with the same seed differ (" +
                       grasp_result_name(a.result) + ": " + a.reason + " / " + grasp_result_name(b.result) + ": " + b.reason + ")");
      }
      if (a.result == GAZE_GRASP_LIFTED) fail_check(id + ": a hand closing on air 1 m above the table lifted something: " + a.reason);
      // One joint too many: the robot must not execute a joint vector that is not its hand's.
      air.closed.push_back(0.0);
      air.waypoints[1].joints = air.closed.data();
      air.waypoints[1].joint_count = static_cast<uint32_t>(air.closed.size());
      try {
         const gaze_grasp_outcome_t wrong = robot_execute_grasp(*robot, air.grasp, 5);
         if (wrong.result != GAZE_GRASP_ERROR && wrong.result != GAZE_GRASP_UNREACHABLE)
            fail_check(id + ": executed a grasp with " + std::to_string(air.closed.size()) + " joints for a hand of " +
                       std::to_string(hand->joint_count()) + " (result " + grasp_result_name(wrong.result) + ")");
      } catch (const Error &e) {
         if (e.status() == GAZE_ERROR_PLUGIN_FAULT) fail_with(e);
         refusals = e.what();
      }
   }
   return count_of(records.size(), "robot", "robots") +
          ": is_reachable answers the same twice for 8 poses; a grasp closing on air gives a well-formed outcome, not "
          "lifted (the same twice when deterministic); a wrong joint count is refused" +
          (refusals.empty() ? std::string() : " (\"" + refusals + "\")");
}

} // namespace gaze::validator
