#include "core/plugin/robot_call.h"

#include "core/common/error.h"
#include "core/common/grasp_check.h"
#include "core/common/message.h"
#include "core/common/pose_check.h"
#include "core/plugin/plugin_call.h"

#include <cmath>
#include <cstring>
#include <string>

namespace gaze {

namespace {

const gaze_robot_t &table_of(const ComponentInstance &robot) {
   if (robot.descriptor().kind != GAZE_KIND_ROBOT) fail(GAZE_ERROR_INVALID_ARGUMENT, robot.id() + " is not a robot");
   return *static_cast<const gaze_robot_t *>(robot.kind_interface());
}

/// The first thing wrong with an outcome, or "" when it is well formed.
std::string outcome_problem(const gaze_grasp_outcome_t &o) {
   if (o.result < GAZE_GRASP_LIFTED || o.result > GAZE_GRASP_ERROR) return "result " + std::to_string(o.result) + " is not a gaze_grasp_result_t";
   if (o.clean != 0 && o.clean != 1) return "clean is " + std::to_string(o.clean) + ", expected 0 or 1";
   if (o.clean == 1 && o.result != GAZE_GRASP_LIFTED) return "clean is 1 but the result is not lifted";
   const struct {
      const char *name;
      double value;
   } measured[] = {{"lifted_height", o.lifted_height},
                   {"slip_translation", o.slip_translation},
                   {"slip_rotation", o.slip_rotation},
                   {"displacement_before_closure", o.displacement_before_closure}};
   for (const auto &m : measured)
      if (std::isinf(m.value)) return std::string(m.name) + " is infinite";
   if (std::memchr(o.reason, '\0', sizeof o.reason) == nullptr) return "reason is not NUL-terminated within its 256 bytes";
   return "";
}

} // namespace

const char *grasp_result_name(gaze_grasp_result_t result) noexcept {
   switch (result) {
   case GAZE_GRASP_LIFTED: return "lifted";
   case GAZE_GRASP_DROPPED: return "dropped";
   case GAZE_GRASP_SLIPPED: return "slipped";
   case GAZE_GRASP_UNREACHABLE: return "unreachable";
   case GAZE_GRASP_ERROR: return "error";
   default: return "result-unknown";
   }
}

bool robot_is_reachable(const ComponentInstance &robot, const gaze_pose_t &camera_pose) {
   const gaze_robot_t &table = table_of(robot);
   check_pose(camera_pose, "camera_pose");
   // A value no robot writes, so a plugin that answers OK without writing is caught.
   int32_t reachable = -1;
   MessageBuffer message;
   const gaze_status_t status = call_plugin(robot.id(), "is_reachable", [&] {
      return table.is_reachable(&robot.component(), &camera_pose, &reachable, message.get());
   });
   if (status != GAZE_OK) fail(known_error(status), robot.id() + ": is_reachable failed: " + message.text_or(status_name(status)));
   if (reachable != 0 && reachable != 1)
      fail(GAZE_ERROR_PLUGIN_FAULT, robot.id() + ": is_reachable answered " + std::to_string(reachable) + ", expected 0 or 1");
   return reachable == 1;
}

gaze_grasp_outcome_t robot_execute_grasp(const ComponentInstance &robot, const gaze_grasp_t &grasp, uint64_t seed) {
   const gaze_robot_t &table = table_of(robot);
   check_grasp(grasp, "grasp");
   gaze_grasp_outcome_t outcome{};
   outcome.result = -1;  // caught below when the plugin answers OK without filling the outcome
   MessageBuffer message;
   gaze_status_t status;
   {
      auto guard = robot.call_guard();
      status = call_plugin(robot.id(), "execute_grasp", [&] {
         return table.execute_grasp(&robot.component(), &grasp, seed, &outcome, message.get());
      });
   }
   if (status != GAZE_OK) fail(known_error(status), robot.id() + ": execute_grasp failed: " + message.text_or(status_name(status)));
   const std::string problem = outcome_problem(outcome);
   if (!problem.empty()) fail(GAZE_ERROR_PLUGIN_FAULT, robot.id() + ": execute_grasp returned a malformed outcome: " + problem);
   return outcome;
}

} // namespace gaze
