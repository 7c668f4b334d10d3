#pragma once
/// @file scene_camera.h
/// @brief The "camera" of a scene (docs/scene.md): the model whose intrinsics are the defaults, the
/// sensor profile and its dropout rates, and intrinsics overridden key by key, every key checked.

#include "core/scene/scene.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace gaze {

/// @brief Largest accepted image width and height, pixels.
inline constexpr uint32_t kMaxSceneImageSide = 16384;

/// @brief The camera models by name ("carmine").
std::vector<std::string> scene_camera_models();

/// @brief Parses {"model", "profile", "dropout", "transparent_dropout", "intrinsics": {width, height,
/// fx, fy, cx, cy, min_range, max_range}}; every key optional (the Carmine of core/common/carmine.h).
SceneCamera parse_scene_camera(const nlohmann::json &camera, const std::string &path);

} // namespace gaze
