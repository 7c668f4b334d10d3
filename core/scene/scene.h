#pragma once
/// @file scene.h
/// @brief A gaze.scene/1 scene (docs/scene.md): the table, the one object to grasp at its (randomised)
/// pose, extra static meshes, the camera model and the hand. The simulated camera and the simulated
/// robot read the same Scene, so they agree on where the object is.

#include "core/common/carmine.h"
#include "core/objects/object_model.h"
#include "core/objects/triangle_mesh.h"
#include "core/scene/placement.h"

#include <gaze/types.h>

#include <optional>
#include <string>
#include <vector>

namespace gaze {

/// @brief The table: a box whose top face is the plane z = 0 of the world.
struct SceneTable {
   bool enabled = true;
   double size_x = 1.0, size_y = 0.8; ///< extent of the top along world x and y, metres
   double thickness = 0.05;           ///< the box spans z ∈ [−thickness, 0]
   double center_x = 0.0, center_y = 0.0;
};

/// @brief One static mesh, given in its own frame and placed by `pose` (mesh frame → world).
struct SceneMesh {
   TriangleMesh mesh;
   gaze_pose_t pose{{0, 0, 0}, {0, 0, 0, 1}};
   /// Transparent material (glass): a depth camera mostly returns nothing there.
   bool transparent = false;
   std::string name; ///< for messages; the key path of the entry when parsed from JSON
};

/// @brief The object to grasp: its model (mesh, convex pieces, mass), the pose written in the scene
/// and the pose after the placement, which is where the camera renders it and the robot simulates it.
struct SceneObject {
   ObjectModel model;                  ///< in its resting pose (object_model.h); `transparent` as configured
   std::string source;                 ///< the paper object id, or the mesh file's path as resolved
   uint64_t seed = 0;                  ///< the paper object's variation (0: paper14); 0 for a mesh
   gaze_pose_t pose{{0, 0, 0}, {0, 0, 0, 1}};        ///< as written (object frame → world)
   std::optional<ObjectPlacement> placement;        ///< the randomisation, when given
   gaze_pose_t world_pose{{0, 0, 0}, {0, 0, 0, 1}};  ///< placed_pose(pose, placement), or `pose`
};

/// @brief The depth camera: its model's intrinsics (possibly overridden key by key) and sensor profile.
struct SceneCamera {
   std::string model = "carmine";       ///< the intrinsics the overrides start from
   std::string profile = "nguyen2012";  ///< "nguyen2012" (the Carmine's noise) or "ideal"
   double dropout = 0.02;               ///< random dropout probability, [0, 0.2]
   double transparent_dropout = 0.9;    ///< dropout on a transparent first surface, [0, 1]
   gaze_intrinsics_t intrinsics = carmine_intrinsics();
};

/// @brief A whole scene.
struct Scene {
   SceneTable table;
   std::optional<SceneObject> object;  ///< absent: nothing to grasp (a camera-only scene)
   std::vector<SceneMesh> meshes;      ///< static geometry seen by the camera only
   SceneCamera camera;
   std::string hand;                   ///< the gaze.hand/1 file as resolved; empty: the shipped hand
};

} // namespace gaze
