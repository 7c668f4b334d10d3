// The `scene` config: what parses, and every refusal naming its key path; mesh files and the paper's
// objects as mesh sources; the table.
#include "plugins/camera-sim/scene_config.h"
#include "plugins/camera-sim/sim_camera.h"
#include "tests/plugins/camera-sim/camera_sim_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace gaze::camera_sim {
namespace {

using nlohmann::json;

/// Passes when parse_scene(text) throws ConfigError whose message starts with `path` + ":" and contains `fragment`.
::testing::AssertionResult refused(const json &scene, const std::string &path, const std::string &fragment = "") {
   try {
      parse_scene(scene);
   } catch (const ConfigError &e) {
      const std::string what = e.what();
      if (what.rfind(path + ":", 0) != 0) return ::testing::AssertionFailure() << "does not start with " << path << ": " << what;
      if (what.find(fragment) == std::string::npos) return ::testing::AssertionFailure() << "lacks \"" << fragment << "\": " << what;
      return ::testing::AssertionSuccess();
   }
   return ::testing::AssertionFailure() << "accepted " << scene.dump();
}

::testing::AssertionResult refused(const std::string &text, const std::string &path, const std::string &fragment = "") {
   return refused(json::parse(text), path, fragment);
}

::testing::AssertionResult refused(const char *text, const std::string &path, const std::string &fragment = "") {
   return refused(json::parse(text), path, fragment);
}

std::string temp_file(const std::string &name, const std::string &text) {
   const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
   std::ofstream(path) << text;
   return path.string();
}

TEST(CameraSimScene, ParsesTablesMeshesPosesAndDefaults) {
   const SceneDescription empty = parse_scene(json::object());
   EXPECT_TRUE(empty.table.enabled);
   EXPECT_EQ(empty.table.size_x, 1.0);
   EXPECT_EQ(empty.table.size_y, 0.8);
   EXPECT_EQ(empty.table.thickness, 0.05);
   EXPECT_TRUE(empty.meshes.empty());
   const SceneDescription s = parse_scene(json::parse(R"({
      "table": {"size": [1.2, 0.6], "thickness": 0.03, "center": [0.1, -0.2]},
      "meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0, 1, 2], "transparent": true, "name": "glass",
                  "pose": {"position": [0.1, 0.2, 0.3], "orientation": [0, 0, 0.7071, 0.7071]}},
                 {"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [2, 1, 0]}]})"));
   EXPECT_EQ(s.table.size_x, 1.2);
   EXPECT_EQ(s.table.center_y, -0.2);
   ASSERT_EQ(s.meshes.size(), 2u);
   EXPECT_TRUE(s.meshes[0].transparent);
   EXPECT_EQ(s.meshes[0].name, "glass");
   EXPECT_EQ(s.meshes[1].name, "scene.meshes[1]");
   EXPECT_EQ(s.meshes[0].pose.position.z, 0.3);
   const gaze_quat_t &q = s.meshes[0].pose.orientation;
   EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-12);  // normalised
   EXPECT_EQ(s.meshes[1].pose.orientation.w, 1.0);
   EXPECT_EQ(s.meshes[1].mesh.triangles, (std::vector<uint32_t>{2, 1, 0}));
   EXPECT_FALSE(parse_scene(json::parse(R"({"table": {"enabled": false}})")).table.enabled);
   EXPECT_EQ(mesh_source_keys(), (std::vector<std::string>{"mesh", "object", "vertices"}));
}

