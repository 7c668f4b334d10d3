#pragma once
/// @file sim_camera.h
/// @brief The simulated Carmine: a DepthRenderer of one scene followed by the noise model.

#include "core/scene/scene.h"
#include "plugins/camera-sim/depth_renderer.h"
#include "plugins/camera-sim/noise_model.h"

#include <gaze/types.h>

#include <vector>

namespace gaze::camera_sim {

/// @brief The noise parameters of a scene's camera: its profile, dropout and transparent_dropout,
/// the rest at their defaults.
NoiseParams noise_params_of(const gaze::SceneCamera &camera);

class SimulatedCamera {
public:
   /// Builds the scene (throws std::runtime_error from Embree) and checks `noise` and `intrinsics`
   /// (std::invalid_argument).
   SimulatedCamera(const SceneDescription &scene, const NoiseParams &noise, const gaze_intrinsics_t &intrinsics);

   /// The camera of a gaze.scene/1 scene: scene_description(scene), noise_params_of(scene.camera) and
   /// the scene camera's intrinsics.
   explicit SimulatedCamera(const gaze::Scene &scene);

   const gaze_intrinsics_t &intrinsics() const noexcept { return intrinsics_; }
   const NoiseParams &noise() const noexcept { return noise_.params(); }
   const NoiseModel &noise_model() const noexcept { return noise_; }
   const DepthRenderer &renderer() const noexcept { return renderer_; }

   /// @brief Renders the view from `camera_pose` and applies the noise drawn from `seed`: the depth
   /// image (row-major, width · height floats, metres along the optical axis, 0 = invalid), owned by
   /// the camera and valid until the next capture. The same pose and seed give the same image.
   /// Throws std::invalid_argument naming the field of a non-finite pose or non-unit quaternion.
   /// One call at a time per camera.
   const std::vector<float> &capture(const gaze_pose_t &camera_pose, uint64_t seed);

   /// @brief The exact rendering behind the last capture.
   const RenderedImage &last_render() const noexcept { return clean_; }

private:
   gaze_intrinsics_t intrinsics_;
   NoiseModel noise_;
   DepthRenderer renderer_;
   RenderedImage clean_;
   std::vector<float> depth_;
};

} // namespace gaze::camera_sim
