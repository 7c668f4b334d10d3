#pragma once
/// @file scene_config.h
/// @brief The `scene` config of gaze.camera.sim (JSON) turned into a SceneDescription, every key checked.
///
/// @code{.json}
///   {"table": {"enabled": true, "size": [1.0, 0.8], "thickness": 0.05, "center": [0, 0]},
///    "meshes": [{"object": "mug1", "seed": 0, "pose": {"position": [0, 0, 0], "orientation": [0, 0, 0, 1]}},
///               {"mesh": "part.stl"},
///               {"vertices": [0,0,0, 0.1,0,0, 0,0.1,0], "triangles": [0, 1, 2], "transparent": true}]}
/// @endcode
/// Every key is optional except one mesh source per entry. A mesh source is one row of a small
/// table in scene_config.cpp: "object" (a paper object of core/objects, resting on z = 0, with its
/// material), "mesh" (an OBJ, STL or PLY file, validated by core/objects/mesh_file.h) and
/// "vertices" + "triangles".

#include "plugins/camera-sim/scene.h"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace gaze::camera_sim {

/// @brief A config value that does not fit; the message starts with the key path
/// ("scene.meshes[2].pose.orientation: ...").
class ConfigError : public std::runtime_error {
public:
   using std::runtime_error::runtime_error;
};

/// @brief Parses the whole scene object found under the key path `path`. Throws ConfigError.
SceneDescription parse_scene(const nlohmann::json &scene, const std::string &path = "scene");

/// @brief Parses one entry of "meshes" found under `path`. Throws ConfigError.
SceneMesh parse_scene_mesh(const nlohmann::json &entry, const std::string &path);

/// @brief Parses {"position": [x, y, z], "orientation": [x, y, z, w]} (each optional: origin,
/// identity); refuses non-finite numbers and |q| further than 1e-3 from 1, then normalises q.
gaze_pose_t parse_pose(const nlohmann::json &pose, const std::string &path);

/// @brief The keys that select a mesh source in an entry of "meshes" ("mesh", "object", "vertices").
std::vector<std::string> mesh_source_keys();

} // namespace gaze::camera_sim
