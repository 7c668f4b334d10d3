// gaze.camera.sim, the real plugin file loaded through the host: its descriptor and params, a
// capture through the camera interface (one frame, owned by the camera, the pose echoed, the same for
// the same seed), the sink's status passed on, bad poses and bad configs refused naming the field.
#include "core/plugin/plugin_host.h"
#include "core/test_support.h"
#include "plugins/camera-sim/noise_model.h"
#include "tests/plugins/camera-sim/camera_sim_test_support.h"

#include <gaze/ext/camera.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

namespace gaze {
namespace {

/// A sink that copies every depth frame it is given, or refuses with `answer`.
struct CopyingSink {
   gaze_status_t answer = GAZE_OK;
   int pushes = 0;
   gaze_depth_frame_t last{};
   std::vector<float> depth;

   gaze_frame_sink_t table() {
      return {this,
              [](const gaze_frame_sink_t *sink, const gaze_depth_frame_t *frame) {
                 auto *self = static_cast<CopyingSink *>(sink->context);
                 ++self->pushes;
                 self->last = *frame;
                 const size_t row_floats = frame->row_stride / sizeof(float);
                 self->depth.assign(static_cast<size_t>(frame->intrinsics.width) * frame->intrinsics.height, 0.0f);
                 for (uint32_t r = 0; r < frame->intrinsics.height; ++r)
                    std::memcpy(&self->depth[r * frame->intrinsics.width], frame->depth + r * row_floats,
                                frame->intrinsics.width * sizeof(float));
                 self->last.depth = nullptr;  // the camera's buffer is valid only during the call
                 return self->answer;
              },
              nullptr};
   }
};

/// A wall 1 m in front of the world origin's camera, as the scene config.
const char *const kWallConfig = R"({"scene": {"camera": {"profile": "%s"}, "table": {"enabled": false}, "meshes": [
   {"vertices": [-3,-3,1, 3,-3,1, 3,3,1, -3,3,1], "triangles": [0,2,1, 0,3,2]}]}})";

std::string wall_config(const char *profile) {
   char text[512];
   std::snprintf(text, sizeof text, kWallConfig, profile);
   return text;
}

class CameraSimPlugin : public ::testing::Test {
protected:
   void SetUp() override { host_.load(GAZE_TEST_CAMERA_SIM_PLUGIN); }

   std::unique_ptr<ComponentInstance> create(const std::string &config) const {
      return host_.create("gaze.camera.sim", config.c_str());
   }
   static const gaze_camera_t &camera(const ComponentInstance &instance) {
      return *static_cast<const gaze_camera_t *>(instance.kind_interface());
   }
   /// Captures at `pose`; returns the status and fills `text` with the message.
   static gaze_status_t capture(const ComponentInstance &instance, const gaze_pose_t &pose, uint64_t seed, CopyingSink &sink,
                                std::string *text = nullptr) {
      char buffer[1024] = {0};
      gaze_message_t message = {buffer, sizeof buffer};
      const gaze_frame_sink_t table = sink.table();
      const gaze_status_t status = camera(instance).capture(&instance.component(), &pose, seed, &table, &message);
      if (text) *text = buffer;
      return status;
   }

   PluginHost host_;
   const gaze_pose_t origin_ = camera_sim::test::origin_pose();
};

TEST_F(CameraSimPlugin, DescribesItselfAsADeterministicCameraWithItsParams) {
   const ComponentRecord *record = host_.find("gaze.camera.sim");
   ASSERT_NE(record, nullptr);
   EXPECT_EQ(record->descriptor->kind, GAZE_KIND_CAMERA);
   EXPECT_EQ(record->features, "deterministic");
   const nlohmann::json params = nlohmann::json::parse(record->params_json);
   std::vector<std::string> names;
   for (const auto &p : params) names.push_back(p["name"]);
   EXPECT_EQ(names, (std::vector<std::string>{"scene"}));  // profile, dropout and intrinsics are the scene's
   EXPECT_EQ(params[0]["default"], nlohmann::json::object());
}

