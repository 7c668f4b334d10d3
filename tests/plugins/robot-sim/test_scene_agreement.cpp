// The camera and the robot loaded from the same scene file agree on where the object is: the file's
// placement moves the coke can 11.6 cm sideways; a capture from above sees the can there, a power
// grasp around the placed can lifts it, and the same grasp around the written position finds nothing.
#include "core/plugin/plugin_host.h"
#include "core/scene/scene_file.h"
#include "core/test_support.h"
#include "tests/core/scene/scene_test_support.h"
#include "tests/plugins/robot-sim/side_grasp.h"

#include <gaze/ext/camera.h>
#include <gaze/ext/robot.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace gaze {
namespace {

/// The camera's depth frame copied out of the push.
struct DepthCopy {
   gaze_intrinsics_t intrinsics{};
   std::vector<float> depth;
   static gaze_status_t push(const gaze_frame_sink_t *sink, const gaze_depth_frame_t *frame) {
      auto *self = static_cast<DepthCopy *>(sink->context);
      self->intrinsics = frame->intrinsics;
      self->depth.resize(static_cast<size_t>(frame->intrinsics.width) * frame->intrinsics.height);
      for (uint32_t r = 0; r < frame->intrinsics.height; ++r)
         std::memcpy(&self->depth[static_cast<size_t>(r) * frame->intrinsics.width],
                     reinterpret_cast<const char *>(frame->depth) + r * frame->row_stride, frame->intrinsics.width * sizeof(float));
      return GAZE_OK;
   }
};

class SceneAgreement : public ::testing::Test {
protected:
   void SetUp() override {
      host_.load(GAZE_TEST_CAMERA_SIM_PLUGIN);
      host_.load(GAZE_TEST_ROBOT_SIM_PLUGIN);
      file_ = folder_.write("coke_aside.json", R"({"format": "gaze.scene/1",
         "object": {"id": "coke", "pose": {"position": [0, 0, 0]},
                    "placement": {"seed": 12, "yaw": [-3.141592653589793, 3.141592653589793], "offset": 0.12}},
         "camera": {"profile": "ideal", "intrinsics": {"max_range": 2.0}},
         "hand": ")" + std::string(GAZE_TEST_HAND_FILE) + R"("})");
      config_ = R"({"scene": ")" + file_ + R"("})";
   }
   gaze_grasp_result_t lift(const ComponentInstance &robot, double x, double y) const {
      sim::SideGrasp g;
      sim::SideGraspParams params;
      params.object_axis = Eigen::Vector3d(x, y, 0);
      sim::make_side_grasp(hand_, params, g);
      gaze_grasp_outcome_t outcome{};
      char buffer[512] = {0};
      gaze_message_t message = {buffer, sizeof buffer};
      const auto &api = *static_cast<const gaze_robot_t *>(robot.kind_interface());
      EXPECT_EQ(api.execute_grasp(&robot.component(), &g.grasp, 1, &outcome, &message), GAZE_OK) << buffer;
      return outcome.result;
   }

   const test::TempFolder folder_{"gaze_scene_agreement"};
   std::string file_, config_;
   PluginHost host_;
   HandModel hand_ = HandModel::load(GAZE_TEST_HAND_FILE);
};

TEST_F(SceneAgreement, TheCameraSeesTheObjectWhereTheRobotLiftsIt) {
   const Scene scene = load_scene_file(file_);
   const gaze_vec3_t at = scene.object->world_pose.position;
   ASSERT_GT(std::hypot(at.x, at.y), 0.1) << "the placement must move the can well beyond its radius";

   // The camera, 1 m above the written origin looking down.
   const auto camera = host_.create("gaze.camera.sim", config_.c_str());
   DepthCopy copy;
   const gaze_frame_sink_t sink = {&copy, &DepthCopy::push, nullptr};
   const gaze_pose_t down = {{0, 0, 1.0}, {1, 0, 0, 0}};  // optical x = world x, y = −world y
   const auto &camera_api = *static_cast<const gaze_camera_t *>(camera->kind_interface());
   ASSERT_EQ(camera_api.capture(&camera->component(), &down, 1, &sink, nullptr), GAZE_OK);
   double top = 0.0;
   for (size_t i = 2; i < scene.object->model.mesh.vertices.size(); i += 3)
      top = std::max(top, static_cast<double>(scene.object->model.mesh.vertices[i]));
   const gaze_intrinsics_t &k = copy.intrinsics;
   auto depth_over = [&](double x, double y, double z) {
      const long col = std::lround(k.cx + k.fx * x / (1.0 - z)), row = std::lround(k.cy - k.fy * y / (1.0 - z));
      return copy.depth[static_cast<size_t>(row) * k.width + static_cast<size_t>(col)];
   };
   EXPECT_NEAR(depth_over(at.x, at.y, top), 1.0 - top, 5e-3);  // the lid (3 mm inside the rim) where the placement put it
   EXPECT_NEAR(depth_over(0, 0, 0), 1.0, 1e-5);                 // the bare table at the written position

   // The robot, from the same file: the grasp around the placed can lifts it; around the written
   // position the hand closes on nothing.
   const auto robot = host_.create("gaze.robot.sim", config_.c_str());
   EXPECT_EQ(lift(*robot, at.x, at.y), GAZE_GRASP_LIFTED);
   EXPECT_NE(lift(*robot, 0.0, 0.0), GAZE_GRASP_LIFTED);
}

} // namespace
} // namespace gaze
