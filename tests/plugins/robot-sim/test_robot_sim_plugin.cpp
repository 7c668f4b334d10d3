// gaze.robot.sim, the real plugin file loaded through the host: reachability as the configured
// workspace shell, a grasp executed as the lift test (the coke power grasp lifts), a bad grasp an
// error status with a message, a bad config refused.
#include "core/plugin/plugin_host.h"
#include "core/test_support.h"
#include "tests/plugins/robot-sim/side_grasp.h"

#include <gaze/ext/robot.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace gaze {
namespace {

class RobotSimPlugin : public ::testing::Test {
protected:
   void SetUp() override { host_.load(GAZE_TEST_ROBOT_SIM_PLUGIN); }
   static const gaze_robot_t &robot(const ComponentInstance &instance) {
      return *static_cast<const gaze_robot_t *>(instance.kind_interface());
   }
   static int reachable(const ComponentInstance &instance, double x, double y, double z) {
      const gaze_pose_t pose{{x, y, z}, {0, 0, 0, 1}};
      int32_t answer = -1;
      char buffer[512] = {0};
      gaze_message_t message = {buffer, sizeof buffer};
      EXPECT_EQ(robot(instance).is_reachable(&instance.component(), &pose, &answer, &message), GAZE_OK) << buffer;
      return answer;
   }
   PluginHost host_;
   HandModel hand_ = HandModel::load(GAZE_TEST_HAND_FILE);
};

TEST_F(RobotSimPlugin, ReachabilityIsTheWorkspaceShellAroundTheBase) {
   const auto instance = host_.create("gaze.robot.sim", "{}");  // base (0, -0.5, 0), reach 0.2–0.85 m
   EXPECT_EQ(reachable(*instance, 0.0, 0.0, 0.4), 1);
   EXPECT_EQ(reachable(*instance, 0.0, -0.5, 0.1), 0);   // too close to the base
   EXPECT_EQ(reachable(*instance, 0.0, 0.6, 0.5), 0);    // too far
   EXPECT_EQ(reachable(*instance, 0.0, 0.0, 0.01), 0);   // below the minimum height
}

TEST_F(RobotSimPlugin, ExecutesTheCokePowerGraspAsALiftTest) {
   const auto instance = host_.create("gaze.robot.sim", R"({"scene": {"object": {"id": "coke"}}})");
   sim::SideGrasp g;
   sim::make_side_grasp(hand_, sim::SideGraspParams{}, g);
   gaze_grasp_outcome_t outcome{};
   char buffer[512] = {0};
   gaze_message_t message = {buffer, sizeof buffer};
   ASSERT_EQ(robot(*instance).execute_grasp(&instance->component(), &g.grasp, 1, &outcome, &message), GAZE_OK) << buffer;
   EXPECT_EQ(outcome.result, GAZE_GRASP_LIFTED) << outcome.reason;
   EXPECT_EQ(outcome.clean, 1);
   EXPECT_GT(outcome.lifted_height, 0.12);
}

TEST_F(RobotSimPlugin, ABadGraspIsAnErrorStatusWithAMessage) {
   const auto instance = host_.create("gaze.robot.sim", "{}");
   sim::SideGrasp g;
   sim::make_side_grasp(hand_, sim::SideGraspParams{}, g);
   g.waypoints[0].joint_count = 2;
   gaze_grasp_outcome_t outcome{};
   char buffer[512] = {0};
   gaze_message_t message = {buffer, sizeof buffer};
   EXPECT_NE(robot(*instance).execute_grasp(&instance->component(), &g.grasp, 1, &outcome, &message), GAZE_OK);
   EXPECT_NE(std::string(buffer).find("joint values"), std::string::npos) << buffer;
}

TEST_F(RobotSimPlugin, BadScenesAreRefusedNamingTheKey) {
   struct Case {
      const char *config;
      std::vector<const char *> fragments;
   };
   const std::vector<Case> cases = {
      {R"({"scene": {"object": {"id": "no_such_object"}}})", {"scene.object.id", "coke"}},
      {R"({"scene": {"table": {}}})", {"scene.object", "missing"}},
      {R"({"scene": {"object": {"id": "coke"}, "hand": "/nonexistent/gaze/hand.json"}})", {"scene.hand", "no such file"}},
      {R"({"scene": {"object": {"id": "coke", "pose": {"position": [0, null, 0]}}}})", {"scene.object.pose.position[1]", "null"}},
      {R"({"scene": "/nonexistent/gaze/scene.json"})", {"/nonexistent/gaze/scene.json", "no such scene file"}},
      {R"({"object": "coke"})", {"object", "unknown"}},  // the object is the scene's now
   };
   for (const Case &c : cases) {
      SCOPED_TRACE(c.config);
      try {
         host_.create("gaze.robot.sim", c.config);
         ADD_FAILURE() << "accepted";
      } catch (const Error &e) {
         EXPECT_EQ(e.status(), GAZE_ERROR_CONFIG) << e.what();
         for (const char *fragment : c.fragments) EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      }
   }
   // A hand file that is there but not a hand: the robot's own parser names it.
   try {
      host_.create("gaze.robot.sim", (R"({"scene": {"object": {"id": "coke"}, "hand": ")" + std::string(GAZE_TEST_SCENE_DIR) +
                                      R"(/mug1_on_table.json"}})").c_str());
      ADD_FAILURE() << "accepted a scene file as a hand";
   } catch (const Error &e) {
      EXPECT_NE(std::string(e.what()).find("scene.hand: "), std::string::npos) << e.what();
   }
}

} // namespace
} // namespace gaze
