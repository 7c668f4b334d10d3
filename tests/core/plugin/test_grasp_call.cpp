// grasp_call: the host's checks of every grasp a synthesizer pushes, and the deep copies it keeps.
#include "core/plugin/grasp_call.h"
#include "core/plugin/plugin_host.h"
#include "core/test_support.h"

#include <limits>
#include <string>

namespace gaze {
namespace {

class GraspCall : public ::testing::Test {
protected:
   void SetUp() override { host_.load(GAZE_TEST_SDK_PLUGIN); }
   std::vector<OwnedGrasp> plan(const char *mode, uint32_t max_grasps = 0) {
      auto synthesizer = host_.create("gaze.test.sdk-grasp", (std::string(R"({"mode": ")") + mode + "\"}").c_str());
      gaze_grasp_query_t query{};
      query.max_grasps = max_grasps;
      return plan_grasps(*synthesizer, query);
   }
   PluginHost host_{std::make_shared<Logger>()};
};

TEST_F(GraspCall, KeepsDeepCopiesOfTheRankedGrasps) {
   std::vector<OwnedGrasp> grasps = plan("ok");
   ASSERT_EQ(grasps.size(), 3u);
   // Moving the vector (and its elements) keeps every view valid, including the short grasp_type.
   std::vector<OwnedGrasp> moved = std::move(grasps);
   OwnedGrasp copy = moved[2];
   for (uint32_t i = 0; i < 3; ++i) {
      const gaze_grasp_t &g = moved[i].view();
      EXPECT_STREQ(g.grasp_type, "pinch");
      EXPECT_DOUBLE_EQ(g.log_likelihood, -1.0 - i);
      ASSERT_EQ(g.trajectory.waypoint_count, 1u);
      EXPECT_DOUBLE_EQ(g.trajectory.waypoints[0].wrist.position.z, 0.1 * i);
      ASSERT_EQ(g.trajectory.waypoints[0].joint_count, 2u);
      EXPECT_DOUBLE_EQ(g.trajectory.waypoints[0].joints[0], 0.1 * i);
      ASSERT_EQ(g.contact_count, 2u);
      EXPECT_EQ(g.contacts[1].link, 7u);
      ASSERT_EQ(g.link_normal_count, 2u);
      EXPECT_DOUBLE_EQ(g.link_normals[1].x, -1.0);
   }
   EXPECT_STREQ(copy.view().grasp_type, "pinch");
   EXPECT_NE(copy.view().contacts, moved[2].view().contacts);
   EXPECT_DOUBLE_EQ(copy.view().trajectory.waypoints[0].joints[0], 0.2);
}

TEST_F(GraspCall, NoGraspIsANormalResultAndMaxGraspsIsPassedOn) {
   EXPECT_TRUE(plan("none").empty());
   EXPECT_EQ(plan("ok", 2).size(), 2u);
}

TEST_F(GraspCall, AMalformedGraspIsAPluginFaultNamingIt) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"gaze.test.sdk-grasp", "grasp 2", "best first"}, [&] { plan("unranked"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"grasp 1: contact 0: normal"}, [&] { plan("nan-normal"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"weights sum to 1.2"}, [&] { plan("weights"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"more grasps than max_grasps (2)"}, [&] { plan("ignore-max", 2); }));
}

TEST_F(GraspCall, TheSdkCopiesTheQueryCloudWithItsStride) {
   auto synthesizer = host_.create("gaze.test.sdk-grasp", R"({"mode": "cloud-size"})");
   // Interleaved records: x y z nx ny nz, one stride for both arrays.
   const float records[12] = {0, 0, 0, 0, 0, 1, 0.1f, 0, 0, 0, 0, 1};
   gaze_cloud_t cloud{};
   cloud.count = 2;
   cloud.stride = 6 * sizeof(float);
   cloud.positions = records;
   cloud.normals = records + 3;
   gaze_grasp_query_t query{};
   query.cloud = &cloud;
   std::vector<OwnedGrasp> grasps = plan_grasps(*synthesizer, query);
   ASSERT_EQ(grasps.size(), 1u);
   EXPECT_DOUBLE_EQ(grasps[0].view().log_likelihood, -2.0);
   EXPECT_STREQ(grasps[0].view().grasp_type, "with-normals");
   query.cloud = nullptr;  // and no world: the SDK says what is missing
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_NOT_AVAILABLE, {"neither a cloud nor a world"}, [&] { plan_grasps(*synthesizer, query); }));
}

TEST_F(GraspCall, ChecksTheQueryCloud) {
   auto synthesizer = host_.create("gaze.test.sdk-grasp", nullptr);
   const float points[6] = {0, 0, 0, std::numeric_limits<float>::infinity(), 0, 0};
   gaze_cloud_t cloud{};
   cloud.count = 2;
   cloud.positions = points;
   gaze_grasp_query_t query{};
   query.cloud = &cloud;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"query.cloud point 1"}, [&] { plan_grasps(*synthesizer, query); }));
   cloud.positions = nullptr;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"positions is NULL"}, [&] { plan_grasps(*synthesizer, query); }));
}

} // namespace
} // namespace gaze
