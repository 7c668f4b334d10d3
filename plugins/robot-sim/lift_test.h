#pragma once
/// @file lift_test.h
/// @brief The lift test (docs/SIMULATION.md, "Lift test in MuJoCo 2.2.2"; docs/robot-sim.md): loads the
/// scene of lift_scene.h, runs the protocol settle → approach along τ → close → squeeze → hold → lift
/// → hold, and reports whether the object was lifted without falling or slipping, and whether the
/// approach was clean. MuJoCo errors and warnings become a failed outcome; the process lives on.

#include "plugins/robot-sim/lift_scene.h"

#include <gaze/types.h>

#include <memory>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace gaze::sim {

/// @brief A loaded MuJoCo model and its data.
struct MujocoModel {
   struct ModelDeleter {
      void operator()(mjModel_ *m) const;
   };
   struct DataDeleter {
      void operator()(mjData_ *d) const;
   };
   std::unique_ptr<mjModel_, ModelDeleter> model;
   std::unique_ptr<mjData_, DataDeleter> data;
};

/// @brief Loads MJCF text (through MuJoCo's virtual file system); on failure `model` is empty and
/// `error` says why.
MujocoModel load_mjcf(const std::string &xml, std::string &error);

/// @brief Runs `steps` mj_step calls with MuJoCo's error handler redirected: returns false with the
/// message in `error` when MuJoCo raised an error or a warning (the data is then reset).
bool guarded_steps(const mjModel_ *m, mjData_ *d, int steps, std::string &error);

/// @brief A sentence naming the warnings counted in `d`, or empty when none was raised.
std::string warnings_of(const mjData_ *d);

/// @brief The protocol's parameters (durations in seconds, lengths in metres).
struct LiftTestOptions {
   LiftSceneOptions scene;
   double settle = 0.3, approach = 1.0, close = 0.5, squeeze = 0.5, hold = 0.3;
   double lift = 0.15, lift_speed = 0.1, hold_lifted = 2.0;
   double squeeze_angle = 0.15;        ///< rad added to the flexion joints' targets (clamped to limits)
   double min_lift_fraction = 0.8;     ///< lifted: raised ≥ this × lift
   double max_slip_translation = 0.03; ///< m, the object's centre of mass relative to the hand, from the lift's start
   double max_slip_rotation = 0.2617993877991494;  ///< rad (15°)
   double max_clean_displacement = 0.003;          ///< m before closure for `clean`
};

/// @brief The object and the grip at the end of one phase of the protocol: why a lift failed is
/// usually visible here (the object shoved by the approach, turned by the squeeze, or let go).
struct LiftPhase {
   std::string name;                  ///< approach, close, squeeze, hold, lift or hold_lifted
   double shift[3] = {0.0, 0.0, 0.0}; ///< m, the object's position minus its settled position, world frame
   double turn = 0.0;                 ///< rad, the object's rotation since it settled
   double grip_force = 0.0;           ///< N, the normal forces of all hand–object contacts, summed
   std::vector<std::string> touching; ///< the hand's links touching the object, in body order, each once
};

/// @brief What the lift test saw.
struct LiftOutcome {
   gaze_grasp_result_t result = GAZE_GRASP_ERROR;
   bool lifted = false;
   bool clean = false;                ///< lifted, no hand–object contact and < 3 mm displacement before closure
   double lifted_height = 0.0;        ///< m the object rose during lift and hold
   double slip_translation = 0.0;     ///< m the centre of mass moved relative to the hand from the start of the lift
   double slip_rotation = 0.0;        ///< rad the object turned relative to the hand, likewise
   double displacement_before_closure = 0.0;  ///< m the object moved before the fingers closed
   unsigned contacts_before_closure = 0;      ///< distinct hand geoms that touched the object before closure
   double simulated_seconds = 0.0;
   std::string reason;                ///< why it failed, or "lifted"
   std::vector<LiftPhase> phases;     ///< the phases completed, in order (settling not included)
};

/// @brief One line describing `phases`, e.g. "approach: moved 0.0 mm (z +0.0), turned 0.0 deg, grip 0.0 N;
/// close: …; squeeze: moved 17.4 mm (z +13.7), turned 17.1 deg, grip 35.0 N (thumb_distal index_distal); …".
std::string describe_phases(const std::vector<LiftPhase> &phases);

/// @brief Runs the lift test of `grasp` on `object` resting at `object_pose` (its frame on the table,
/// z = 0). The trajectory's waypoints give wrist poses (the mocap target) and joint vectors (servo
/// targets): the hand starts at the first waypoint, follows the wrist poses over `approach` seconds
/// with the joints of all but the last waypoint, then closes to the last waypoint's joints and squeezes
/// (to the trajectory's squeeze_joints when given, else + squeeze_angle on the flexion joints).
/// Deterministic: the same inputs give the same outcome.
LiftOutcome run_lift_test(const HandModel &hand, const ObjectModel &object, const gaze_pose_t &object_pose,
                          const gaze_grasp_t &grasp, const LiftTestOptions &options = {});

/// @brief The outcome in the C API's form.
gaze_grasp_outcome_t to_c_outcome(const LiftOutcome &outcome);

} // namespace gaze::sim
