// The behaviour checks of grasp synthesizers and robots, which this gaze-validate cannot run yet:
// they need an object cloud for planning and a simulator to execute in (cameras: checks_camera.cpp).
// Their interface tables are already checked by `interface-tables`.
#include "core/validator/checks.h"

#include "core/plugin/plugin_file.h"
#include "core/validator/check.h"
#include "core/validator/hosted_plugin.h"

namespace gaze::validator {

namespace {

std::string not_yet(const std::string &path, gaze_component_kind_t kind, const char *needs) {
   HostedPlugin plugin(path);
   const auto records = plugin.of_kind(kind);
   if (records.empty()) skip_check(std::string("the plugin offers no ") + kind_name(kind) + " component");
   skip_check(std::string("behaviour checks of ") + kind_name(kind) + " components need " + needs +
              ", which this gaze-validate does not have yet; `interface-tables` checked the table");
}

} // namespace

std::string check_grasp_synthesizer_plan(const std::string &path) {
   return not_yet(path, GAZE_KIND_GRASP_SYNTHESIZER, "a world model with an object cloud");
}

std::string check_robot_execute(const std::string &path) {
   return not_yet(path, GAZE_KIND_ROBOT, "a simulator");
}

} // namespace gaze::validator
