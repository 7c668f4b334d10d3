#pragma once
/// @file scene.h
/// @brief What the simulated camera sees: posed triangle meshes on a table.

#include "core/objects/triangle_mesh.h"

#include <gaze/types.h>

#include <string>
#include <vector>

namespace gaze::camera_sim {

/// @brief The table: a box whose top face is the plane z = 0 of the world.
struct TableSpec {
   bool enabled = true;
   double size_x = 1.0, size_y = 0.8; ///< extent of the top along world x and y, metres
   double thickness = 0.05;           ///< the box spans z ∈ [−thickness, 0]
   double center_x = 0.0, center_y = 0.0;
};

/// @brief One mesh of the scene, given in its object frame and placed by `pose` (object → world).
struct SceneMesh {
   TriangleMesh mesh;
   gaze_pose_t pose{{0, 0, 0}, {0, 0, 0, 1}};
   /// Transparent material (glass): the IR pattern passes, so the sensor mostly returns nothing
   /// there (see NoiseParams::transparent_dropout).
   bool transparent = false;
   std::string name; ///< for messages; the config path of the entry when parsed from JSON
};

struct SceneDescription {
   TableSpec table;
   std::vector<SceneMesh> meshes;
};

/// @brief The table's box mesh in the world frame (12 triangles, wound counter-clockwise seen from outside).
TriangleMesh table_mesh(const TableSpec &table);

/// @brief `mesh` with every vertex mapped by `pose`: p_world = R(q) · p + position (computed in double).
TriangleMesh transformed(const TriangleMesh &mesh, const gaze_pose_t &pose);

} // namespace gaze::camera_sim
