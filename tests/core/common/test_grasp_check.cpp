#include "core/common/grasp_check.h"

#include "core/test_support.h"

#include <limits>

namespace gaze {
namespace {

struct GraspFixture {
   double joints[2] = {0.1, 0.2};
   gaze_waypoint_t waypoints[2] = {{{{0, 0, 0.3}, {0, 0, 0, 1}}, joints, 2, 0, nullptr},
                                   {{{0, 0, 0.2}, {0, 0, 0, 1}}, joints, 2, 0, nullptr}};
   gaze_contact_t contacts[2] = {{0.5, {0, 0, 0.1}, {1, 0, 0}, 3, 0}, {0.5, {0, 0.02, 0.1}, {0, 1, 0}, 7, 0}};
   gaze_vec3_t link_normals[1] = {{0, 0, -1}};
   gaze_grasp_t grasp{};
   GraspFixture() {
      grasp.grasp_type = "power";
      grasp.trajectory = {waypoints, 2, 0, nullptr};
      grasp.contacts = contacts;
      grasp.contact_count = 2;
      grasp.link_normals = link_normals;
      grasp.link_normal_count = 1;
   }
};

TEST(GraspCheck, AcceptsAWellFormedGrasp) {
   GraspFixture f;
   EXPECT_NO_THROW(check_grasp(f.grasp, "grasp"));
}

TEST(GraspCheck, RefusesAnEmptyTrajectory) {
   GraspFixture f;
   f.grasp.trajectory.waypoint_count = 0;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"grasp", "trajectory is empty"}, [&] { check_grasp(f.grasp, "grasp"); }));
}

TEST(GraspCheck, RefusesNullWithACount) {
   GraspFixture f;
   f.grasp.contacts = nullptr;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contacts is NULL"}, [&] { check_grasp(f.grasp, "grasp"); }));
   GraspFixture g;
   g.waypoints[1].joints = nullptr;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"waypoint 1", "joints is NULL"}, [&] { check_grasp(g.grasp, "grasp"); }));
}

TEST(GraspCheck, RefusesBadContactsAndWaypoints) {
   GraspFixture f;
   f.contacts[1].weight = -0.1;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contact 1", "weight"}, [&] { check_grasp(f.grasp, "grasp"); }));
   GraspFixture g;
   g.contacts[0].normal = {0, 0, 0};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contact 0", "normal has length 0"}, [&] { check_grasp(g.grasp, "grasp"); }));
   g.contacts[0].normal = {0, 0, 2};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contact 0", "length 2", "unit vector"}, [&] { check_grasp(g.grasp, "grasp"); }));
   GraspFixture h;
   h.waypoints[0].wrist.position.x = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"waypoint 0 wrist"}, [&] { check_grasp(h.grasp, "grasp"); }));
   GraspFixture j;
   j.joints[1] = std::numeric_limits<double>::infinity();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"joint 1 is not finite"}, [&] { check_grasp(j.grasp, "grasp"); }));
}

} // namespace
} // namespace gaze
