// What the camera makes of a gaze.scene/1 scene (core/scene): the object first at its placed pose
// with its material, then the static meshes; the table's extent; a capture sees the placed object.
#include "core/scene/scene_file.h"
#include "plugins/camera-sim/scene.h"
#include "plugins/camera-sim/sim_camera.h"
#include "tests/plugins/camera-sim/camera_sim_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace gaze::camera_sim {
namespace {

using nlohmann::json;

/// The height of the highest vertex of `mesh`.
double top_of(const TriangleMesh &mesh) {
   double top = -1e9;
   for (size_t i = 2; i < mesh.vertices.size(); i += 3) top = std::max(top, static_cast<double>(mesh.vertices[i]));
   return top;
}

TEST(CameraSimScene, TheObjectComesFirstAtItsPlacedPoseWithItsMaterial) {
   const gaze::Scene scene = gaze::parse_scene(json::parse(R"({
      "object": {"id": "glass2", "pose": {"position": [0.1, 0, 0]}, "placement": {"seed": 5, "offset": 0.05}},
      "meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0, 1, 2]}]})"));
   const SceneDescription d = scene_description(scene);
   ASSERT_EQ(d.meshes.size(), 2u);
   EXPECT_EQ(d.meshes[0].name, "scene.object");
   EXPECT_TRUE(d.meshes[0].transparent);  // glass2
   EXPECT_EQ(d.meshes[0].mesh.vertices, scene.object->model.mesh.vertices);
   EXPECT_EQ(d.meshes[0].pose.position.x, scene.object->world_pose.position.x);
   EXPECT_EQ(d.meshes[0].pose.orientation.z, scene.object->world_pose.orientation.z);
   EXPECT_FALSE(d.meshes[1].transparent);
   EXPECT_TRUE(d.table.enabled);
}

TEST(CameraSimScene, ACaptureFromAboveSeesTheObjectWhereThePlacementPutIt) {
   // The coke can, moved by its placement 11.6 cm (sideways, +y) from the written origin: from 1 m above, the pixel
   // over the placed axis sees the can's top, the pixel over the written origin the table.
   const gaze::Scene scene = gaze::parse_scene(json::parse(R"({"camera": {"profile": "ideal", "intrinsics": {"max_range": 2.0}},
      "object": {"id": "coke", "placement": {"seed": 12, "yaw": [0, 0], "offset": 0.12}}})"));
   const gaze_vec3_t at = scene.object->world_pose.position;
   ASSERT_GT(std::hypot(at.x, at.y), 0.1) << "seed 12 must move the can by more than its radius";
   SimulatedCamera camera(scene);
   const gaze_pose_t down = {{0, 0, 1.0}, {1, 0, 0, 0}};  // optical x = world x, y = −world y
   const std::vector<float> &depth = camera.capture(down, 1);
   const gaze_intrinsics_t k = camera.intrinsics();
   const double top = top_of(scene.object->model.mesh);
   auto pixel = [&](double x, double y, double z) {
      const long col = std::lround(k.cx + k.fx * x / (1.0 - z)), row = std::lround(k.cy - k.fy * y / (1.0 - z));
      return depth[static_cast<size_t>(row) * k.width + static_cast<size_t>(col)];
   };
   EXPECT_NEAR(pixel(at.x, at.y, top), 1.0 - top, 5e-3);  // the lid, recessed 3 mm inside the rim at the centre
   EXPECT_NEAR(pixel(0.0, 0.0, 0.0), 1.0, 1e-5);          // the table where the can would have been
}

TEST(CameraSimScene, TheTableTopIsThePlaneZZeroWithItsConfiguredExtent) {
   // Looking straight down from 1 m above the table centre.
   const SceneDescription scene = scene_description(gaze::parse_scene(json::parse(R"({"table": {"size": [0.6, 0.4], "center": [0.05, 0]}})")));
   NoiseParams ideal;
   ideal.profile = NoiseProfile::ideal;
   SimulatedCamera camera(scene, ideal, carmine_intrinsics());
   const gaze_pose_t down = {{0.05, 0, 1.0}, {1, 0, 0, 0}};  // optical z = −world z, x = world x, y = −world y
   const std::vector<float> &depth = camera.capture(down, 1);
   const gaze_intrinsics_t k = carmine_intrinsics();
   for (uint32_t row = 0; row < 480; row += 5)
      for (uint32_t col = 0; col < 640; col += 5) {
         const auto s = test::ray_slope(k, col, row);  // world offsets from the centre at 1 m: (s0, −s1)
         const bool over = std::fabs(s[0]) < 0.3 - 1e-3 && std::fabs(s[1]) < 0.2 - 1e-3;
         const bool off = std::fabs(s[0]) > 0.3 + 1e-3 || std::fabs(s[1]) > 0.2 + 1e-3;
         const float z = depth[row * 640 + col];
         if (over) { EXPECT_NEAR(z, 1.0, 1e-5) << row << " " << col; }
         if (off) { EXPECT_EQ(z, 0.0f) << row << " " << col; }  // past the edges the rays miss
      }
}

} // namespace
} // namespace gaze::camera_sim
