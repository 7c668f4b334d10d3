// The table and the static "meshes" of a scene: what parses, every refusal naming its key path, mesh
// files and the paper's objects as mesh sources.
#include "core/scene/scene_meshes.h"
#include "tests/core/scene/scene_test_support.h"

#include <gtest/gtest.h>

#include <limits>

namespace gaze {
namespace {

using nlohmann::json;
using test::scene_refused;

TEST(SceneMeshes, ParsesTablesMeshesPosesAndDefaults) {
   const Scene empty = parse_scene(json::object());
   EXPECT_TRUE(empty.table.enabled);
   EXPECT_EQ(empty.table.size_x, 1.0);
   EXPECT_EQ(empty.table.size_y, 0.8);
   EXPECT_EQ(empty.table.thickness, 0.05);
   EXPECT_TRUE(empty.meshes.empty());
   EXPECT_FALSE(empty.object);
   const Scene s = parse_scene(json::parse(R"({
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

TEST(SceneMeshes, RefusalsNameTheKeyPath) {
   EXPECT_TRUE(scene_refused(R"([1])", "scene", "object"));
   EXPECT_TRUE(scene_refused(R"({"tables": {}})", "scene.tables", "unknown key"));
   EXPECT_TRUE(scene_refused(R"({"table": {"size": [1, -1]}})", "scene.table.size[1]", "positive"));
   EXPECT_TRUE(scene_refused(R"({"table": {"size": [1]}})", "scene.table.size", "2 numbers"));
   EXPECT_TRUE(scene_refused(R"({"table": {"thickness": "thick"}})", "scene.table.thickness", "number"));
   EXPECT_TRUE(scene_refused(R"({"table": {"enabled": 1}})", "scene.table.enabled", "true or false"));
   EXPECT_TRUE(scene_refused(R"({"meshes": {}})", "scene.meshes", "array"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{}]})", "scene.meshes[0]", "no mesh"));
   const std::string tri = R"("vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0, 1, 2])";
   EXPECT_TRUE(scene_refused(R"({"meshes": [{)" + tri + R"(, "colour": "red"}]})", "scene.meshes[0].colour", "unknown key"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{)" + tri + R"(, "mesh": "a.obj"}]})", "scene.meshes[0]", "one mesh source"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1]}]})", "scene.meshes[0].triangles", "missing"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1], "triangles": [0,1,2]}]})",
                             "scene.meshes[0].vertices", "multiple of 3"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,"x", 0,1,0], "triangles": [0,1,2]}]})",
                             "scene.meshes[0].vertices[5]", "number"));
   // JSON text cannot carry an infinity (nlohmann refuses 1e999), but a config built in code can.
   json infinite = json::parse(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1,2]}]})");
   infinite["meshes"][0]["vertices"][8] = std::numeric_limits<double>::infinity();
   EXPECT_TRUE(scene_refused(infinite, "scene.meshes[0].vertices[8]", "finite"));
   infinite["meshes"][0]["vertices"][8] = 1e300;
   EXPECT_TRUE(scene_refused(infinite, "scene.meshes[0].vertices[8]", "float range"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1,3]}]})",
                             "scene.meshes[0].triangles[2]", "out of range (3 vertices)"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,-1,2]}]})",
                             "scene.meshes[0].triangles[1]", "out of range"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"vertices": [0,0,0, 1,0,0, 0,1,0], "triangles": [0,1.5,2]}]})",
                             "scene.meshes[0].triangles[1]", "integer"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{)" + tri + R"(, "pose": {"position": [0, null, 0]}}]})",
                             "scene.meshes[0].pose.position[1]", "expected a number, got null"));  // NaN in JSON is null
   json far = json::parse(R"({"meshes": [{)" + tri + R"(, "pose": {"position": [0, 0, 0]}}]})");
   far["meshes"][0]["pose"]["position"][1] = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(scene_refused(far, "scene.meshes[0].pose.position[1]", "finite"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{)" + tri + R"(, "pose": {"orientation": [0, 0, 0, 2]}}]})",
                             "scene.meshes[0].pose.orientation", "unit quaternion"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{)" + tri + R"(, "pose": {"orientation": [0, 0, 1]}}]})",
                             "scene.meshes[0].pose.orientation", "4 numbers"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{)" + tri + R"(, "pose": {"rotation": [0, 0, 0, 1]}}]})",
                             "scene.meshes[0].pose.rotation", "unknown key"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{)" + tri + R"(, "transparent": "yes"}]})", "scene.meshes[0].transparent", "true or false"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"mesh": "/nonexistent/gaze/mug.obj"}]})", "scene.meshes[0].mesh", "no such file"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"mesh": 3}]})", "scene.meshes[0].mesh", "path"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"object": "teapot"}]})", "scene.meshes[0].object", "mug1"));  // lists the ids
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"object": 7}]})", "scene.meshes[0].object", "paper object id"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"object": "mug1", "seed": -1}]})", "scene.meshes[0].seed", "integer"));
   EXPECT_TRUE(scene_refused(R"({"meshes": [{"object": "mug1", "obj": "x"}]})", "scene.meshes[0].obj", "unknown key"));
}

TEST(SceneMeshes, MeshFilesAndPaperObjectsAreMeshSources) {
   const test::TempFolder folder("gaze_scene_meshes");
   const std::string path = folder.write("quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
   const Scene s = parse_scene(json{{"meshes", json::array({{{"mesh", path}}})}});
   ASSERT_EQ(s.meshes.size(), 1u);
   EXPECT_EQ(s.meshes[0].mesh.triangle_count(), 2u);
   const std::string broken = folder.write("broken.obj", "v 0 0 0\nf 1 2 3\n");
   EXPECT_TRUE(scene_refused(json{{"meshes", json::array({{{"mesh", broken}}})}}, "scene.meshes[0].mesh", "line 2"));
   // Relative to the base folder when one is given (a scene file's), else to the working directory.
   EXPECT_EQ(parse_scene(json::parse(R"({"meshes": [{"mesh": "quad.obj"}]})"), "scene", folder.path().string())
                 .meshes[0].mesh.triangle_count(), 2u);
   EXPECT_EQ(resolve_scene_path("a/b.obj", "/x/y"), "/x/y/a/b.obj");
   EXPECT_EQ(resolve_scene_path("/a/b.obj", "/x/y"), "/a/b.obj");
   EXPECT_EQ(resolve_scene_path("a/b.obj", ""), "a/b.obj");

   // The paper's objects (core/objects), their material with them; "transparent" still overrides it.
   const Scene objects = parse_scene(json::parse(
       R"({"meshes": [{"object": "mug1"}, {"object": "glass2", "seed": 3}, {"object": "glass2", "transparent": false}]})"));
   ASSERT_EQ(objects.meshes.size(), 3u);
   EXPECT_GT(objects.meshes[0].mesh.triangle_count(), 100u);
   EXPECT_FALSE(objects.meshes[0].transparent);
   EXPECT_TRUE(objects.meshes[1].transparent);
   EXPECT_FALSE(objects.meshes[2].transparent);
   EXPECT_NE(objects.meshes[1].mesh.vertices, objects.meshes[2].mesh.vertices);  // seed 3 is a variation
}

} // namespace
} // namespace gaze
