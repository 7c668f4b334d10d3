// gaze.scene/1: a whole scene parses with its defaults; the object (by id or from a mesh file), its
// pose and placement, the camera and the hand; each kind of bad input is refused naming its key
// path; scene files resolve their relative paths from their folder and name themselves in errors.
#include "core/scene/scene_camera.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_object.h"
#include "tests/core/scene/scene_test_support.h"

#include "core/objects/paper_objects.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gaze {
namespace {

using nlohmann::json;
using test::scene_refused;

/// A closed unit-ish box as OBJ text (2 × 4 × 6 cm), lowest face at z = 0.5 so that the resting pose moves it.
const char *const kBoxObj =
    "v 0 0 0.5\nv 0.02 0 0.5\nv 0.02 0.04 0.5\nv 0 0.04 0.5\nv 0 0 0.56\nv 0.02 0 0.56\nv 0.02 0.04 0.56\nv 0 0.04 0.56\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

TEST(SceneFile, DefaultsAreTheCarmineTheTableAndNoObject) {
   const Scene s = parse_scene(json::object());
   EXPECT_FALSE(s.object);
   EXPECT_TRUE(s.hand.empty());
   EXPECT_EQ(s.camera.model, "carmine");
   EXPECT_EQ(s.camera.profile, "nguyen2012");
   EXPECT_EQ(s.camera.dropout, 0.02);
   EXPECT_EQ(s.camera.transparent_dropout, 0.9);
   const gaze_intrinsics_t k = s.camera.intrinsics, c = carmine_intrinsics();
   EXPECT_EQ(k.width, c.width);
   EXPECT_EQ(k.height, c.height);
   EXPECT_EQ(k.fx, c.fx);
   EXPECT_EQ(k.max_range, c.max_range);
   EXPECT_EQ(scene_camera_models(), (std::vector<std::string>{"carmine"}));
   EXPECT_NO_THROW(parse_scene(json::parse(R"({"format": "gaze.scene/1"})")));
}

TEST(SceneFile, ParsesAPaperObjectWithPosePlacementCameraAndHand) {
   const std::string hand = std::string(GAZE_TEST_HANDS_DIR) + "/dlr_hit2_like.json";
   const Scene s = parse_scene(json::parse(R"({
      "format": "gaze.scene/1",
      "object": {"id": "glass2", "seed": 4, "pose": {"position": [0.1, -0.05, 0], "orientation": [0, 0, 0.7071068, 0.7071068]},
                 "placement": {"seed": 9, "yaw": [-0.3, 0.3], "offset": 0.02}},
      "camera": {"model": "carmine", "profile": "ideal", "dropout": 0.1, "transparent_dropout": 0.5,
                 "intrinsics": {"width": 320, "height": 240, "fx": 291.5, "fy": 289.5, "cx": 159.5, "cy": 119.5,
                                "min_range": 0.2, "max_range": 3.0}},
      "hand": ")" + hand + R"("})"));
   ASSERT_TRUE(s.object);
   const SceneObject &o = *s.object;
   EXPECT_EQ(o.source, "glass2");
   EXPECT_EQ(o.seed, 4u);
   EXPECT_EQ(o.model.id, "glass2");
   EXPECT_TRUE(o.model.transparent);  // the material comes with the object
   EXPECT_EQ(o.model.mesh.vertices, make_paper_object("glass2", 4).mesh.vertices);
   EXPECT_EQ(o.pose.position.x, 0.1);
   ASSERT_TRUE(o.placement);
   EXPECT_EQ(o.placement->seed, 9u);
   EXPECT_EQ(o.placement->yaw_min, -0.3);
   EXPECT_EQ(o.placement->offset, 0.02);
   const gaze_pose_t placed = placed_pose(o.pose, *o.placement);
   EXPECT_EQ(o.world_pose.position.x, placed.position.x);
   EXPECT_EQ(o.world_pose.orientation.z, placed.orientation.z);
   EXPECT_NE(o.world_pose.position.x, o.pose.position.x);
   EXPECT_EQ(s.camera.profile, "ideal");
   EXPECT_EQ(s.camera.dropout, 0.1);
   EXPECT_EQ(s.camera.transparent_dropout, 0.5);
   EXPECT_EQ(s.camera.intrinsics.width, 320u);
   EXPECT_EQ(s.camera.intrinsics.fy, 289.5);
   EXPECT_EQ(s.camera.intrinsics.max_range, 3.0);
   EXPECT_EQ(s.hand, hand);
   // Intrinsics override key by key; the rest stay the model's.
   const Scene half = parse_scene(json::parse(R"({"camera": {"intrinsics": {"max_range": 2.5}}})"));
   EXPECT_EQ(half.camera.intrinsics.max_range, 2.5);
   EXPECT_EQ(half.camera.intrinsics.fx, carmine_intrinsics().fx);
   // Without a placement the world pose is the written one; "transparent" overrides the material.
   const Scene plain = parse_scene(json::parse(R"({"object": {"id": "glass2", "transparent": false, "pose": {"position": [0.3, 0, 0]}}})"));
   EXPECT_EQ(plain.object->world_pose.position.x, 0.3);
   EXPECT_FALSE(plain.object->model.transparent);
}

TEST(SceneFile, AnObjectFromAMeshFileHasItsPhysicsApproximationAndMass) {
   const test::TempFolder folder("gaze_scene_mesh_object");
   const std::string box = folder.write("box.obj", kBoxObj);
   const Scene s = parse_scene(json{{"object", {{"mesh", box}, {"mass", 0.15}}}});
   ASSERT_TRUE(s.object);
   EXPECT_EQ(s.object->model.id, "box");
   EXPECT_EQ(s.object->source, box);
   EXPECT_NEAR(s.object->model.mass, 0.15, 1e-12);
   EXPECT_FALSE(s.object->model.pieces.empty());
   EXPECT_FALSE(s.object->model.transparent);
   float lowest = 1e9f;
   for (size_t i = 2; i < s.object->model.mesh.vertices.size(); i += 3) lowest = std::min(lowest, s.object->model.mesh.vertices[i]);
   EXPECT_NEAR(lowest, 0.0f, 1e-6f);  // resting on the table: the same convention as the paper objects
   EXPECT_NEAR(parse_scene(json{{"object", {{"mesh", box}}}}).object->model.mass, kDefaultMeshObjectMass, 1e-12);
}

TEST(SceneFile, EachKindOfBadInputIsRefusedNamingItsKeyPath) {
   EXPECT_TRUE(scene_refused(R"({"objects": {}})", "scene.objects", "unknown key"));
   EXPECT_TRUE(scene_refused(R"({"format": "gaze.scene/2"})", "scene.format", "gaze.scene/1"));
   EXPECT_TRUE(scene_refused(R"({"object": "mug1"})", "scene.object", "JSON object"));
   EXPECT_TRUE(scene_refused(R"({"object": {}})", "scene.object", "no object"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "mesh": "a.obj"}})", "scene.object", "give one"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "teapot"}})", "scene.object.id", "mug1"));  // lists the known ids
   EXPECT_TRUE(scene_refused(R"({"object": {"id": 3}})", "scene.object.id", "paper object id"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "seed": 1.5}})", "scene.object.seed", "integer"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "mass": 0.1}})", "scene.object.mass", "unknown key"));
   EXPECT_TRUE(scene_refused(R"({"object": {"mesh": "/nonexistent/gaze/mug.obj"}})", "scene.object.mesh", "no such file"));
   EXPECT_TRUE(scene_refused(R"({"object": {"mesh": "/nonexistent/gaze/mug.obj", "seed": 2}})", "scene.object.seed", "unknown key"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "pose": {"position": [0, null, 0]}}})",
                             "scene.object.pose.position[1]", "expected a number, got null"));  // a NaN written as JSON
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "pose": {"orientation": [0, 0, 0.5, 0.5]}}})",
                             "scene.object.pose.orientation", "not a unit quaternion"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "transparent": 0}})", "scene.object.transparent", "true or false"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "placement": {"yaw": [0, 1]}}})", "scene.object.placement.seed", "missing"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "placement": {"seed": -4}}})", "scene.object.placement.seed", "integer"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "placement": {"seed": 1, "yaw": [1, 0]}}})", "scene.object.placement.yaw", "min <= max"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "placement": {"seed": 1, "yaw": 1}}})", "scene.object.placement.yaw", "2 numbers"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "placement": {"seed": 1, "offset": -0.1}}})", "scene.object.placement.offset", ">= 0"));
   EXPECT_TRUE(scene_refused(R"({"object": {"id": "mug1", "placement": {"seed": 1, "spin": 1}}})", "scene.object.placement.spin", "unknown key"));

   EXPECT_TRUE(scene_refused(R"({"camera": {"model": "kinect"}})", "scene.camera.model", "carmine"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"profile": "noisy"}})", "scene.camera.profile", "nguyen2012, ideal"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"dropout": 0.5}})", "scene.camera.dropout", "outside [0"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"transparent_dropout": null}})", "scene.camera.transparent_dropout", "got null"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"lens": 1}})", "scene.camera.lens", "unknown key"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"intrinsics": {"fx": 0}}})", "scene.camera.intrinsics.fx", "positive"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"intrinsics": {"fy": -5}}})", "scene.camera.intrinsics.fy", "positive"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"intrinsics": {"width": 0}}})", "scene.camera.intrinsics.width", "[1, 16384]"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"intrinsics": {"height": 20000}}})", "scene.camera.intrinsics.height", "[1, 16384]"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"intrinsics": {"width": 640.5}}})", "scene.camera.intrinsics.width", "integer"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"intrinsics": {"cx": "middle"}}})", "scene.camera.intrinsics.cx", "number"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"intrinsics": {"min_range": -1}}})", "scene.camera.intrinsics.min_range", ">= 0"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"intrinsics": {"min_range": 2.0}}})", "scene.camera.intrinsics", "less than max_range"));
   EXPECT_TRUE(scene_refused(R"({"camera": {"intrinsics": {"skew": 0}}})", "scene.camera.intrinsics.skew", "unknown key"));

   EXPECT_TRUE(scene_refused(R"({"hand": "/nonexistent/gaze/hand.json"})", "scene.hand", "no such file"));
   EXPECT_TRUE(scene_refused(R"({"hand": 1})", "scene.hand", "gaze.hand/1"));
}

