#pragma once
/// @file scene_file.h
/// @brief gaze.scene/1 (docs/scene.md): a scene from JSON held in memory, from a file, or from a
/// component's `scene` config value (an inline object or the path of a file).
///
/// @code{.json}
///   {"format": "gaze.scene/1",
///    "table": {"size": [1.0, 0.8]},
///    "object": {"id": "mug1", "pose": {"position": [0, 0, 0]}, "placement": {"seed": 7, "yaw": [-3.14, 3.14], "offset": 0.05}},
///    "camera": {"profile": "nguyen2012"},
///    "hand": "../hands/dlr_hit2_like.json"}
/// @endcode
/// Every key is checked: an unknown key, a wrong type, a NaN (written as null), an unknown object
/// id, a missing mesh or hand file, a non-unit quaternion or unusable intrinsics is a gaze::Error
/// GAZE_ERROR_CONFIG whose message starts with the key path ("scene.object.pose.position[1]: ...").

#include "core/scene/scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace gaze {

/// @brief The format tag: "format": "gaze.scene/1" (required in a file, optional inline).
inline constexpr const char *kSceneFormat = "gaze.scene/1";

/// @brief Parses a scene object found under the key path `path`. Relative mesh and hand paths are
/// taken relative to `base_dir` when it is not empty (a file's folder), else to the working directory.
Scene parse_scene(const nlohmann::json &scene, const std::string &path = "scene", const std::string &base_dir = "");

/// @brief Reads and parses the scene file `file` (its "format" is required). Relative paths inside
/// are relative to the file's folder. @throws Error GAZE_ERROR_NOT_FOUND or GAZE_ERROR_IO naming a
/// file that cannot be read, GAZE_ERROR_CONFIG "<file>: <key path>: ..." for its content.
Scene load_scene_file(const std::string &file);

/// @brief A `scene` config value: an object (inline scene, paths relative to the working directory)
/// or a string (the path of a scene file). `path` names the key in messages.
Scene scene_from_config(const nlohmann::json &value, const std::string &path = "scene");

} // namespace gaze
