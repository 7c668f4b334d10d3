// One lift test (plugins/robot-sim, docs/robot-sim.md): the side power grasp around the coke can,
// the full protocol (6.1 s simulated) at the default timestep 0.002 s. The baseline is the same test at
// timestep 0.001 s (the finer step the settings were checked against), not another implementation.
// Then the same grasp on the can's stand-in (core/objects/object_from_points.h, what oneshot's lift
// check executes; docs/grasping.md) built from a 3 mm sampling of its side and lid, settled and inset
// as the check's defaults do (core/objects/cloud_surface.h), against the test on the true can: the
// check's cost per grasp.
#include "bench_timer.h"

#include "core/objects/cloud_surface.h"
#include "core/objects/object_from_points.h"
#include "core/objects/paper_objects.h"
#include "plugins/robot-sim/lift_test.h"
#include "tests/plugins/robot-sim/can_cloud.h"
#include "tests/plugins/robot-sim/side_grasp.h"

#include <cstdio>
#include <vector>

int main() {
   using namespace gaze;
   const HandModel hand = HandModel::load(GAZE_BENCH_HAND_FILE);
   const ObjectModel coke = make_paper_object("coke");
   sim::SideGrasp g;
   sim::make_side_grasp(hand, sim::SideGraspParams{}, g);
   const gaze_pose_t on_table{{0, 0, 0}, {0, 0, 0, 1}};
   sim::LiftTestOptions ours, fine;
   fine.scene.timestep = 0.001;
   int lifted = 0;
   const double ours_ms = bench::median_ms(3, 1, [&] { lifted += sim::run_lift_test(hand, coke, on_table, g.grasp, ours).lifted; });
   const double baseline_ms =
       bench::median_ms(3, 1, [&] { lifted += sim::run_lift_test(hand, coke, on_table, g.grasp, fine).lifted; });
   std::printf("lift test, coke power grasp: %d of 6 runs lifted; timestep 0.002 s %.0f ms, 0.001 s %.0f ms\n", lifted,
               ours_ms, baseline_ms);
   bench::print_bench("lift_test", ours_ms, baseline_ms);

   std::vector<Eigen::Vector3d> points, normals;
   sim::can_cloud(0.033, 0.122, 0.003, points, normals);
   const CloudObject stand_in = object_from_points(settle_on_surface(points, normals, 0.006, 0.0025), 0.0, "can", 0.3, 0.005);
   const gaze_pose_t placed{{stand_in.origin.x(), stand_in.origin.y(), stand_in.origin.z()}, {0, 0, 0, 1}};
   int stand_in_lifted = 0;
   const double stand_in_ms =
       bench::median_ms(3, 1, [&] { stand_in_lifted += sim::run_lift_test(hand, stand_in.object, placed, g.grasp, ours).lifted; });
   std::printf("lift check stand-in of the can (%zu boxes): %d of 3 runs lifted in %.0f ms; the true can %.0f ms\n",
               stand_in.object.pieces.size(), stand_in_lifted, stand_in_ms, ours_ms);
   bench::print_bench("lift_check_stand_in", stand_in_ms, ours_ms);
   return lifted == 6 && stand_in_lifted == 3 ? 0 : 1;
}