TEST(SceneFile, AFileResolvesItsPathsFromItsFolderAndNamesItselfInErrors) {
   const test::TempFolder folder("gaze_scene_file");
   folder.write("models/box.obj", kBoxObj);
   folder.write("hands/h.json", "{}");  // the scene checks that the file is there; the robot parses it
   const std::string file = folder.write("scenes/box.json", R"({"format": "gaze.scene/1",
      "object": {"mesh": "../models/box.obj", "placement": {"seed": 3, "offset": 0.01}},
      "meshes": [{"mesh": "../models/box.obj", "pose": {"position": [0.2, 0, 0]}}],
      "hand": "../hands/h.json"})");
   const Scene s = load_scene_file(file);
   ASSERT_TRUE(s.object);
   EXPECT_EQ(s.object->source, (folder.path() / "models" / "box.obj").string());
   EXPECT_EQ(s.hand, (folder.path() / "hands" / "h.json").string());
   ASSERT_EQ(s.meshes.size(), 1u);
   EXPECT_EQ(s.meshes[0].mesh.triangle_count(), 12u);
   // The same file through a config value (a string), and the same pose twice.
   const Scene again = scene_from_config(json(file));
   EXPECT_EQ(again.object->world_pose.position.x, s.object->world_pose.position.x);
   EXPECT_EQ(again.object->world_pose.orientation.z, s.object->world_pose.orientation.z);

   auto message_of = [](const std::string &path, gaze_status_t status) {
      try {
         load_scene_file(path);
      } catch (const Error &e) {
         EXPECT_EQ(e.status(), status) << e.what();
         return std::string(e.what());
      }
      ADD_FAILURE() << "accepted " << path;
      return std::string();
   };
   const std::string missing = (folder.path() / "nope.json").string();
   EXPECT_EQ(message_of(missing, GAZE_ERROR_NOT_FOUND), missing + ": no such scene file");
   EXPECT_EQ(message_of(folder.path().string(), GAZE_ERROR_IO).rfind(folder.path().string() + ": ", 0), 0u);
   const std::string untagged = folder.write("untagged.json", R"({"object": {"id": "coke"}})");
   EXPECT_EQ(message_of(untagged, GAZE_ERROR_CONFIG), untagged + ": scene.format: missing: a scene file starts with "
                                                                 "\"format\": \"gaze.scene/1\"");
   const std::string broken = folder.write("broken.json", "{\"format\": \"gaze.scene/1\",");
   EXPECT_EQ(message_of(broken, GAZE_ERROR_CONFIG).rfind(broken + ": not valid JSON (byte", 0), 0u);
   const std::string bad = folder.write("bad.json", R"({"format": "gaze.scene/1", "object": {"mesh": "../models/box.obj"}})");
   EXPECT_NE(message_of(bad, GAZE_ERROR_CONFIG).find(bad + ": scene.object.mesh: "), std::string::npos);

   EXPECT_THROW(scene_from_config(json(3)), Error);
   EXPECT_THROW(scene_from_config(json("")), Error);
   EXPECT_TRUE(scene_from_config(json::object()).meshes.empty());
}

TEST(SceneFile, TheShippedExampleLoads) {
   const Scene s = load_scene_file(std::string(GAZE_TEST_SCENE_DIR) + "/mug1_on_table.json");
   ASSERT_TRUE(s.object);
   EXPECT_EQ(s.object->model.id, "mug1");
   ASSERT_TRUE(s.object->placement);
   const double dx = s.object->world_pose.position.x, dy = s.object->world_pose.position.y;
   EXPECT_LE(std::hypot(dx, dy), 0.03);
   EXPECT_GT(std::hypot(dx, dy), 0.0);
   EXPECT_EQ(std::filesystem::path(s.hand).filename(), "dlr_hit2_like.json");
   EXPECT_TRUE(std::filesystem::is_regular_file(s.hand));
}

} // namespace
} // namespace gaze
