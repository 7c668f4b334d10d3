// gaze.camera.sim: the simulated PrimeSense Carmine 1.09 of SIMULATION.md ("Depth camera") as a
// camera component. The scene comes from the config (posed meshes on a table, scene_config.h); each
// capture ray-casts it with Embree (depth_renderer.h) and applies the chosen noise profile
// (noise_model.h) drawn from the capture's seed, then pushes one depth frame, owned by the camera
// and valid during the push, to the sink.
#include "core/common/carmine.h"
#include "plugins/camera-sim/noise_model.h"
#include "plugins/camera-sim/pose_math.h"
#include "plugins/camera-sim/scene_config.h"
#include "plugins/camera-sim/sim_camera.h"

#include <gaze/sdk/plugin.hpp>

#include <cmath>
#include <memory>
#include <string>

namespace {

using gaze::sdk::Config;
using gaze::sdk::Error;
namespace sim = gaze::camera_sim;

const char *const kFeatures[] = {GAZE_FEATURE_DETERMINISTIC, nullptr};
const char *const kProfiles[] = {"nguyen2012", "ideal", nullptr};

const gaze_param_descriptor_t kParams[] = {
   {"profile", GAZE_PARAM_STRING, "\"nguyen2012\"", 0.0, 0.0, kProfiles,
    "nguyen2012: the Carmine's noise (Nguyen et al. 2012 axial and lateral noise, projector shadows, grazing "
    "and transparency dropout, random dropout, 1/8 px disparity steps); ideal: exact depth within the range"},
   {"dropout", GAZE_PARAM_NUMBER, "0.02", 0.0, 0.2, nullptr,
    "probability that a pixel drops out at random (nguyen2012)"},
   {"transparent_dropout", GAZE_PARAM_NUMBER, "0.9", 0.0, 1.0, nullptr,
    "probability that a pixel whose first surface is transparent gives no depth; otherwise it sees the opaque "
    "surface behind (nguyen2012)"},
   {"scene", GAZE_PARAM_JSON, "{}", 0.0, 0.0, nullptr,
    "{\"table\": {\"enabled\", \"size\": [x, y], \"thickness\", \"center\": [x, y]}, \"meshes\": [{\"obj\": path | "
    "\"vertices\": [x y z ...] + \"triangles\": [i j k ...], \"pose\": {\"position\": [x, y, z], \"orientation\": "
    "[x, y, z, w]}, \"transparent\": false, \"name\"}]}; the table's top is the plane z = 0"},
};

[[noreturn]] void refuse(const std::string &key, const std::string &what) {
   throw Error(GAZE_ERROR_CONFIG, "config key \"" + key + "\": " + what);
}

/// The number under `key`, or `fallback` when absent, within [lo, hi]. The host has checked it when
/// it created us; a factory called directly has not.
double number_param(const Config &config, const char *key, double fallback, double lo, double hi) {
   if (!config.contains(key)) return fallback;
   const Config &v = config[key];
   if (!v.is_number()) refuse(key, "expected a number, got " + v.dump());
   const double d = v.get<double>();
   if (!(d >= lo && d <= hi)) refuse(key, v.dump() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
   return d;
}

sim::NoiseParams noise_params(const Config &config) {
   for (const auto &item : config.items()) {
      bool known = false;
      for (const gaze_param_descriptor_t &p : kParams) known = known || item.key() == p.name;
      if (!known) refuse(item.key(), "unknown key (known keys: profile, dropout, transparent_dropout, scene)");
   }
   sim::NoiseParams noise;
   if (config.contains("profile")) {
      const Config &v = config["profile"];
      if (!v.is_string() || (v != "nguyen2012" && v != "ideal"))
         refuse("profile", v.dump() + " is not one of \"nguyen2012\", \"ideal\"");
      noise.profile = v == "ideal" ? sim::NoiseProfile::ideal : sim::NoiseProfile::nguyen2012;
   }
   noise.dropout = number_param(config, "dropout", noise.dropout, 0.0, 0.2);
   noise.transparent_dropout = number_param(config, "transparent_dropout", noise.transparent_dropout, 0.0, 1.0);
   return noise;
}

sim::SceneDescription scene_of(const Config &config) {
   if (!config.contains("scene")) return {};
   try {
      return sim::parse_scene(config["scene"], "scene");
   } catch (const sim::ConfigError &e) {
      throw Error(GAZE_ERROR_CONFIG, std::string("config key \"scene\": ") + e.what());
   }
}

class SimulatedCameraComponent final : public gaze::sdk::Camera {
public:
   static const gaze_component_descriptor_t descriptor;

   SimulatedCameraComponent(const gaze_host_t *host, const Config &config)
       : Camera(host), noise_(noise_params(config)), scene_(scene_of(config)),
         camera_(std::make_unique<sim::SimulatedCamera>(scene_, noise_, gaze::carmine_intrinsics())) {}

   void init() override {
      log(GAZE_LOG_INFO, std::string("profile ") + sim::profile_name(noise_.profile) + ", " +
                            std::to_string(scene_.meshes.size()) + " meshes" + (scene_.table.enabled ? " on a table, " : ", ") +
                            std::to_string(camera_->renderer().triangle_count()) + " triangles");
   }

   gaze_intrinsics_t intrinsics() const override { return camera_->intrinsics(); }

   void capture(const gaze_pose_t &pose, uint64_t seed, const gaze_frame_sink_t &sink) override {
      if (!sink.push_depth)
         throw Error(GAZE_ERROR_INVALID_ARGUMENT, "capture: the sink's push_depth is NULL; this camera pushes depth frames");
      const std::string problem = sim::pose_problem(pose, "camera_pose");
      if (!problem.empty()) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "capture: " + problem);
      const std::vector<float> &depth = camera_->capture(pose, seed);
      gaze_depth_frame_t frame;
      frame.intrinsics = camera_->intrinsics();
      frame.camera_pose = pose;
      frame.depth = depth.data();
      frame.row_stride = static_cast<uint64_t>(frame.intrinsics.width) * sizeof(float);
      const gaze_status_t status = sink.push_depth(&sink, &frame);
      if (status != GAZE_OK)
         throw Error(status, "capture: the sink refused the depth frame with status " + std::to_string(status));
   }

private:
   sim::NoiseParams noise_;
   sim::SceneDescription scene_;
   std::unique_ptr<sim::SimulatedCamera> camera_;
};

const gaze_component_descriptor_t SimulatedCameraComponent::descriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_CAMERA,
   "gaze.camera.sim",
   "Simulated Carmine 1.09 depth camera",
   "gaze",
   "1.0.0",
   "Ray-casts a configured scene of posed meshes on a table with Embree and applies the Carmine noise model of "
   "Nguyen et al. 2012 (or none), seeded per capture.",
   kFeatures,
   kParams,
   sizeof kParams / sizeof kParams[0],
};

} // namespace

GAZE_SDK_PLUGIN(SimulatedCameraComponent)
