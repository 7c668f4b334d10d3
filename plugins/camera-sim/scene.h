#pragma once
/// @file scene.h
/// @brief What the simulated camera sees: posed triangle meshes on a table, and how a gaze.scene/1
/// scene (core/scene) becomes that.

#include "core/objects/triangle_mesh.h"
#include "core/scene/scene.h"

#include <gaze/types.h>

#include <string>
#include <vector>

namespace gaze::camera_sim {

/// @brief The table (top face z = 0) and a static mesh: the types of the shared scene (core/scene).
using TableSpec = gaze::SceneTable;
using SceneMesh = gaze::SceneMesh;

/// @brief What the renderer casts rays against: the table and posed meshes.
struct SceneDescription {
   TableSpec table;
   std::vector<SceneMesh> meshes;
};

/// @brief The table, the object to grasp (its mesh at its placed world pose, its material: glass2 is
/// transparent) and the static meshes of `scene`, in that order.
SceneDescription scene_description(const gaze::Scene &scene);

/// @brief The table's box mesh in the world frame (12 triangles, wound counter-clockwise seen from outside).
TriangleMesh table_mesh(const TableSpec &table);

/// @brief `mesh` with every vertex mapped by `pose`: p_world = R(q) · p + position (computed in double).
TriangleMesh transformed(const TriangleMesh &mesh, const gaze_pose_t &pose);

} // namespace gaze::camera_sim
