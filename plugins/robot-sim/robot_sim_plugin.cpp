// gaze.robot.sim: the simulated arm and hand as a robot component (docs/robot-sim.md). execute_grasp
// runs the MuJoCo lift test of lift_test.h on the configured object; is_reachable is a workspace check:
// the camera's optical frame within [min_reach, max_reach] of the arm's base and not below min_height.
#include "core/objects/paper_objects.h"
#include "plugins/robot-sim/lift_test.h"

#include <gaze/sdk/plugin.hpp>

#include <dlfcn.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

using gaze::sdk::Config;
using gaze::sdk::Error;

const char *const kFeatures[] = {GAZE_FEATURE_DETERMINISTIC, nullptr};

const gaze_param_descriptor_t kParams[] = {
   {"hand", GAZE_PARAM_STRING, "\"\"", 0.0, 0.0, nullptr,
    "the gaze.hand/1 file of the hand; empty: the shipped DLR-HIT II-like hand (share/gaze/hands beside an "
    "installed plugin, else the source tree's data/hands)"},
   {"object", GAZE_PARAM_STRING, "\"coke\"", 0.0, 0.0, nullptr, "the paper object to grasp (paper_object_ids())"},
   {"object_pose", GAZE_PARAM_JSON, "{\"position\": [0, 0, 0], \"orientation\": [0, 0, 0, 1]}", 0.0, 0.0, nullptr,
    "the object frame in the world; its frame on the table top (z = 0) puts it at rest"},
   {"base", GAZE_PARAM_JSON, "[0, -0.5, 0]", 0.0, 0.0, nullptr, "the arm's base position in the world, metres"},
   {"min_reach", GAZE_PARAM_NUMBER, "0.2", 0.0, 5.0, nullptr, "closest reachable camera position to the base, metres"},
   {"max_reach", GAZE_PARAM_NUMBER, "0.85", 0.0, 5.0, nullptr, "farthest reachable camera position from the base, metres"},
   {"min_height", GAZE_PARAM_NUMBER, "0.05", -5.0, 5.0, nullptr, "lowest reachable camera height above the table, metres"},
};

double number_or(const Config &config, const char *key, double fallback) {
   if (!config.contains(key)) return fallback;
   if (!config[key].is_number()) throw Error(GAZE_ERROR_CONFIG, std::string("config key \"") + key + "\": not a number");
   return config[key].get<double>();
}

Eigen::Vector3d vector_of(const Config &v, const char *key) {
   if (!v.is_array() || v.size() != 3) throw Error(GAZE_ERROR_CONFIG, std::string("config key \"") + key + "\": not [x, y, z]");
   Eigen::Vector3d out;
   for (int i = 0; i < 3; ++i) {
      if (!v[i].is_number()) throw Error(GAZE_ERROR_CONFIG, std::string("config key \"") + key + "\": not [x, y, z]");
      out[i] = v[i].get<double>();
   }
   return out;
}

gaze_pose_t pose_of(const Config &config) {
   gaze_pose_t pose{{0, 0, 0}, {0, 0, 0, 1}};
   if (!config.contains("object_pose")) return pose;
   const Config &v = config["object_pose"];
   if (!v.is_object()) throw Error(GAZE_ERROR_CONFIG, "config key \"object_pose\": not an object");
   if (v.contains("position")) {
      const Eigen::Vector3d p = vector_of(v["position"], "object_pose.position");
      pose.position = {p.x(), p.y(), p.z()};
   }
   if (v.contains("orientation")) {
      const Config &q = v["orientation"];
      if (!q.is_array() || q.size() != 4) throw Error(GAZE_ERROR_CONFIG, "config key \"object_pose.orientation\": not [x, y, z, w]");
      for (int i = 0; i < 4; ++i)
         if (!q[i].is_number()) throw Error(GAZE_ERROR_CONFIG, "config key \"object_pose.orientation\": not [x, y, z, w]");
      pose.orientation = {q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()};
      const double n = std::sqrt(pose.orientation.x * pose.orientation.x + pose.orientation.y * pose.orientation.y +
                                 pose.orientation.z * pose.orientation.z + pose.orientation.w * pose.orientation.w);
      if (std::abs(n - 1.0) > 1e-3) throw Error(GAZE_ERROR_CONFIG, "config key \"object_pose.orientation\": not a unit quaternion");
   }
   return pose;
}

