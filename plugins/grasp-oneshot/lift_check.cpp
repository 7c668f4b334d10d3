#include "plugins/grasp-oneshot/lift_check.h"

#include "core/common/parallel_for.h"
#include "core/objects/cloud_surface.h"
#include "core/objects/object_from_points.h"
#include "plugins/robot-sim/lift_test.h"

#include <algorithm>

namespace gaze::oneshot {

LiftCheckResult check_lifts(const HandModel &hand, const std::vector<Eigen::Vector3d> &cloud,
                            const std::vector<Eigen::Vector3d> &normals, const std::vector<GraspRecord> &grasps,
                            const LiftCheckOptions &options, std::chrono::steady_clock::time_point deadline) {
   LiftCheckResult result;
   result.verdicts.resize(grasps.size());
   const size_t tried = std::min<size_t>(options.count, grasps.size());
   if (tried == 0 || cloud.empty()) return result;
   // Γ stands on the table, the plane z = 0 of the ABI's world frame (gaze/types.h).
   const std::vector<Eigen::Vector3d> settled = settle_on_surface(cloud, normals, options.smoothing, options.inset);
   const CloudObject stand_in = object_from_points(settled, 0.0, "gamma", options.mass, options.cell);
   gaze_pose_t placed{};
   placed.position = {stand_in.origin.x(), stand_in.origin.y(), stand_in.origin.z()};
   placed.orientation.w = 1.0;
   // In batches of the thread count, in order: the first batch holding a lift ends the check,
   // unless every verdict is wanted (weight 0: they cannot change the ranking, only be reported).
   const bool all = options.weight == 0.0;
   const size_t batch = thread_count(options.threads);
   for (size_t first = 0; first < tried && (all || result.first_lifted < 0); first += batch) {
      const size_t count = std::min(batch, tried - first);
      parallel_for(count, static_cast<unsigned>(count), [&](size_t k) {
         LiftCheckVerdict &verdict = result.verdicts[first + k];
         if (std::chrono::steady_clock::now() >= deadline) return;
         const sim::LiftOutcome outcome = sim::run_lift_test(hand, stand_in.object, placed, grasps[first + k].view());
         verdict.tried = true;
         verdict.lifted = outcome.lifted;
         verdict.reason = outcome.reason;
         verdict.slip_translation = outcome.slip_translation;
         verdict.slip_rotation = outcome.slip_rotation;
      });
      for (size_t i = first; i < first + count; ++i) {
         if (!result.verdicts[i].tried) result.cut = true;
         if (result.first_lifted < 0 && result.verdicts[i].lifted) result.first_lifted = static_cast<long>(i);
      }
   }
   // What a thread tried past the first lift is dropped: the result must not depend on the threads.
   if (result.first_lifted >= 0 && !all)
      for (size_t i = static_cast<size_t>(result.first_lifted) + 1; i < grasps.size(); ++i) result.verdicts[i] = {};
   return result;
}

} // namespace gaze::oneshot
