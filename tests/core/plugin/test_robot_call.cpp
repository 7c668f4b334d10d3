// robot_call: the host's checks around a robot component, seen through the SDK test robot.
#include "core/plugin/plugin_host.h"
#include "core/plugin/robot_call.h"
#include "core/test_support.h"

#include <limits>
#include <string>

namespace gaze {
namespace {

class RobotCall : public ::testing::Test {
protected:
   void SetUp() override {
      host_.load(GAZE_TEST_SDK_PLUGIN);
      waypoint_.wrist = {{0.0, 0.0, 0.25}, {0, 0, 0, 1}};
      waypoint_.joints = joints_;
      waypoint_.joint_count = 2;
      grasp_.grasp_type = "power";
      grasp_.trajectory.waypoints = &waypoint_;
      grasp_.trajectory.waypoint_count = 1;
   }
   std::unique_ptr<ComponentInstance> robot(const char *mode) {
      return host_.create("gaze.test.sdk-robot", (std::string(R"({"mode": ")") + mode + "\"}").c_str());
   }

   PluginHost host_{std::make_shared<Logger>()};
   double joints_[2] = {0.1, 0.2};
   gaze_waypoint_t waypoint_{};
   gaze_grasp_t grasp_{};
};

TEST_F(RobotCall, AnswersReachabilityAndExecutesAGrasp) {
   auto r = robot("ok");
   EXPECT_TRUE(robot_is_reachable(*r, {{0, 0, 0.5}, {0, 0, 0, 1}}));
   EXPECT_FALSE(robot_is_reachable(*r, {{0, 0, -0.5}, {0, 0, 0, 1}}));
   const gaze_grasp_outcome_t outcome = robot_execute_grasp(*r, grasp_, 42);
   EXPECT_EQ(outcome.result, GAZE_GRASP_LIFTED);
   EXPECT_DOUBLE_EQ(outcome.lifted_height, 0.25);
   EXPECT_STREQ(outcome.reason, "lifted with seed 42");
   EXPECT_STREQ(grasp_result_name(outcome.result), "lifted");
}

TEST_F(RobotCall, ChecksThePoseAndTheGraspBeforeCallingThePlugin) {
   auto r = robot("ok");
   const double nan = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"camera_pose"},
                                  [&] { robot_is_reachable(*r, {{nan, 0, 0.5}, {0, 0, 0, 1}}); }));
   joints_[1] = nan;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"grasp: waypoint 0: joint 1 is not finite"},
                                  [&] { robot_execute_grasp(*r, grasp_, 0); }));
   grasp_.trajectory.waypoint_count = 0;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"trajectory is empty"},
                                  [&] { robot_execute_grasp(*r, grasp_, 0); }));
}

TEST_F(RobotCall, AMalformedOutcomeIsAPluginFault) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"gaze.test.sdk-robot", "result 9"},
                                  [&] { robot_execute_grasp(*robot("bad-result"), grasp_, 0); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"NUL-terminated"},
                                  [&] { robot_execute_grasp(*robot("unterminated"), grasp_, 0); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"clean is 1 but the result is not lifted"},
                                  [&] { robot_execute_grasp(*robot("clean-drop"), grasp_, 0); }));
}

TEST_F(RobotCall, RefusesAComponentOfAnotherKind) {
   auto camera = host_.create("gaze.test.sdk-camera", nullptr);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"is not a robot"}, [&] { robot_execute_grasp(*camera, grasp_, 0); }));
}

} // namespace
} // namespace gaze