/// The shipped hand: P/share/gaze/hands/ when this plugin is installed as P/lib/gaze/plugins/x.so,
/// else the file of the source tree it was built from.
std::string shipped_hand() {
   Dl_info info{};
   if (dladdr(reinterpret_cast<const void *>(&shipped_hand), &info) != 0 && info.dli_fname) {
      const std::filesystem::path installed =
          std::filesystem::path(info.dli_fname).parent_path() / ".." / ".." / ".." / "share" / "gaze" / "hands" /
          "dlr_hit2_like.json";
      std::error_code ignored;
      if (std::filesystem::is_regular_file(installed, ignored)) return installed.lexically_normal().string();
   }
   return GAZE_ROBOT_SIM_HAND_FILE;
}

gaze::HandModel hand_of(const Config &config) {
   std::string path = config.contains("hand") && config["hand"].is_string() ? config["hand"].get<std::string>() : "";
   if (path.empty()) path = shipped_hand();
   try {
      return gaze::HandModel::load(path);
   } catch (const std::exception &e) {
      throw Error(GAZE_ERROR_CONFIG, std::string("config key \"hand\": ") + e.what());
   }
}

gaze::ObjectModel object_of(const Config &config) {
   const std::string id = config.contains("object") && config["object"].is_string() ? config["object"].get<std::string>() : "coke";
   try {
      return gaze::make_paper_object(id);
   } catch (const std::exception &e) {
      throw Error(GAZE_ERROR_CONFIG, "config key \"object\": " + std::string(e.what()));
   }
}

class SimulatedRobotComponent final : public gaze::sdk::Robot {
public:
   static const gaze_component_descriptor_t descriptor;

   SimulatedRobotComponent(const gaze_host_t *host, const Config &config)
       : Robot(host), hand_(hand_of(config)), object_(object_of(config)), object_pose_(pose_of(config)),
         base_(config.contains("base") ? vector_of(config["base"], "base") : Eigen::Vector3d(0, -0.5, 0)),
         min_reach_(number_or(config, "min_reach", 0.2)), max_reach_(number_or(config, "max_reach", 0.85)),
         min_height_(number_or(config, "min_height", 0.05)) {
      if (min_reach_ > max_reach_) throw Error(GAZE_ERROR_CONFIG, "config key \"min_reach\": above max_reach");
   }

   bool is_reachable(const gaze_pose_t &camera_pose) const override {
      const Eigen::Vector3d p(camera_pose.position.x, camera_pose.position.y, camera_pose.position.z);
      if (!p.allFinite()) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "is_reachable: the camera position is not finite");
      const double r = (p - base_).norm();
      return r >= min_reach_ && r <= max_reach_ && p.z() >= min_height_;
   }

   gaze_grasp_outcome_t execute_grasp(const gaze_grasp_t &grasp, uint64_t) override {
      const gaze::sim::LiftOutcome outcome = gaze::sim::run_lift_test(hand_, object_, object_pose_, grasp);
      if (outcome.result == GAZE_GRASP_ERROR) throw Error(GAZE_ERROR_FAILED, "execute_grasp: " + outcome.reason);
      return gaze::sim::to_c_outcome(outcome);
   }

private:
   gaze::HandModel hand_;
   gaze::ObjectModel object_;
   gaze_pose_t object_pose_;
   Eigen::Vector3d base_;
   double min_reach_, max_reach_, min_height_;
};

const gaze_component_descriptor_t SimulatedRobotComponent::descriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_ROBOT,
   "gaze.robot.sim",
   "Simulated arm and hand (MuJoCo lift test)",
   "gaze",
   "1.0.0",
   "Executes a grasp as the MuJoCo 2.2.2 lift test of SIMULATION.md on a configured paper object; reachability "
   "is a spherical-shell workspace around the arm's base above a minimum height.",
   kFeatures,
   kParams,
   sizeof kParams / sizeof kParams[0],
};

} // namespace

GAZE_SDK_PLUGIN(SimulatedRobotComponent)
