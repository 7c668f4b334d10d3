#pragma once
/// @file scene_meshes.h
/// @brief The table and the static meshes of a scene (docs/scene.md, "table" and "meshes"), every key
/// checked. Refusals are gaze::Error (GAZE_ERROR_CONFIG) starting with the key path.
///
/// An entry of "meshes" has one mesh source, a row of the table in scene_meshes.cpp: "object" (a
/// paper object of core/objects, resting on z = 0, with its material), "mesh" (an OBJ, STL or PLY
/// file, validated by core/objects/mesh_file.h) or "vertices" + "triangles".

#include "core/scene/scene.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace gaze {

/// @brief Parses {"enabled", "size": [x, y], "thickness", "center": [x, y]} (each optional).
SceneTable parse_scene_table(const nlohmann::json &table, const std::string &path);

/// @brief Parses one entry of "meshes" found under `path`. A relative "mesh" path is taken relative
/// to `base_dir` when that is not empty (the scene file's folder), else to the working directory.
SceneMesh parse_scene_mesh(const nlohmann::json &entry, const std::string &path, const std::string &base_dir = "");

/// @brief The keys that select a mesh source in an entry of "meshes" ("mesh", "object", "vertices").
std::vector<std::string> mesh_source_keys();

/// @brief `path` joined to `base_dir` when it is relative and `base_dir` is not empty.
std::string resolve_scene_path(const std::string &path, const std::string &base_dir);

} // namespace gaze
