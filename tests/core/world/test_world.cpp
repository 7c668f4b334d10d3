// The world model end to end: two views of a can on a table integrated into Λ and Γ, then the
// queries a utility makes through the host (info, visible sets with u₂ sums, occupancy).
#include "core/world/world.h"

#include "core/common/carmine.h"
#include "core/test_support.h"
#include "core/views/view_set.h"
#include "core/world/world_test_support.h"

#include <nlohmann/json.hpp>

#include <limits>

namespace gaze {
namespace {

WorldConfig small_world() {
   WorldConfig c;
   c.resolution = 0.005;  // coarse keeps the test quick; the benches run 2.5 mm
   return c;
}

class WorldTwoViews : public ::testing::Test {
protected:
   void SetUp() override {
      test::Scene scene;
      scene.ball = false;
      first_ = test::integrate_view(world_, scene, test::eye_at(0, 45, 0.5));
      test::integrate_view(world_, scene, test::eye_at(120, 45, 0.5));
   }
   World world_{small_world()};
   IntegrationReport first_;
};

TEST_F(WorldTwoViews, IntegratesTheMapAndMergesTheCanIntoGamma) {
   EXPECT_EQ(first_.frame, 0u);
   EXPECT_GT(first_.map.occupied_voxels, 100u);
   EXPECT_GT(first_.map.free_voxels, first_.map.occupied_voxels);
   EXPECT_TRUE(first_.segmentation.plane.found);
   const gaze_world_info_t info = world_.info();
   EXPECT_EQ(info.frames_integrated, 2u);
   EXPECT_GT(info.object_point_count, 100u);
   // Γ is the can (Ø66 × 122 mm at the origin) with the default 3 cm padding.
   EXPECT_GT(info.object_box_min.x, -0.033 - 0.03 - 0.01);
   EXPECT_LT(info.object_box_max.x, 0.033 + 0.03 + 0.01);
   EXPECT_LT(info.object_box_max.z, 0.122 + 0.03 + 0.01);
   EXPECT_NEAR(info.log_odds_hit, 0.8473, 1e-4);
   EXPECT_DOUBLE_EQ(info.resolution, 0.005);
}

TEST_F(WorldTwoViews, OccupancyFindsTheCanWallAndFreeSpaceInFrontOfIt) {
   const gaze_vec3_t eye = test::eye_at(0, 45, 0.5);
   const gaze_vec3_t points[] = {{0.0335, 0.0, 0.08},                         // the can's wall facing view 0
                                 {0.5 * eye.x, 0.5 * eye.y, 0.06 + 0.5 * (eye.z - 0.06)},  // halfway to the camera
                                 {0.0, 0.0, 0.30}};                           // above the can, never on a ray? free or unknown
   float log_odds[3];
   gaze_voxel_class_t classes[3];
   world_.occupancy(points, 3, log_odds, classes);
   EXPECT_EQ(classes[0], GAZE_VOXEL_OCCUPIED);
   EXPECT_EQ(classes[1], GAZE_VOXEL_FREE);
   EXPECT_LT(log_odds[1], 0.0f);
   const gaze_vec3_t bad[] = {{std::numeric_limits<double>::quiet_NaN(), 0, 0}};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"points[0]"}, [&] { world_.occupancy(bad, 1, nullptr, nullptr); }));
}

