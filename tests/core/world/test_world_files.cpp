// Saving and loading the world model: Λ through .ot (lossless) and .bt (classes), Γ through PCD and
// PLY, each back into a fresh World; malformed files refused with the file named and nothing changed.
#include "core/world/world_files.h"

#include "core/test_support.h"
#include "core/world/world_test_support.h"

#include <nlohmann/json.hpp>

#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <tuple>
#include <unistd.h>

namespace gaze {
namespace {

WorldConfig coarse() {
   WorldConfig c;
   c.resolution = 0.005;
   return c;
}

std::string temp_path(const std::string &name) {
   return "/tmp/gaze_test_world_files_" + std::to_string(::getpid()) + "_" + name;
}

class SavedWorld : public ::testing::Test {
protected:
   static void SetUpTestSuite() {
      world_ = new World(coarse());
      test::Scene scene;
      scene.ball = false;
      test::integrate_view(*world_, scene, test::eye_at(0, 45, 0.5));
      test::integrate_view(*world_, scene, test::eye_at(120, 45, 0.5));
   }
   static void TearDownTestSuite() {
      delete world_;
      world_ = nullptr;
   }
   struct Cleanup {
      std::string path;
      ~Cleanup() { std::remove(path.c_str()); }
   };
   static World *world_;
};
World *SavedWorld::world_ = nullptr;

TEST_F(SavedWorld, AnOtCheckpointRestoresEveryVoxelOfTheMirrorAndTheTree) {
   const Cleanup file{temp_path("map.ot")};
   save_world_file(*world_, file.path);
   World restored(coarse());
   const WorldLoadReport report = load_world_file(restored, file.path);
   EXPECT_EQ(report.kind, "map");
   EXPECT_EQ(report.nodes, world_->tree().size());
   EXPECT_GT(report.mirrored_voxels, 0u);
   const DenseGrid &a = world_->grid(), &b = restored.grid();
   ASSERT_EQ(a.voxel_count(), b.voxel_count());
   uint64_t known = 0, differ = 0;
   for (size_t i = 0; i < a.voxel_count(); ++i) {
      const float x = a.at(i), y = b.at(i);
      known += DenseGrid::known(x);
      differ += DenseGrid::known(x) != DenseGrid::known(y) || (DenseGrid::known(x) && x != y);
   }
   EXPECT_EQ(differ, 0u);
   EXPECT_EQ(report.mirrored_voxels, known);  // every known mirror voxel, expanded from pruned leaves
   EXPECT_EQ(restored.tree().size(), world_->tree().size());
   EXPECT_DOUBLE_EQ(restored.tree().getClampingThresMax(), world_->tree().getClampingThresMax());
   const nlohmann::json json = world_load_report_to_json(report);
   EXPECT_EQ(json.at("path"), file.path);
}

TEST_F(SavedWorld, ABtViewKeepsEveryVoxelsClass) {
   const Cleanup file{temp_path("map.bt")};
   save_world_file(*world_, file.path);
   World restored(coarse());
   load_world_file(restored, file.path);
   const DenseGrid &a = world_->grid(), &b = restored.grid();
   const SensorLogOdds sensor(coarse().sensor);
   uint64_t differ = 0;
   for (size_t i = 0; i < a.voxel_count(); ++i) differ += classify(a.at(i), sensor) != classify(b.at(i), sensor);
   EXPECT_EQ(differ, 0u);
}

TEST_F(SavedWorld, APcdOrPlyOfGammaBecomesTheObjectCloudOfAnotherWorld) {
   for (const char *extension : {".pcd", ".ply"}) {
      SCOPED_TRACE(extension);
      const Cleanup file{temp_path(std::string("gamma") + extension)};
      save_world_file(*world_, file.path);
      World restored(coarse());
      const WorldLoadReport report = load_world_file(restored, file.path);
      EXPECT_EQ(report.kind, "object_cloud");
      EXPECT_EQ(report.file_points, world_->object_cloud().size());
      std::set<std::tuple<float, float, float>> saved, loaded;
      for (const ObjectPoint &p : world_->object_cloud().points()) saved.insert({p.position[0], p.position[1], p.position[2]});
      for (const ObjectPoint &p : restored.object_cloud().points()) loaded.insert({p.position[0], p.position[1], p.position[2]});
      EXPECT_EQ(saved, loaded);
      EXPECT_GT(restored.object_cloud().points_with_normal(), restored.object_cloud().size() * 9 / 10);
      const gaze_world_info_t a = world_->info(), b = restored.info();
      EXPECT_DOUBLE_EQ(a.object_box_min.x, b.object_box_min.x);
      EXPECT_DOUBLE_EQ(a.object_box_max.z, b.object_box_max.z);
   }
}

TEST_F(SavedWorld, MalformedFilesAreRefusedNamingTheFileAndChangeNothing) {
   const Cleanup good{temp_path("good.ot")};
   save_world_file(*world_, good.path);
   std::ifstream in(good.path, std::ios::binary);
   const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
   const Cleanup cut{temp_path("cut.ot")};
   std::ofstream(cut.path, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
   World target(coarse());
   test::Scene scene;
   test::integrate_view(target, scene, test::eye_at(60, 45, 0.5));
   const size_t tree_size = target.tree().size(), gamma = target.object_cloud().size();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_IO, {cut.path.c_str(), "byte"}, [&] { load_world_file(target, cut.path); }));

   const Cleanup empty{temp_path("empty.pcd")};
   std::ofstream(empty.path, std::ios::binary).flush();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_IO, {empty.path.c_str()}, [&] { load_world_file(target, empty.path); }));
   const Cleanup garbage{temp_path("garbage.ply")};
   std::ofstream(garbage.path, std::ios::binary) << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n1\n";
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_IO, {garbage.path.c_str(), "line"}, [&] { load_world_file(target, garbage.path); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_NOT_FOUND, {"never.bt"}, [&] { load_world_file(target, temp_path("never.bt")); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"unknown extension"}, [&] { load_world_file(target, good.path + ".txt"); }));

   World fine(WorldConfig{});  // 2.5 mm: the 5 mm file does not fit
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {good.path.c_str(), "resolution"}, [&] { load_world_file(fine, good.path); }));
   EXPECT_EQ(target.tree().size(), tree_size);
   EXPECT_EQ(target.object_cloud().size(), gamma);
}

} // namespace
} // namespace gaze
