// The hand in the world: a World built with the DLR-HIT II-like hand answers hand_info,
// hand_primitives and swept_volume as the hand module does directly, with the world's defaults.
#include "core/world/world.h"

#include "core/test_support.h"
#include "core/world/world_test_support.h"

#include <cmath>
#include <limits>
#include <vector>

namespace gaze {
namespace {

WorldConfig with_hand() {
   WorldConfig c;
   c.resolution = 0.005;
   c.hand = GAZE_TEST_HAND_FILE;
   return c;
}

gaze_pose_t wrist_at(double x, double y, double z) { return {{x, y, z}, {0, 0, 0, 1}}; }

struct Reach {
   std::vector<double> open, closed;
   std::vector<gaze_waypoint_t> waypoints;
   gaze_trajectory_t trajectory{};
   explicit Reach(size_t joints) : open(joints, 0.0), closed(joints, 0.2) {
      waypoints.resize(2);
      waypoints[0] = {wrist_at(0.0, -0.30, 0.08), open.data(), static_cast<uint32_t>(joints), 0, nullptr};
      waypoints[1] = {wrist_at(0.0, -0.16, 0.08), closed.data(), static_cast<uint32_t>(joints), 0, nullptr};
      trajectory.waypoints = waypoints.data();
      trajectory.waypoint_count = 2;
   }
};

TEST(WorldHand, ReportsTheHandAndPosesItsPrimitives) {
   const World world(with_hand());
   ASSERT_NE(world.hand(), nullptr);
   const gaze_hand_info_t info = world.hand_info();
   EXPECT_EQ(info.joint_count, 15u);
   EXPECT_EQ(info.link_count, 21u);
   EXPECT_STREQ(info.name, "dlr_hit2_like");
   const std::vector<double> joints(15, 0.0);
   const std::vector<gaze_primitive_t> ours = world.hand_primitives(wrist_at(0, 0, 0.2), joints.data(), 15);
   const std::vector<gaze_primitive_t> direct = world.hand()->primitives(wrist_at(0, 0, 0.2), joints);
   ASSERT_EQ(ours.size(), direct.size());
   for (size_t i = 0; i < ours.size(); ++i) EXPECT_EQ(ours[i].pose.position.z, direct[i].pose.position.z);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"joints"}, [&] { world.hand_primitives(wrist_at(0, 0, 0), joints.data(), 14); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"joints is NULL"}, [&] { world.hand_primitives(wrist_at(0, 0, 0), nullptr, 15); }));
   gaze_pose_t bad = wrist_at(0, 0, 0);
   bad.orientation.w = 2.0;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"wrist"}, [&] { world.hand_primitives(bad, joints.data(), 15); }));
}

TEST(WorldHand, SweptVolumeMatchesTheHandModuleWithTheWorldsDefaults) {
   World world(with_hand());
   test::integrate_view(world, test::Scene{}, test::eye_at(270, 40, 0.5));

   const Reach reach(15);
   // A contact where the last primitive (a fingertip) ends up.
   const gaze_primitive_t tip = world.hand_primitives(reach.waypoints[1].wrist, reach.closed.data(), 15).back();
   const gaze_contact_t contact{1.0, tip.pose.position, {0, -1, 0}, tip.link, 0};
   gaze_swept_volume_query_t q{};
   q.trajectory = &reach.trajectory;
   q.contacts = &contact;
   q.contact_count = 1;
   q.contact_radius = -1;
   q.p_free = -1;
   q.p_unknown = -1;
   uint64_t pushed = 0, pushed_free = 0;
   struct Count {
      uint64_t *all, *free;
   } counts{&pushed, &pushed_free};
   gaze_voxel_sink_t sink{&counts, [](const gaze_voxel_sink_t *s, uint32_t view, const gaze_voxel_t *v, uint64_t n) -> gaze_status_t {
                             auto *c = static_cast<Count *>(s->context);
                             if (view != 0) return GAZE_ERROR_INTERNAL;
                             *c->all += n;
                             for (uint64_t i = 0; i < n; ++i) *c->free += v[i].voxel_class == GAZE_VOXEL_FREE;
                             return GAZE_OK;
                          }};
   const SweptVolume ours = world.swept_volume(q, &sink);

   SweptVolumeRequest request;
   request.contacts = &contact;
   request.contact_count = 1;
   request.contact_radius = kDefaultContactRadius;
   request.sensor = SensorLogOdds(world.config().sensor);
   const SweptVolume direct = swept_volume(*world.hand(), world.grid(), reach.trajectory, request);
   EXPECT_EQ(ours.voxels, direct.voxels);
   EXPECT_EQ(ours.collision.swept_count, direct.collision.swept_count);
   EXPECT_EQ(ours.collision.kappa_literal, direct.collision.kappa_literal);
   EXPECT_EQ(ours.collision.kappa_classified, direct.collision.kappa_classified);
   EXPECT_GT(ours.excluded_count, 0u);
   EXPECT_EQ(pushed, ours.collision.swept_count);
   EXPECT_EQ(pushed_free, ours.collision.free_count);
   EXPECT_GT(ours.collision.free_count, 0u);  // the reach runs through observed free space

   // Explicit parameters override the config; a larger radius excludes more.
   q.contact_radius = 0.03;
   q.p_free = 0.0;
   const SweptVolume wider = world.swept_volume(q, nullptr);
   EXPECT_LT(wider.collision.swept_count, ours.collision.swept_count);
   EXPECT_TRUE(wider.voxels.empty());  // no sink, no list
}

TEST(WorldHand, BadQueriesNameTheArgument) {
   const World world(with_hand());
   const Reach reach(15);
   gaze_swept_volume_query_t q{};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"trajectory is NULL"}, [&] { world.swept_volume(q, nullptr); }));
   gaze_trajectory_t empty{};
   q.trajectory = &empty;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"waypoint"}, [&] { world.swept_volume(q, nullptr); }));
   q.trajectory = &reach.trajectory;
   q.contact_count = 2;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contacts is NULL"}, [&] { world.swept_volume(q, nullptr); }));
   q.contact_count = 0;
   q.contact_radius = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"NaN"}, [&] { world.swept_volume(q, nullptr); }));
   q.contact_radius = -1;
   q.p_free = 2.0;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"p_free"}, [&] { world.swept_volume(q, nullptr); }));
}

TEST(WorldHand, AWorldWithoutAHandSaysSoAndABadHandFileIsNamed) {
   WorldConfig c;
   c.resolution = 0.005;
   const World world(c);
   EXPECT_EQ(world.hand(), nullptr);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_NOT_AVAILABLE, {"no hand model", "\"hand\""}, [&] { world.hand_info(); }));
   gaze_swept_volume_query_t q{};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_NOT_AVAILABLE, {"swept_volume"}, [&] { world.swept_volume(q, nullptr); }));
   c.hand = "/nonexistent/hand.json";
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_NOT_FOUND, {"/nonexistent/hand.json"}, [&] { World w(c); }));
}

} // namespace
} // namespace gaze
