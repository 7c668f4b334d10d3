#include "plugins/grasp-oneshot/lift_check.h"

#include "core/common/error.h"
#include "core/common/parallel_for.h"
#include "core/objects/cloud_surface.h"
#include "core/objects/object_from_points.h"
#include "plugins/robot-sim/lift_test.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace gaze::oneshot {
namespace {

/// Where one test puts the stand-in, and what its line calls that.
struct Placement {
   std::string name;
   gaze_pose_t pose{};
};

gaze_pose_t pose_of(const Eigen::Vector3d &position, const Eigen::Quaterniond &orientation) {
   gaze_pose_t p{};
   p.position = {position.x(), position.y(), position.z()};
   p.orientation.x = orientation.x();
   p.orientation.y = orientation.y();
   p.orientation.z = orientation.z();
   p.orientation.w = orientation.w();
   return p;
}

/// The stand-in as built first, then moved along ±x and ±y by `shift`, then turned ±`turn` about
/// the vertical through `centre` (the settled points' mean).
std::vector<Placement> placements(const Eigen::Vector3d &origin, const Eigen::Vector3d &centre,
                                  const LiftCheckOptions &o) {
   std::vector<Placement> out{{"as built", pose_of(origin, Eigen::Quaterniond::Identity())}};
   char name[64];
   if (o.shift > 0.0) {
      for (int axis = 0; axis < 2; ++axis)
         for (double sign : {1.0, -1.0}) {
            Eigen::Vector3d moved = origin;
            moved[axis] += sign * o.shift;
            std::snprintf(name, sizeof name, "moved %+.1f mm %c", sign * o.shift * 1e3, axis == 0 ? 'x' : 'y');
            out.push_back({name, pose_of(moved, Eigen::Quaterniond::Identity())});
         }
   }
   if (o.turn > 0.0) {
      for (double sign : {1.0, -1.0}) {
         const Eigen::Quaterniond turn(Eigen::AngleAxisd(sign * o.turn, Eigen::Vector3d::UnitZ()));
         Eigen::Vector3d axis_point(centre.x(), centre.y(), origin.z());
         std::snprintf(name, sizeof name, "turned %+.1f deg", sign * o.turn * 180.0 / M_PI);
         out.push_back({name, pose_of(axis_point + turn * (origin - axis_point), turn)});
      }
   }
   return out;
}

} // namespace

LiftCheckResult check_lifts(const HandModel &hand, const std::vector<Eigen::Vector3d> &cloud,
                            const std::vector<Eigen::Vector3d> &normals, const std::vector<GraspRecord> &grasps,
                            const LiftCheckOptions &options, std::chrono::steady_clock::time_point deadline) {
   const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
   if (bad(options.shift) || bad(options.turn) || bad(options.hand_friction) || options.hand_friction == 0.0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "check_lifts: shift and turn must be finite and >= 0, hand_friction finite "
                                        "and > 0; got shift " + std::to_string(options.shift) + ", turn " +
                                        std::to_string(options.turn) + ", hand_friction " +
                                        std::to_string(options.hand_friction));
   LiftCheckResult result;
   result.verdicts.resize(grasps.size());
   const size_t tried = std::min<size_t>(options.count, grasps.size());
   if (tried == 0 || cloud.empty()) return result;
   // Γ stands on the table, the plane z = 0 of the ABI's world frame (gaze/types.h).
   const std::vector<Eigen::Vector3d> settled = settle_on_surface(cloud, normals, options.smoothing, options.inset);
   const CloudObject stand_in = object_from_points(settled, 0.0, "gamma", options.mass, options.cell);
   Eigen::Vector3d centre = Eigen::Vector3d::Zero();
   for (const Eigen::Vector3d &p : settled) centre += p;
   centre /= static_cast<double>(settled.size());
   const std::vector<Placement> where = placements(stand_in.origin, centre, options);
   sim::LiftTestOptions test;
   test.scene.hand_friction = options.hand_friction;

   // The tests in order, grasp by grasp and stand-in by stand-in, in batches of the thread count.
   // A grasp fails at its first failed test; its later tests are skipped. The first grasp all of
   // whose tests lifted ends the check, unless every verdict is wanted (weight 0: they cannot
   // change the ranking, only be reported).
   const bool all = options.weight == 0.0;
   const size_t per_grasp = where.size(), total = tried * per_grasp;
   std::vector<std::vector<std::optional<LiftCheckTrial>>> trials(tried,
                                                                  std::vector<std::optional<LiftCheckTrial>>(per_grasp));
   std::vector<char> failed(tried, 0);
   const size_t batch = thread_count(options.threads);
   size_t next = 0;
   while (next < total && (all || result.first_lifted < 0)) {
      std::vector<size_t> tasks;
      for (; next < total && tasks.size() < batch; ++next)
         if (all || !failed[next / per_grasp]) tasks.push_back(next);
      parallel_for(tasks.size(), static_cast<unsigned>(tasks.size()), [&](size_t k) {
         const size_t g = tasks[k] / per_grasp, s = tasks[k] % per_grasp;
         if (std::chrono::steady_clock::now() >= deadline) return;
         const sim::LiftOutcome outcome = sim::run_lift_test(hand, stand_in.object, where[s].pose, grasps[g].view(), test);
         trials[g][s] = LiftCheckTrial{where[s].name, outcome.lifted, outcome.reason, outcome.slip_translation,
                                       outcome.slip_rotation};
      });
      for (size_t t : tasks) {
         const auto &trial = trials[t / per_grasp][t % per_grasp];
         if (!trial) result.cut = true;
         if (!trial || !trial->lifted) failed[t / per_grasp] = 1;
      }
      // The first grasp not failed decides: lifted once all its tests are done, else not yet known.
      for (size_t g = 0; g < tried && result.first_lifted < 0; ++g) {
         if (failed[g]) continue;
         if (next >= (g + 1) * per_grasp) result.first_lifted = static_cast<long>(g);
         break;
      }
   }

   for (size_t g = 0; g < tried; ++g) {
      // What a thread tried past the first lift, or past a grasp's first failed test, is dropped:
      // the result must not depend on the threads.
      if (!all && result.first_lifted >= 0 && g > static_cast<size_t>(result.first_lifted)) break;
      LiftCheckVerdict &verdict = result.verdicts[g];
      if (!trials[g][0]) continue;
      verdict.tried = true;
      verdict.lifted = true;
      for (size_t s = 0; s < per_grasp; ++s) {
         const auto &trial = trials[g][s];
         if (!trial) {
            if (verdict.lifted) verdict.reason = where[s].name + ": not tried before the deadline";
            verdict.lifted = false;
            if (!all) break;
            continue;
         }
         verdict.trials.push_back(*trial);
         if (!trial->lifted && verdict.lifted) {
            verdict.lifted = false;
            verdict.reason = per_grasp == 1 ? trial->reason : trial->stand_in + ": " + trial->reason;
            if (!all) break;
         }
      }
      if (verdict.lifted) verdict.reason = "lifted";
   }
   return result;
}

} // namespace gaze::oneshot
