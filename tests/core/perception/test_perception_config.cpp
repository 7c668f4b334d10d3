// Perception settings: defaults, JSON reading with errors that name the key path, round trip.
#include "core/perception/perception_config.h"

#include "core/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace gaze {
namespace {

using nlohmann::json;

::testing::AssertionResult refused(const json &config, std::initializer_list<const char *> fragments) {
   return test::throws_error(GAZE_ERROR_CONFIG, fragments, [&] { perception_config_from_json(config); });
}

TEST(PerceptionConfig, DefaultsAreValidAndDocumentedValues) {
   const PerceptionConfig c;
   EXPECT_NO_THROW(check_perception_config(c));
   EXPECT_DOUBLE_EQ(c.voxel_size, 0.0025);
   EXPECT_DOUBLE_EQ(c.table.distance_threshold, 0.005);
   EXPECT_DOUBLE_EQ(c.cluster.tolerance, 0.01);
   EXPECT_DOUBLE_EQ(c.surface.curvature_radius, 0.015);
   EXPECT_EQ(c.table.axis.z, 1.0);
   EXPECT_EQ(c.surface.curvature_method, CurvatureMethod::quadric);
   // {} is the defaults.
   EXPECT_EQ(perception_config_to_json(perception_config_from_json(json::object())), perception_config_to_json(c));
}

TEST(PerceptionConfig, ReadsEveryKeyAndRoundTrips) {
   const json in = {
       {"workspace_centre", {0.1, -0.2, 0.05}},
       {"voxel_size", 0.003},
       {"box_padding", 0.0},
       {"seed", 18446744073709551615ull},
       {"table",
        {{"enabled", true}, {"distance_threshold", 0.004}, {"max_iterations", 200}, {"probability", 0.999},
         {"axis", {0.0, 0.1, 1.0}}, {"angle_tolerance_deg", 5.0}, {"min_inliers", 100}, {"height_min", -0.5},
         {"height_max", 0.7}, {"refine", false}, {"remove_below", false}}},
       {"cluster", {{"tolerance", 0.02}, {"min_size", 10}, {"max_size", 5000}, {"max_centre_distance", 0.5}}},
       {"surface", {{"normal_radius", 0.02}, {"normal_neighbours", 30}, {"curvature_radius", 0.025}, {"curvature_method", "pcl"}}},
   };
   const PerceptionConfig c = perception_config_from_json(in);
   EXPECT_EQ(c.workspace_centre.y, -0.2);
   EXPECT_EQ(c.seed, 18446744073709551615ull);
   EXPECT_EQ(c.table.max_iterations, 200u);
   EXPECT_EQ(c.table.axis.y, 0.1);
   EXPECT_FALSE(c.table.refine);
   EXPECT_EQ(c.cluster.max_size, 5000u);
   EXPECT_EQ(c.surface.normal_neighbours, 30u);
   EXPECT_EQ(c.surface.curvature_method, CurvatureMethod::pcl);
   EXPECT_EQ(perception_config_to_json(c), in);
   EXPECT_EQ(perception_config_to_json(perception_config_from_json(perception_config_to_json(c))), in);
}

TEST(PerceptionConfig, UnknownKeysAreRefusedNamingThePath) {
   EXPECT_TRUE(refused({{"voxel", 0.002}}, {"perception:", "unknown key \"voxel\"", "voxel_size"}));
   EXPECT_TRUE(refused({{"table", {{"threshold", 0.002}}}}, {"perception.table:", "unknown key \"threshold\"", "distance_threshold"}));
   EXPECT_TRUE(refused({{"cluster", {{"size", 3}}}}, {"perception.cluster:", "unknown key \"size\""}));
   EXPECT_TRUE(refused({{"surface", {{"k", 3}}}}, {"perception.surface:", "unknown key \"k\""}));
}

TEST(PerceptionConfig, WrongTypesAreRefusedNamingTheKey) {
   EXPECT_TRUE(refused(json::array(), {"perception", "expected a JSON object"}));
   EXPECT_TRUE(refused({{"table", 3}}, {"perception.table", "expected a JSON object"}));
   EXPECT_TRUE(refused({{"voxel_size", "2.5 mm"}}, {"perception.voxel_size", "expected a number"}));
   EXPECT_TRUE(refused({{"cluster", {{"min_size", 1.5}}}}, {"perception.cluster.min_size", "integer"}));
   EXPECT_TRUE(refused({{"cluster", {{"min_size", -1}}}}, {"perception.cluster.min_size", "integer"}));
   EXPECT_TRUE(refused({{"table", {{"max_iterations", 5000000000ull}}}}, {"perception.table.max_iterations", "integer"}));
   EXPECT_TRUE(refused({{"table", {{"refine", 1}}}}, {"perception.table.refine", "true or false"}));
   EXPECT_TRUE(refused({{"table", {{"axis", {0, 1}}}}}, {"perception.table.axis", "3 numbers"}));
   EXPECT_TRUE(refused({{"workspace_centre", {0, "a", 1}}}, {"perception.workspace_centre[1]", "expected a number"}));
   EXPECT_TRUE(refused({{"surface", {{"curvature_method", "jet"}}}}, {"perception.surface.curvature_method", "\"jet\"", "quadric, pcl"}));
   EXPECT_TRUE(refused({{"surface", {{"curvature_method", 1}}}}, {"perception.surface.curvature_method"}));
   EXPECT_TRUE(refused({{"seed", -3}}, {"perception.seed"}));
}

TEST(PerceptionConfig, ValuesOutOfRangeAreRefusedNamingTheKey) {
   EXPECT_TRUE(refused({{"voxel_size", 0.0}}, {"perception.voxel_size = 0", "[0.0001, 0.1]"}));
   EXPECT_TRUE(refused({{"box_padding", -0.1}}, {"perception.box_padding"}));
   EXPECT_TRUE(refused({{"table", {{"distance_threshold", -1}}}}, {"perception.table.distance_threshold = -1"}));
   EXPECT_TRUE(refused({{"table", {{"max_iterations", 0}}}}, {"perception.table.max_iterations = 0"}));
   EXPECT_TRUE(refused({{"table", {{"probability", 1.0}}}}, {"perception.table.probability = 1"}));
   EXPECT_TRUE(refused({{"table", {{"axis", {0, 0, 0}}}}}, {"perception.table.axis is zero"}));
   EXPECT_TRUE(refused({{"table", {{"angle_tolerance_deg", 90}}}}, {"perception.table.angle_tolerance_deg = 90"}));
   EXPECT_TRUE(refused({{"table", {{"min_inliers", 2}}}}, {"perception.table.min_inliers = 2"}));
   EXPECT_TRUE(refused({{"table", {{"height_min", 0.1}, {"height_max", 0.1}}}}, {"perception.table.height_min = 0.1", "height_max"}));
   EXPECT_TRUE(refused({{"cluster", {{"tolerance", 0.001}}}}, {"perception.cluster.tolerance = 0.001", "voxel_size"}));
   EXPECT_TRUE(refused({{"cluster", {{"min_size", 0}}}}, {"perception.cluster.min_size = 0"}));
   EXPECT_TRUE(refused({{"cluster", {{"min_size", 10}, {"max_size", 5}}}}, {"perception.cluster.max_size = 5", "min_size = 10"}));
   EXPECT_TRUE(refused({{"cluster", {{"max_centre_distance", 0}}}}, {"perception.cluster.max_centre_distance"}));
   EXPECT_TRUE(refused({{"surface", {{"normal_radius", 0.002}}}}, {"perception.surface.normal_radius = 0.002", "voxel_size"}));
   EXPECT_TRUE(refused({{"surface", {{"curvature_radius", 1}}}}, {"perception.surface.curvature_radius = 1"}));
   EXPECT_TRUE(refused({{"surface", {{"normal_neighbours", 2}}}}, {"perception.surface.normal_neighbours = 2"}));
   // The voxel size read from the same object is the one the radii are checked against.
   EXPECT_TRUE(refused({{"voxel_size", 0.02}}, {"perception.cluster.tolerance = 0.01", "voxel_size = 0.02"}));
}

TEST(PerceptionConfig, StructChecksUseInvalidArgument) {
   PerceptionConfig c;
   c.workspace_centre.x = std::numeric_limits<double>::infinity();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"cfg.workspace_centre"}, [&] { check_perception_config(c, "cfg"); }));
   c = {};
   c.surface.curvature_method = static_cast<CurvatureMethod>(7);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"perception.surface.curvature_method"},
                                  [&] { check_perception_config(c); }));
}

} // namespace
} // namespace gaze
