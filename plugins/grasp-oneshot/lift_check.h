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
   double weight = 100.0;  ///< added to the score of the first grasp that lifted its stand-in; 0: a measurement (all tried)
   uint32_t threads = 1;   ///< lift tests run at once (each its own MuJoCo model); 0: the hardware's
};

/// @brief One grasp's verdict.
struct LiftCheckVerdict {
   bool tried = false;   ///< false: beyond `count`, or the deadline had passed
   bool lifted = false;
   std::string reason;   ///< the lift test's reason ("lifted", "the object rose 0.0 mm of 150 mm", …)
   double slip_translation = 0.0;  ///< m the stand-in moved in the hand from the start of the lift
   double slip_rotation = 0.0;     ///< rad it turned in the hand, likewise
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
/// the first `count`; `threads` tests run at once, in order, so the first that lifts is the same on
/// any thread count (the lift test is deterministic). A grasp whose test would start after
/// `deadline` is not tried. The verdicts of grasps not tried
/// say so (`tried` false); neither are those after the first that lifted, whatever the threads ran,
/// unless `weight` is 0: then all of the first `count` are tried (the verdicts can only be reported).
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT from settle_on_surface() or object_from_points() for a
/// bad cloud or options.
LiftCheckResult check_lifts(const HandModel &hand, const std::vector<Eigen::Vector3d> &cloud,
                            const std::vector<Eigen::Vector3d> &normals, const std::vector<GraspRecord> &grasps,
                            const LiftCheckOptions &options, std::chrono::steady_clock::time_point deadline);

} // namespace gaze::oneshot