TEST_F(CameraSimPlugin, CapturesOneFrameThroughTheCameraInterface) {
   const auto instance = create(wall_config("ideal"));
   gaze_intrinsics_t k{};
   ASSERT_EQ(camera(*instance).get_intrinsics(&instance->component(), &k, nullptr), GAZE_OK);
   EXPECT_EQ(k.width, 640u);
   EXPECT_EQ(k.height, 480u);
   EXPECT_EQ(k.fx, 583.0);
   EXPECT_EQ(k.fy, 579.0);
   EXPECT_EQ(k.min_range, 0.35);
   EXPECT_EQ(k.max_range, 1.4);

   CopyingSink sink;
   ASSERT_EQ(capture(*instance, origin_, 9, sink), GAZE_OK);
   EXPECT_EQ(sink.pushes, 1);
   EXPECT_EQ(sink.last.intrinsics.width, 640u);
   EXPECT_EQ(sink.last.row_stride, 640u * sizeof(float));
   EXPECT_EQ(sink.last.camera_pose.orientation.w, 1.0);
   for (float z : sink.depth) ASSERT_NEAR(z, 1.0, 1e-5);  // ideal: exact

   // Seen from a pose turned 20° about the camera's y axis, the wall at 1 m has z = 1 / (cos + x sin).
   const gaze_pose_t turned = camera_sim::test::rotation_pose(0, 1, 0, 20 * M_PI / 180);
   ASSERT_EQ(capture(*instance, turned, 9, sink), GAZE_OK);
   EXPECT_EQ(sink.pushes, 2);
   EXPECT_EQ(sink.last.camera_pose.orientation.y, turned.orientation.y);
   const double c = std::cos(20 * M_PI / 180), s = std::sin(20 * M_PI / 180);
   for (uint32_t col = 0; col < 640; col += 13) {
      const double x = (col - k.cx) / k.fx;
      EXPECT_NEAR(sink.depth[240 * 640 + col], 1.0 / (c - x * s), 1e-5) << col;
   }
}

TEST_F(CameraSimPlugin, TheDefaultProfileIsNoisyAndTheSameForTheSameSeed) {
   const auto instance = create(wall_config("nguyen2012"));
   CopyingSink a, b, c;
   ASSERT_EQ(capture(*instance, origin_, 1, a), GAZE_OK);
   ASSERT_EQ(capture(*instance, origin_, 1, b), GAZE_OK);
   ASSERT_EQ(capture(*instance, origin_, 2, c), GAZE_OK);
   EXPECT_EQ(a.depth, b.depth);
   EXPECT_NE(a.depth, c.depth);
   size_t valid = 0, exact = 0;
   for (float z : a.depth) {
      if (z <= 0) continue;
      ++valid;
      exact += z == 1.0f;
      EXPECT_NEAR(z, 1.0, 0.02);
   }
   EXPECT_NEAR(static_cast<double>(valid) / a.depth.size(), 0.98, 0.005);  // 2 % random dropout by default
   EXPECT_LT(exact, valid / 10);
   // Another instance with the same config gives the same frame.
   const auto other = create(wall_config("nguyen2012"));
   CopyingSink d;
   ASSERT_EQ(capture(*other, origin_, 1, d), GAZE_OK);
   EXPECT_EQ(d.depth, a.depth);
}

TEST_F(CameraSimPlugin, PassesTheSinksRefusalOnAndRefusesBadArguments) {
   const auto instance = create(wall_config("ideal"));
   CopyingSink refusing;
   refusing.answer = GAZE_ERROR_STATE;
   std::string text;
   EXPECT_EQ(capture(*instance, origin_, 1, refusing, &text), GAZE_ERROR_STATE);
   EXPECT_EQ(refusing.pushes, 1);
   EXPECT_NE(text.find("sink refused"), std::string::npos) << text;

   CopyingSink sink;
   gaze_pose_t nan_pose = origin_;
   nan_pose.position.x = std::numeric_limits<double>::quiet_NaN();
   EXPECT_EQ(capture(*instance, nan_pose, 1, sink, &text), GAZE_ERROR_INVALID_ARGUMENT);
   EXPECT_NE(text.find("camera_pose.position.x"), std::string::npos) << text;
   gaze_pose_t long_q = origin_;
   long_q.orientation.w = 1.01;
   EXPECT_EQ(capture(*instance, long_q, 1, sink, &text), GAZE_ERROR_INVALID_ARGUMENT);
   EXPECT_NE(text.find("camera_pose.orientation"), std::string::npos) << text;
   EXPECT_EQ(sink.pushes, 0);

   const gaze_frame_sink_t no_depth = {&sink, nullptr, nullptr};
   char buffer[256] = {0};
   gaze_message_t message = {buffer, sizeof buffer};
   EXPECT_EQ(camera(*instance).capture(&instance->component(), &origin_, 1, &no_depth, &message),
             GAZE_ERROR_INVALID_ARGUMENT);
   EXPECT_NE(std::string(buffer).find("push_depth"), std::string::npos) << buffer;
   EXPECT_EQ(camera(*instance).capture(&instance->component(), &origin_, 1, nullptr, nullptr), GAZE_ERROR_INVALID_ARGUMENT);
}

