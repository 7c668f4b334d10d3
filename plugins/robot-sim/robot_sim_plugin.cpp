// gaze.robot.sim: the simulated arm and hand as a robot component (docs/robot-sim.md). execute_grasp
// runs the MuJoCo lift test of lift_test.h on the scene's object (gaze.scene/1, core/scene: the scene
// the simulated camera renders) at its placed pose with the scene's hand; is_reachable is a workspace
// check: the camera's optical frame within [min_reach, max_reach] of the arm's base, not below min_height.
#include "core/common/error.h"
#include "core/scene/scene_file.h"
#include "plugins/robot-sim/lift_test.h"

#include <gaze/sdk/plugin.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <string>

namespace {

using gaze::sdk::Config;
using gaze::sdk::Error;

const char *const kFeatures[] = {GAZE_FEATURE_DETERMINISTIC, nullptr};

const gaze_param_descriptor_t kParams[] = {
   {"scene", GAZE_PARAM_JSON, "{\"object\": {\"id\": \"coke\"}}", 0.0, 0.0, nullptr,
    "a gaze.scene/1 scene (docs/scene.md), inline or the path of a scene file: its \"object\" (required: a paper "
    "object id or a mesh file, at its pose after the placement) is what grasps lift, its \"hand\" the gaze.hand/1 "
    "file (absent: the shipped DLR-HIT II-like hand, share/gaze/hands beside an installed plugin, else the source "
    "tree's data/hands); the camera keys are the camera's"},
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

/// The scene of the config; the robot needs its object.
gaze::Scene scene_of(const Config &config) {
   static const char *const kKeys[] = {"scene", "base", "min_reach", "max_reach", "min_height"};
   for (const auto &item : config.items())
      if (std::find(std::begin(kKeys), std::end(kKeys), item.key()) == std::end(kKeys))
         throw Error(GAZE_ERROR_CONFIG, "config key \"" + item.key() + "\": unknown key (known keys: scene, base, "
                                        "min_reach, max_reach, min_height; the object and the hand are keys of the scene)");
   try {
      gaze::Scene scene = gaze::scene_from_config(config.contains("scene") ? config["scene"] : Config::parse(kParams[0].default_json));
      if (!scene.object) gaze::fail(GAZE_ERROR_CONFIG, "scene.object: missing: the robot needs the object to grasp");
      return scene;
   } catch (const gaze::Error &e) {
      throw Error(GAZE_ERROR_CONFIG, std::string("config key \"scene\": ") + e.what());
   }
}

gaze::HandModel hand_of(const gaze::Scene &scene) {
   const std::string path = scene.hand.empty() ? shipped_hand() : scene.hand;
   try {
      return gaze::HandModel::load(path);
   } catch (const std::exception &e) {
      throw Error(GAZE_ERROR_CONFIG, std::string("config key \"scene\": scene.hand: ") + e.what());
   }
}

class SimulatedRobotComponent final : public gaze::sdk::Robot {
public:
   static const gaze_component_descriptor_t descriptor;

   SimulatedRobotComponent(const gaze_host_t *host, const Config &config)
       : Robot(host), scene_(scene_of(config)), hand_(hand_of(scene_)),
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
      const gaze::sim::LiftOutcome outcome = gaze::sim::run_lift_test(hand_, scene_.object->model, scene_.object->world_pose, grasp);
      if (outcome.result == GAZE_GRASP_ERROR) throw Error(GAZE_ERROR_FAILED, "execute_grasp: " + outcome.reason);
      // Why a lift failed is seldom in its verdict alone: the phases show where the object went.
      log(GAZE_LOG_DEBUG, "execute_grasp: " + outcome.reason + "; " + gaze::sim::describe_phases(outcome.phases));
      return gaze::sim::to_c_outcome(outcome);
   }

private:
   gaze::Scene scene_;  ///< has an object (scene_of refuses a scene without)
   gaze::HandModel hand_;
   Eigen::Vector3d base_;
   double min_reach_, max_reach_, min_height_;
};

const gaze_component_descriptor_t SimulatedRobotComponent::descriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_ROBOT,
   "gaze.robot.sim",
   "Simulated arm and hand (MuJoCo lift test)",
   "gaze",
   "1.1.0",
   "Executes a grasp as the MuJoCo 2.2.2 lift test of SIMULATION.md on the object of a gaze.scene/1 scene at its "
   "placed pose; reachability is a spherical-shell workspace around the arm's base above a minimum height.",
   kFeatures,
   kParams,
   sizeof kParams / sizeof kParams[0],
};

} // namespace

GAZE_SDK_PLUGIN(SimulatedRobotComponent)
