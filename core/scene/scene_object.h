#pragma once
/// @file scene_object.h
/// @brief The "object" of a scene (docs/scene.md): a paper object by id or a mesh file, its pose and
/// its placement, every key checked (gaze::Error GAZE_ERROR_CONFIG starting with the key path).

#include "core/scene/scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace gaze {

/// @brief The default mass (kg) of an object made from a mesh file when the scene gives none.
inline constexpr double kDefaultMeshObjectMass = 0.2;

/// @brief Parses {"id" | "mesh", "seed", "mass", "transparent", "pose", "placement"}: builds the
/// ObjectModel (make_paper_object or load_mesh + object_from_mesh) and the placed world pose. A
/// relative mesh path is taken relative to `base_dir` when that is not empty.
SceneObject parse_scene_object(const nlohmann::json &object, const std::string &path, const std::string &base_dir = "");

/// @brief Parses {"seed", "yaw": [min, max], "offset"}: seed required, yaw min ≤ max, offset ≥ 0.
ObjectPlacement parse_placement(const nlohmann::json &placement, const std::string &path);

} // namespace gaze