TEST_F(WorldTwoViews, VisibleSetsOfTheObjectBoxGiveU2SumsForEveryView) {
   const ViewSet views = hemisphere_views();
   gaze_visibility_query_t q{};
   q.views = views.views().data();
   q.view_count = static_cast<uint32_t>(views.size());
   q.ray_width = 80;
   q.ray_height = 60;
   q.intrinsics = carmine_intrinsics();
   q.region = GAZE_REGION_OBJECT_BOX;
   q.method = GAZE_VISIBILITY_RAY_CAST;
   q.clamp_predicted_update = 1;
   std::vector<gaze_visibility_summary_t> s(views.size());
   world_.visible_set(q, nullptr, s.data());
   uint64_t seen = 0;
   for (const auto &v : s) {
      EXPECT_EQ(v.visible_count, v.free_count + v.occupied_count + v.unknown_count);
      EXPECT_TRUE(std::isfinite(v.information_sum));
      EXPECT_GE(v.entropy_sum, 0.0);
      seen += v.visible_count > 0;
   }
   // Unknown space occludes (SPEC.md): after two views only the views near the observed directions
   // see into the box; view 0 (azimuth 0°, elevation 41.6°) is next to the first one.
   EXPECT_GT(s[0].visible_count, 0u);
   EXPECT_GE(seen, 2u);
   EXPECT_LT(seen, views.size());

   // The sink receives exactly D voxels per view, each inside the object box.
   struct Collected {
      std::vector<uint64_t> counts;
      gaze_vec3_t lo, hi;
      bool inside = true;
   } collected{std::vector<uint64_t>(views.size()), world_.info().object_box_min, world_.info().object_box_max};
   gaze_voxel_sink_t sink{&collected, [](const gaze_voxel_sink_t *self, uint32_t view, const gaze_voxel_t *voxels, uint64_t n) {
                             auto *c = static_cast<Collected *>(self->context);
                             c->counts[view] = n;
                             for (uint64_t i = 0; i < n; ++i) {
                                const gaze_vec3_t &p = voxels[i].centre;
                                const double slack = 0.005;
                                c->inside = c->inside && p.x >= c->lo.x - slack && p.x <= c->hi.x + slack && p.z >= c->lo.z - slack &&
                                            p.z <= c->hi.z + slack;
                             }
                             return gaze_status_t{GAZE_OK};
                          }};
   world_.visible_set(q, &sink, nullptr);
   for (size_t i = 0; i < views.size(); ++i) EXPECT_EQ(collected.counts[i], s[i].visible_count) << "view " << i;
   EXPECT_TRUE(collected.inside);

   // An explicit voxel set: the region's own voxels only.
   const gaze_vec3_t wall[] = {{0.0335, 0.0, 0.08}, {0.0, 0.0, 0.30}};
   q.region = GAZE_REGION_VOXELS;
   q.voxel_centres = wall;
   q.voxel_count = 2;
   world_.visible_set(q, nullptr, s.data());
   for (const auto &v : s) EXPECT_LE(v.visible_count, 2u);
}

TEST(World, AnEmptyWorldSeesNothingOfAnEmptyObjectBox) {
   World world(small_world());
   const ViewSet views = hemisphere_views();
   gaze_visibility_query_t q{};
   q.views = views.views().data();
   q.view_count = static_cast<uint32_t>(views.size());
   q.ray_width = q.ray_height = 16;
   q.intrinsics = carmine_intrinsics();
   q.region = GAZE_REGION_OBJECT_BOX;
   q.clamp_predicted_update = 1;
   std::vector<gaze_visibility_summary_t> s(views.size());
   world.visible_set(q, nullptr, s.data());
   for (const auto &v : s) EXPECT_EQ(v.visible_count, 0u);
   EXPECT_EQ(world.info().object_point_count, 0u);
}

TEST(World, AnEmptyViewIsAValidObservation) {
   World world(small_world());
   gaze_cloud_t cloud{};
   cloud.stride = 12;
   cloud.sensor_origin = {0.3, 0.0, 0.4};
   const IntegrationReport r = world.integrate_cloud(cloud);
   EXPECT_EQ(r.map.rays, 0u);
   EXPECT_EQ(world.info().frames_integrated, 1u);
   cloud.sensor_origin.x = std::numeric_limits<double>::infinity();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"origin"}, [&] { world.integrate_cloud(cloud); }));
}

TEST(WorldConfig, ReadsJsonAndRefusesMistakesNamingTheKeyPath) {
   const WorldConfig c = world_config_from_json(nlohmann::json::parse(
      R"({"resolution": 0.004, "sensor": {"prob_hit": 0.65}, "collision": {"model": "classified"}})"));
   EXPECT_DOUBLE_EQ(c.resolution, 0.004);
   EXPECT_DOUBLE_EQ(c.sensor.prob_hit, 0.65);
   EXPECT_EQ(c.collision.model, CollisionModel::classified);
   EXPECT_EQ(world_config_to_json(world_config_from_json(world_config_to_json(c))), world_config_to_json(c));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"world.sensor.prob_hot", "unknown key"},
                                  [] { world_config_from_json(nlohmann::json::parse(R"({"sensor": {"prob_hot": 0.7}})")); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"world.resolution", "positive"},
                                  [] { world_config_from_json(nlohmann::json::parse(R"({"resolution": 0})")); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"world.workspace", "key range"},
                                  [] { world_config_from_json(nlohmann::json::parse(R"({"resolution": 0.001, "workspace_max": [40, 1, 1]})")); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"world.collision.model"},
                                  [] { world_config_from_json(nlohmann::json::parse(R"({"collision": {"model": "maybe"}})")); }));
}

} // namespace
} // namespace gaze
