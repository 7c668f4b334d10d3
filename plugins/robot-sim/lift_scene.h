#pragma once
/// @file lift_scene.h
/// @brief The MJCF of a lift test (docs/SIMULATION.md, "Lift test in MuJoCo 2.2.2"; docs/robot-sim.md):
/// a table, the object on a free joint, and the hand on a free joint welded to a mocap body, with the
/// actuated hinges under position servos and the coupled joints under joint equalities.
///
/// Names in the model: the table geom "table", the object body "object" (free joint "object_free",
/// geoms "object_" + piece name), the mocap body "hand_target", the hand's free body "hand_base" (the
/// hand's root link nested at its origin, names prefixed "hand_"), the weld "hand_weld", and one
/// position actuator per actuated joint named "act_" + joint name, in the order of the joint vector.

#include "core/hand/hand_model.h"
#include "core/objects/object_model.h"

#include <gaze/types.h>

#include <string>

namespace gaze::sim {

/// @brief The scene's physics settings. The defaults are those of docs/robot-sim.md.
struct LiftSceneOptions {
   double timestep = 0.002;          ///< s
   double hand_friction = 0.8;       ///< sliding friction of hand contacts (torsional 0.02, rolling 1e-4)
   double table_friction = 0.5;      ///< sliding friction of the table and the object
   double kp = 5.0;                  ///< position servo gain, N·m/rad
   double force_limit = 0.7;         ///< servo torque limit, N·m (fingertip forces of about 10 N)
   double hand_base_mass = 0.2;      ///< kg of the free body carrying the hand (besides its links)
};

/// @brief A complete MJCF model: `object` resting with its frame at `object_pose` (on the table, z = 0
/// is the table top) and the hand's wrist (and mocap target) at `wrist`. Objects with mesh pieces get
/// a `<mesh>` asset per piece with the vertices inline.
std::string lift_scene_mjcf(const HandModel &hand, const ObjectModel &object, const gaze_pose_t &object_pose,
                            const gaze_pose_t &wrist, const LiftSceneOptions &options = {});

} // namespace gaze::sim
