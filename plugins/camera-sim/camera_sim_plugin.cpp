// gaze.camera.sim: the simulated PrimeSense Carmine 1.09 of SIMULATION.md ("Depth camera") as a
// camera component. Everything comes from the one `scene` config (gaze.scene/1, core/scene, inline
// or a file): the table, the object to grasp at its placed pose, static meshes, the intrinsics and
// the sensor profile. Each capture ray-casts the scene with Embree (depth_renderer.h) and applies the
// profile's noise (noise_model.h) drawn from the capture's seed, then pushes one depth frame, owned by
// the camera and valid during the push, to the sink.
#include "core/common/error.h"
#include "core/scene/scene_file.h"
#include "plugins/camera-sim/noise_model.h"
#include "plugins/camera-sim/pose_math.h"
#include "plugins/camera-sim/sim_camera.h"

#include <gaze/sdk/plugin.hpp>

#include <memory>
#include <string>

namespace {

using gaze::sdk::Config;
using gaze::sdk::Error;
namespace sim = gaze::camera_sim;

const char *const kFeatures[] = {GAZE_FEATURE_DETERMINISTIC, nullptr};

const gaze_param_descriptor_t kParams[] = {
   {"scene", GAZE_PARAM_JSON, "{}", 0.0, 0.0, nullptr,
    "a gaze.scene/1 scene (docs/scene.md), inline or the path of a scene file: \"table\", \"object\" (\"id\" or "
    "\"mesh\", \"pose\", \"placement\"), \"meshes\", \"camera\" (\"model\", \"profile\": nguyen2012 | ideal, "
    "\"dropout\", \"transparent_dropout\", \"intrinsics\"), \"hand\"; {} is the default table alone seen by the "
    "Carmine with its noise"},
};

gaze::Scene scene_of(const Config &config) {
   for (const auto &item : config.items())
      if (item.key() != "scene")
         throw Error(GAZE_ERROR_CONFIG, "config key \"" + item.key() + "\": unknown key (known keys: scene; the sensor "
                                        "profile and dropout are keys of the scene's \"camera\")");
   if (!config.contains("scene")) return {};
   try {
      return gaze::scene_from_config(config["scene"], "scene");
   } catch (const gaze::Error &e) {
      throw Error(GAZE_ERROR_CONFIG, std::string("config key \"scene\": ") + e.what());
   }
}

class SimulatedCameraComponent final : public gaze::sdk::Camera {
public:
   static const gaze_component_descriptor_t descriptor;

   SimulatedCameraComponent(const gaze_host_t *host, const Config &config)
       : Camera(host), scene_(scene_of(config)), camera_(std::make_unique<sim::SimulatedCamera>(scene_)) {}

   void init() override {
      const gaze_intrinsics_t &k = camera_->intrinsics();
      log(GAZE_LOG_INFO, std::string("profile ") + sim::profile_name(camera_->noise().profile) + ", " +
                            std::to_string(k.width) + "x" + std::to_string(k.height) + ", " +
                            (scene_.object ? "object " + scene_.object->model.id + ", " : std::string()) +
                            std::to_string(scene_.meshes.size()) + " static meshes" +
                            (scene_.table.enabled ? " on a table, " : ", ") +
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
   gaze::Scene scene_;
   std::unique_ptr<sim::SimulatedCamera> camera_;
};

const gaze_component_descriptor_t SimulatedCameraComponent::descriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_CAMERA,
   "gaze.camera.sim",
   "Simulated depth camera (Carmine 1.09 by default)",
   "gaze",
   "1.1.0",
   "Ray-casts a gaze.scene/1 scene (a table, the object to grasp, static meshes) with Embree through the scene's "
   "camera intrinsics and applies the Carmine noise model of Nguyen et al. 2012 (or none), seeded per capture.",
   kFeatures,
   kParams,
   sizeof kParams / sizeof kParams[0],
};

} // namespace

GAZE_SDK_PLUGIN(SimulatedCameraComponent)
