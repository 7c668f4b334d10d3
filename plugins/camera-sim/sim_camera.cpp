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

const std::vector<float> &SimulatedCamera::capture(const gaze_pose_t &camera_pose, uint64_t seed) {
   check_pose(camera_pose, "camera_pose");
   renderer_.render(camera_pose, intrinsics_, render_options_for(noise_.params()), clean_);
   noise_.apply(clean_, seed, depth_);
   return depth_;
}

} // namespace gaze::camera_sim
