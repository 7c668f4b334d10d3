#pragma once
/// @file lift_check.h
/// @brief The best few grasps tried in simulation before they are ranked: each is executed by the
/// lift test of gaze.robot.sim (plugins/robot-sim/lift_test.h) on a stand-in for the object built
/// from Γ alone (core/objects/object_from_points.h: Γ's occupied cells as boxes, an assumed mass),
/// never from the true object, which a planner does not have. Why: docs/grasping.md, "Checking the
/// best grasps in simulation".

#include "core/grasp/grasp_record.h"
#include "core/hand/hand_model.h"

#include <Eigen/Core>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace gaze::oneshot {

/// @brief What the check tries and how it weighs the verdict.
struct LiftCheckOptions {
   uint32_t count = 0;     ///< the best this many grasps may be tried (until one lifts); 0: no check
   double mass = 0.3;      ///< kg assumed for the object (the paper objects weigh 0.06–0.35, docs/objects.md)
   double cell = 0.005;    ///< m, the edge of Γ's cells that become boxes
   /// m, the radius over which Γ's points are first settled onto their surface (cloud_surface.h); 0: as seen
   double smoothing = 0.006;
   /// m they then move into the object (half a cell: the cells' outer faces lie on the surface, on average)
   double inset = 0.0025;
   double hand_friction = 0.8;  ///< sliding friction of the hand in the stand-in's test (gaze.robot.sim's: 0.8)
   /// m; > 0: a verdict must also hold with the stand-in moved this far along ±x and ±y (four more
   /// tests): Γ places the object's surface to within a few millimetres, and a grasp that holds
   /// only where Γ put it is not to be trusted
   double shift = 0.0;
   /// rad; > 0: a verdict must also hold with the stand-in turned this far each way about the
   /// vertical through its centre (two more tests)
   double turn = 0.0;
   double weight = 100.0;  ///< added to the score of the first grasp that lifted its stand-in; 0: a measurement (all tried)
   uint32_t threads = 1;   ///< lift tests run at once (each its own MuJoCo model); 0: the hardware's
};

/// @brief One test of a grasp: on the stand-in as built, or moved or turned (LiftCheckOptions::shift, turn).
struct LiftCheckTrial {
   std::string stand_in;  ///< "as built", "moved +3.0 mm x", "turned -5.0 deg", …
   bool lifted = false;
   std::string reason;    ///< the lift test's reason
   double slip_translation = 0.0;  ///< m the stand-in moved in the hand from the start of the lift
   double slip_rotation = 0.0;     ///< rad it turned in the hand, likewise
};

/// @brief One grasp's verdict: lifted when every test of it lifted.
struct LiftCheckVerdict {
   bool tried = false;   ///< false: beyond `count`, or the deadline had passed
   bool lifted = false;
   /// "lifted", or the first failed test's stand-in and reason ("moved -3.0 mm y: the object rose 0.0 mm of 150 mm")
   std::string reason;
   /// the tests run, in the order of the stand-ins (as built first); after a failed one the rest are
   /// skipped unless `weight` is 0
   std::vector<LiftCheckTrial> trials;
};

/// @brief The verdicts of one plan's check.
struct LiftCheckResult {
   std::vector<LiftCheckVerdict> verdicts;  ///< one per grasp, in the grasps' order
   long first_lifted = -1;                  ///< the index of the first grasp that lifted; -1: none did
   bool cut = false;                        ///< the deadline stopped the check before it was done
};

/// @brief Tries `grasps` (best first) in order on the stand-in of `cloud` (world frame, z up from the
/// table at z = 0; `normals` beside the points, out of the object: the points are settled onto
/// their surface along them first, options.smoothing and options.inset) until one lifts it, at most
/// the first `count`; with options.shift or options.turn a grasp lifts only when it also lifts the
/// moved and turned stand-ins. `threads` tests run at once, in order, so the verdicts are the same
/// on any thread count (the lift test is deterministic). A grasp whose first test would start after
/// `deadline` is not tried; one whose later test would is not tried either (its verdict is
/// incomplete). The verdicts of grasps not tried
/// say so (`tried` false); neither are those after the first that lifted, whatever the threads ran,
/// unless `weight` is 0: then all of the first `count` are tried on every stand-in (the verdicts can
/// only be reported).
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT for a shift or turn below 0 or not finite, a hand
/// friction not > 0, or from settle_on_surface() or object_from_points() for a bad cloud or options.
LiftCheckResult check_lifts(const HandModel &hand, const std::vector<Eigen::Vector3d> &cloud,
                            const std::vector<Eigen::Vector3d> &normals, const std::vector<GraspRecord> &grasps,
                            const LiftCheckOptions &options, std::chrono::steady_clock::time_point deadline);

} // namespace gaze::oneshot