TEST_F(CameraSimPlugin, BadConfigsAreRefusedNamingTheKey) {
   struct Case {
      const char *config;
      std::vector<const char *> fragments;
   };
   const std::vector<Case> cases = {
      {R"({"profile": "ideal"})", {"profile", "unknown"}},  // a key of the scene's camera now
      {R"({"scene": {"camera": {"profile": "kinect"}}})", {"scene.camera.profile"}},
      {R"({"scene": {"camera": {"dropout": 0.5}}})", {"scene.camera.dropout"}},
      {R"({"scene": {"camera": {"transparent_dropout": -0.1}}})", {"scene.camera.transparent_dropout"}},
      {R"({"scene": {"camera": {"intrinsics": {"fx": 0}}}})", {"scene.camera.intrinsics.fx", "positive"}},
      {R"({"scene": {"camera": {"intrinsics": {"width": 0}}}})", {"scene.camera.intrinsics.width"}},
      {R"({"scene": {"object": {"id": "teapot"}}})", {"scene.object.id", "mug1"}},
      {R"({"scene": "/nonexistent/gaze/scene.json"})", {"/nonexistent/gaze/scene.json", "no such scene file"}},
      {R"({"scene": [1]})", {"scene", "object"}},
      {R"({"scene": {"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1,2], "colour": 1}]}})",
       {"scene.meshes[0].colour", "unknown key"}},
      {R"({"scene": {"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1,2],
                                 "pose": {"position": [0, null, 0]}}]}})",
       {"scene.meshes[0].pose.position[1]"}},
      {R"({"scene": {"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1,2],
                                 "pose": {"orientation": [0.5, 0.5, 0.5, 0.6]}}]}})",
       {"scene.meshes[0].pose.orientation", "unit quaternion"}},
      {R"({"scene": {"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1,2, 2,1,7]}]}})",
       {"scene.meshes[0].triangles[5]", "out of range"}},
      {R"({"scene": {"meshes": [{"mesh": "/nonexistent/gaze/glass2.obj"}]}})", {"scene.meshes[0].mesh", "no such file"}},
      {R"({"scene": {"table": {"size": [1.0, 0]}}})", {"scene.table.size[1]"}},
   };
   for (const Case &c : cases) {
      SCOPED_TRACE(c.config);
      try {
         create(c.config);
         ADD_FAILURE() << "accepted";
      } catch (const Error &e) {
         EXPECT_EQ(e.status(), GAZE_ERROR_CONFIG) << e.what();
         for (const char *fragment : c.fragments) EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      }
   }
}

TEST_F(CameraSimPlugin, LoadsObjFilesAndSeesThemOnTheTable) {
   // A 0.1 m cube as OBJ, resting on the table (its bottom at z = 0), seen from 0.6 m above.
   const std::filesystem::path path = std::filesystem::temp_directory_path() / "gaze_camera_sim_cube.obj";
   {
      std::ofstream obj(path);
      const TriangleMesh cube = camera_sim::box_mesh({-0.05, -0.05, 0}, {0.05, 0.05, 0.1});
      for (size_t i = 0; i < cube.vertices.size(); i += 3)
         obj << "v " << cube.vertices[i] << " " << cube.vertices[i + 1] << " " << cube.vertices[i + 2] << "\n";
      for (size_t i = 0; i < cube.triangles.size(); i += 3)
         obj << "f " << cube.triangles[i] + 1 << " " << cube.triangles[i + 1] + 1 << " " << cube.triangles[i + 2] + 1 << "\n";
   }
   nlohmann::json config = {{"scene", {{"camera", {{"profile", "ideal"}}}, {"meshes", {{{"mesh", path.string()}}}}}}};
   const auto instance = create(config.dump());
   CopyingSink sink;
   const gaze_pose_t down = {{0, 0, 0.6}, {1, 0, 0, 0}};
   ASSERT_EQ(capture(*instance, down, 1, sink), GAZE_OK);
   EXPECT_NEAR(sink.depth[240 * 640 + 320], 0.5, 1e-5);   // the cube's top
   EXPECT_NEAR(sink.depth[240 * 640 + 600], 0.6, 1e-5);   // the table top beside it
   std::filesystem::remove(path);
}

TEST_F(CameraSimPlugin, TakesItsIntrinsicsFromTheScene) {
   // Half the Carmine's resolution with a longer range: the frame follows, and the wall at 1 m is
   // still exact through the new projection.
   const auto instance = create(R"({"scene": {"camera": {"profile": "ideal", "intrinsics": {"width": 320, "height": 240,
      "fx": 291.5, "fy": 289.5, "cx": 159.5, "cy": 119.5, "max_range": 3.0}}, "table": {"enabled": false},
      "meshes": [{"vertices": [-3,-3,2, 3,-3,2, 3,3,2, -3,3,2], "triangles": [0,2,1, 0,3,2]}]}})");
   gaze_intrinsics_t k{};
   ASSERT_EQ(camera(*instance).get_intrinsics(&instance->component(), &k, nullptr), GAZE_OK);
   EXPECT_EQ(k.width, 320u);
   EXPECT_EQ(k.height, 240u);
   EXPECT_EQ(k.fx, 291.5);
   EXPECT_EQ(k.max_range, 3.0);
   CopyingSink sink;
   ASSERT_EQ(capture(*instance, origin_, 1, sink), GAZE_OK);
   EXPECT_EQ(sink.last.intrinsics.width, 320u);
   EXPECT_EQ(sink.last.row_stride, 320u * sizeof(float));
   ASSERT_EQ(sink.depth.size(), 320u * 240u);
   for (float z : sink.depth) ASSERT_NEAR(z, 2.0, 1e-5);  // beyond the Carmine's 1.4 m, within this camera's 3 m
}

} // namespace
} // namespace gaze
