#include "plugins/camera-sim/sim_camera.h"

#include "plugins/camera-sim/pose_math.h"

namespace gaze::camera_sim {

namespace {

const gaze_intrinsics_t &checked(const gaze_intrinsics_t &intrinsics) {
   check_intrinsics(intrinsics);
   return intrinsics;
}

} // namespace

SimulatedCamera::SimulatedCamera(const SceneDescription &scene, const NoiseParams &noise,
                                 const gaze_intrinsics_t &intrinsics)
    : intrinsics_(checked(intrinsics)), noise_(intrinsics, noise), renderer_(scene) {}

NoiseParams noise_params_of(const gaze::SceneCamera &camera) {
   NoiseParams noise;
   noise.profile = camera.profile == "ideal" ? NoiseProfile::ideal : NoiseProfile::nguyen2012;
   noise.dropout = camera.dropout;
   noise.transparent_dropout = camera.transparent_dropout;
   return noise;
}

SimulatedCamera::SimulatedCamera(const gaze::Scene &scene)
    : SimulatedCamera(scene_description(scene), noise_params_of(scene.camera), scene.camera.intrinsics) {}

const std::vector<float> &SimulatedCamera::capture(const gaze_pose_t &camera_pose, uint64_t seed) {
   check_pose(camera_pose, "camera_pose");
   renderer_.render(camera_pose, intrinsics_, render_options_for(noise_.params()), clean_);
   noise_.apply(clean_, seed, depth_);
   return depth_;
}

} // namespace gaze::camera_sim
