#pragma once
/// @file camera_call.h
/// @brief Calls a camera component with its arguments checked before and its frame checked after.

#include "core/plugin/component_instance.h"

#include <gaze/ext/camera.h>

#include <cstdint>
#include <vector>

namespace gaze {

/// @brief One captured frame, copied out of the camera's buffers.
struct CapturedFrame {
   bool is_cloud = false;            ///< false: a depth frame; true: a cloud with its sensor origin
   gaze_intrinsics_t intrinsics{};   ///< depth frames
   gaze_pose_t camera_pose{};        ///< depth frames: the optical frame → world
   std::vector<float> depth;         ///< depth frames: width × height metres, row-major; 0 or NaN invalid
   std::vector<float> positions;     ///< clouds: x y z per point, world frame
   gaze_vec3_t sensor_origin{};      ///< clouds
};

/// @brief The camera's intrinsics, checked. Throws the plugin's error with the component id, or
/// GAZE_ERROR_PLUGIN_FAULT for invalid intrinsics.
gaze_intrinsics_t camera_intrinsics(const ComponentInstance &camera);

/// @brief Checks `camera_pose` (GAZE_ERROR_INVALID_ARGUMENT naming it), captures, and checks the
/// answer: exactly one push, a depth frame with valid intrinsics, a row stride of at least width
/// floats and no negative depth, or a cloud with finite points and origin; anything else is
/// GAZE_ERROR_PLUGIN_FAULT naming the component.
CapturedFrame capture_frame(const ComponentInstance &camera, const gaze_pose_t &camera_pose, uint64_t seed);

} // namespace gaze