TEST(CameraSimScene, RefusalsNameTheKeyPath) {
   EXPECT_TRUE(refused(R"([1])", "scene", "object"));
   EXPECT_TRUE(refused(R"({"tables": {}})", "scene.tables", "unknown key"));
   EXPECT_TRUE(refused(R"({"table": {"size": [1, -1]}})", "scene.table.size[1]", "positive"));
   EXPECT_TRUE(refused(R"({"table": {"size": [1]}})", "scene.table.size", "2 numbers"));
   EXPECT_TRUE(refused(R"({"table": {"thickness": "thick"}})", "scene.table.thickness", "number"));
   EXPECT_TRUE(refused(R"({"table": {"enabled": 1}})", "scene.table.enabled", "true or false"));
   EXPECT_TRUE(refused(R"({"meshes": {}})", "scene.meshes", "array"));
   EXPECT_TRUE(refused(R"({"meshes": [{}]})", "scene.meshes[0]", "no mesh"));
   const std::string tri = R"("vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0, 1, 2])";
   EXPECT_TRUE(refused(R"({"meshes": [{)" + tri + R"(, "colour": "red"}]})", "scene.meshes[0].colour", "unknown key"));
   EXPECT_TRUE(refused(R"({"meshes": [{)" + tri + R"(, "mesh": "a.obj"}]})", "scene.meshes[0]", "one mesh source"));
   EXPECT_TRUE(refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1]}]})", "scene.meshes[0].triangles", "missing"));
   EXPECT_TRUE(refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1], "triangles": [0,1,2]}]})",
                       "scene.meshes[0].vertices", "multiple of 3"));
   EXPECT_TRUE(refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,"x", 0,1,0], "triangles": [0,1,2]}]})",
                       "scene.meshes[0].vertices[5]", "number"));
   // JSON text cannot carry an infinity (nlohmann refuses 1e999), but a config built in code can.
   json infinite = json::parse(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1,2]}]})");
   infinite["meshes"][0]["vertices"][8] = std::numeric_limits<double>::infinity();
   EXPECT_TRUE(refused(infinite, "scene.meshes[0].vertices[8]", "finite"));
   infinite["meshes"][0]["vertices"][8] = 1e300;
   EXPECT_TRUE(refused(infinite, "scene.meshes[0].vertices[8]", "float range"));
   EXPECT_TRUE(refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1,3]}]})",
                       "scene.meshes[0].triangles[2]", "out of range (3 vertices)"));
   EXPECT_TRUE(refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,-1,2]}]})",
                       "scene.meshes[0].triangles[1]", "out of range"));
   EXPECT_TRUE(refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1.5,2]}]})",
                       "scene.meshes[0].triangles[1]", "integer"));
   EXPECT_TRUE(refused(R"({"meshes": [{)" + tri + R"(, "pose": {"position": [0, null, 0]}}]})",
                       "scene.meshes[0].pose.position[1]", "number"));  // a NaN written as JSON is null
   json far = json::parse(R"({"meshes": [{)" + tri + R"(, "pose": {"position": [0, 0, 0]}}]})");
   far["meshes"][0]["pose"]["position"][1] = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(refused(far, "scene.meshes[0].pose.position[1]", "finite"));
   EXPECT_TRUE(refused(R"({"meshes": [{)" + tri + R"(, "pose": {"orientation": [0, 0, 0, 2]}}]})",
                       "scene.meshes[0].pose.orientation", "unit quaternion"));
   EXPECT_TRUE(refused(R"({"meshes": [{)" + tri + R"(, "pose": {"orientation": [0, 0, 1]}}]})",
                       "scene.meshes[0].pose.orientation", "4 numbers"));
   EXPECT_TRUE(refused(R"({"meshes": [{)" + tri + R"(, "pose": {"rotation": [0, 0, 0, 1]}}]})",
                       "scene.meshes[0].pose.rotation", "unknown key"));
   EXPECT_TRUE(refused(R"({"meshes": [{)" + tri + R"(, "transparent": "yes"}]})", "scene.meshes[0].transparent", "true or false"));
   EXPECT_TRUE(refused(R"({"meshes": [{"mesh": "/nonexistent/gaze/mug.obj"}]})", "scene.meshes[0].mesh", "no such file"));
   EXPECT_TRUE(refused(R"({"meshes": [{"mesh": 3}]})", "scene.meshes[0].mesh", "path"));
   EXPECT_TRUE(refused(R"({"meshes": [{"object": "teapot"}]})", "scene.meshes[0].object", "mug1"));  // lists the ids
   EXPECT_TRUE(refused(R"({"meshes": [{"object": 7}]})", "scene.meshes[0].object", "paper object id"));
   EXPECT_TRUE(refused(R"({"meshes": [{"object": "mug1", "seed": -1}]})", "scene.meshes[0].seed", "integer"));
   EXPECT_TRUE(refused(R"({"meshes": [{"object": "mug1", "obj": "x"}]})", "scene.meshes[0].obj", "unknown key"));
}

TEST(CameraSimScene, MeshFilesAndPaperObjectsAreMeshSources) {
   const std::string path = temp_file("gaze_camera_sim_quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
   const SceneDescription s = parse_scene(json{{"meshes", json::array({{{"mesh", path}}})}});
   ASSERT_EQ(s.meshes.size(), 1u);
   EXPECT_EQ(s.meshes[0].mesh.triangle_count(), 2u);
   const std::string broken = temp_file("gaze_camera_sim_broken.obj", "v 0 0 0\nf 1 2 3\n");
   EXPECT_TRUE(refused(json{{"meshes", json::array({{{"mesh", broken}}})}}.dump(), "scene.meshes[0].mesh", "line 2"));
   std::filesystem::remove(path);
   std::filesystem::remove(broken);

   // The paper's objects (core/objects), their material with them; "transparent" still overrides it.
   const SceneDescription objects = parse_scene(json::parse(
       R"({"meshes": [{"object": "mug1"}, {"object": "glass2", "seed": 3}, {"object": "glass2", "transparent": false}]})"));
   ASSERT_EQ(objects.meshes.size(), 3u);
   EXPECT_GT(objects.meshes[0].mesh.triangle_count(), 100u);
   EXPECT_FALSE(objects.meshes[0].transparent);
   EXPECT_TRUE(objects.meshes[1].transparent);
   EXPECT_FALSE(objects.meshes[2].transparent);
   EXPECT_NE(objects.meshes[1].mesh.vertices, objects.meshes[2].mesh.vertices);  // seed 3 is a variation
}

TEST(CameraSimScene, TheTableTopIsThePlaneZZeroWithItsConfiguredExtent) {
   // Looking straight down from 1 m above the table centre.
   const SceneDescription scene = parse_scene(json::parse(R"({"table": {"size": [0.6, 0.4], "center": [0.05, 0]}})"));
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
