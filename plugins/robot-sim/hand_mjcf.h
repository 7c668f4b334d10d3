#pragma once
/// @file hand_mjcf.h
/// @brief The hand description (core/hand, gaze.hand/1) as MuJoCo MJCF, so that the simulator's hand
/// is the very kinematics and collision geometry the core plans and sweeps with
/// (docs/hand-and-swept-volume.md, "The same file in MuJoCo").
///
/// Each link becomes a body nested in its parent's, at the joint origin (pos, quat in MJCF's w x y z
/// order), a revolute joint a hinge at the body origin about the link-frame axis with its range,
/// each collision primitive a geom (capsule along local z, sphere, box) and a coupled joint a joint
/// equality q = offset + ratio · q_master. Numbers are written with 17 significant digits.

#include "core/hand/hand_model.h"

#include <string>

namespace gaze::sim {

/// @brief Names and options of the generated MJCF.
struct HandMjcfOptions {
   std::string prefix = "hand_";  ///< prepended to every body, joint and geom name (unique in a scene)
   std::string geom_class;        ///< a default class for the geoms (contact parameters), or empty
};

/// @brief The body tree of the hand: the root link's `<body>` (at the identity: place it by nesting
/// it into a mocap-welded or fixed body) with every link below it. Bodies are named prefix + link
/// name, hinges prefix + joint name, geoms prefix + primitive name (or prefix + link + index).
std::string hand_bodies_mjcf(const HandModel &hand, const HandMjcfOptions &options = {});

/// @brief The `<equality>` children for the coupled joints (empty when none).
std::string hand_couplings_mjcf(const HandModel &hand, const HandMjcfOptions &options = {});

/// @brief A complete model holding only the hand, its root at `wrist` in the world, without gravity
/// or contacts between its own geoms: what the kinematics test loads.
std::string hand_only_model_mjcf(const HandModel &hand, const gaze_pose_t &wrist, const HandMjcfOptions &options = {});

} // namespace gaze::sim
