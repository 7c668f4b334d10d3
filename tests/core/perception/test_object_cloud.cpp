// ObjectCloud: Γ_t = Γ_{t−1} ⊎ segmented(γ) on ray-cast views of a can on a table with a distractor.
#include "core/perception/object_cloud.h"

#include "synthetic_scene.h"
#include "core/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>

namespace gaze {
namespace {

constexpr double kR = 0.033, kH = 0.122;

double radial(const ObjectPoint &p) { return std::hypot(p.position[0], p.position[1]); }

/// On the can's side, clear of both rims by 2 cm (where neighbourhoods are one-sided).
bool on_side(const ObjectPoint &p) {
   return std::fabs(radial(p) - kR) < 0.003 && p.position[2] > 0.02 && p.position[2] < kH - 0.02;
}

bool same_points(const ObjectCloud &a, const ObjectCloud &b) {
   if (a.size() != b.size()) return false;
   // Bit for bit, NaNs included (memcmp, not ==).
   return a.empty() || std::memcmp(a.points().data(), b.points().data(), a.size() * sizeof(ObjectPoint)) == 0;
}

double median(std::vector<double> v) {
   std::sort(v.begin(), v.end());
   return v.empty() ? std::numeric_limits<double>::quiet_NaN() : v[v.size() / 2];
}

/// The first view of every test: azimuth 0, 40° up, 0.45 m away.
const gaze_vec3_t kEye0 = test::eye_at(0.0, 40.0, 0.45);
const gaze_vec3_t kEye1 = test::eye_at(60.0, 40.0, 0.45);

class ObjectCloudScene : public ::testing::Test {
protected:
   static void SetUpTestSuite() {
      view0_ = new std::vector<float>(test::render(test::Scene{}, kEye0));
      view1_ = new std::vector<float>(test::render(test::Scene{}, kEye1));
   }
   static void TearDownTestSuite() {
      delete view0_;
      delete view1_;
   }
   static const std::vector<float> &view0() { return *view0_; }
   static const std::vector<float> &view1() { return *view1_; }

private:
   static std::vector<float> *view0_, *view1_;
};
std::vector<float> *ObjectCloudScene::view0_ = nullptr;
std::vector<float> *ObjectCloudScene::view1_ = nullptr;

TEST_F(ObjectCloudScene, RemovesTheTableAndKeepsTheCan) {
   ObjectCloud gamma;
   const SegmentationReport r = gamma.segment_and_merge(view0(), kEye0);
   SCOPED_TRACE(r.summary);
   EXPECT_EQ(r.outcome, SegmentationOutcome::merged);
   EXPECT_EQ(r.view, 0u);
   EXPECT_EQ(r.input_points, view0().size() / 3);
   EXPECT_EQ(r.non_finite_points, 0u);
   EXPECT_LT(r.view_points, r.input_points);  // thinned to one point per voxel

   ASSERT_TRUE(r.plane.found);
   EXPECT_GT(r.plane.inliers, 10000u);
   EXPECT_GE(r.plane.removed, r.plane.inliers);
   EXPECT_GT(r.plane.coefficients[2], 0.9999);  // normal up
   EXPECT_NEAR(r.plane.coefficients[3], 0.0, 0.001);
   EXPECT_NEAR(r.plane.height, 0.0, 0.001);
   EXPECT_TRUE(gamma.last_table_plane().found);

   EXPECT_GE(r.clusters, 2u);  // the can and the ball at least
   ASSERT_TRUE(r.cluster_found);
   EXPECT_LT(std::hypot(r.cluster_centroid.x, r.cluster_centroid.y), 0.04);
   EXPECT_EQ(r.added_points, r.cluster_size);
   EXPECT_EQ(r.duplicate_points, 0u);
   EXPECT_EQ(r.object_points, gamma.size());
   EXPECT_GT(gamma.size(), 500u);

   // Γ is the can: nothing of the ball, nothing of the table.
   for (const ObjectPoint &p : gamma.points()) {
      ASSERT_LT(radial(p), kR + 0.004) << p.position[0] << " " << p.position[1] << " " << p.position[2];
      ASSERT_GT(p.position[2], 0.004f);
      ASSERT_LT(p.position[2], kH + 0.004);
      ASSERT_EQ(p.view, 0u);
   }
   EXPECT_EQ(gamma.view_count(), 1u);
   EXPECT_EQ(gamma.sensor_origin(0).x, kEye0.x);

   const nlohmann::json j = segmentation_report_to_json(r);
   EXPECT_EQ(j.at("outcome"), "merged");
   EXPECT_EQ(j.at("plane").at("found"), true);
   EXPECT_EQ(j.at("added_points"), r.added_points);
}

TEST_F(ObjectCloudScene, NormalsPointOutOfTheCanTowardTheSensor) {
   ObjectCloud gamma;
   gamma.segment_and_merge(view0(), kEye0);
   size_t side = 0, good = 0;
   for (size_t i = 0; i < gamma.size(); ++i) {
      const ObjectPoint &p = gamma[i];
      if (!std::isfinite(p.normal[0])) continue;
      const gaze_vec3_t &o = gamma.sensor_origin(i);
      const double to_sensor = p.normal[0] * (o.x - p.position[0]) + p.normal[1] * (o.y - p.position[1]) +
                               p.normal[2] * (o.z - p.position[2]);
      ASSERT_GE(to_sensor, 0.0) << "point " << i << " faces away from its sensor";
      EXPECT_NEAR(std::sqrt(p.normal[0] * p.normal[0] + p.normal[1] * p.normal[1] + p.normal[2] * p.normal[2]), 1.0, 1e-5);
      if (!on_side(p)) continue;
      ++side;
      const double r = radial(p);
      const double c = (p.normal[0] * p.position[0] + p.normal[1] * p.position[1]) / r;  // cos angle to the outward radial
      good += c > std::cos(15.0 * M_PI / 180.0);
   }
   EXPECT_GT(side, 300u);
   EXPECT_GT(static_cast<double>(good), 0.95 * side) << good << " of " << side << " side normals within 15° of radial";
   EXPECT_EQ(gamma.points_with_normal(), gamma.size());
}

TEST_F(ObjectCloudScene, CylinderSideCurvatureIsOneOverTheRadius) {
   ObjectCloud gamma;
   gamma.segment_and_merge(view0(), kEye0);
   std::vector<double> k1, k2;
   size_t horizontal = 0;
   for (const ObjectPoint &p : gamma.points()) {
      if (!on_side(p) || !std::isfinite(p.curvature[0])) continue;
      ASSERT_GE(p.curvature[0], p.curvature[1]);
      k1.push_back(p.curvature[0]);
      k2.push_back(p.curvature[1]);
      horizontal += std::fabs(p.curvature[4]) < 0.3;  // the k1 direction goes round the can, not up it
   }
   ASSERT_GT(k1.size(), 300u);
   EXPECT_NEAR(median(k1), 1.0 / kR, 0.15 / kR);
   EXPECT_NEAR(median(k2), 0.0, 3.0);
   EXPECT_GT(static_cast<double>(horizontal), 0.9 * k1.size());
}

TEST_F(ObjectCloudScene, PclCurvatureMethodGivesPclsDimensionlessValues) {
   PerceptionConfig config;
   config.surface.curvature_method = CurvatureMethod::pcl;
   ObjectCloud gamma(config);
   gamma.segment_and_merge(view0(), kEye0);
   std::vector<double> k1;
   for (const ObjectPoint &p : gamma.points()) {
      if (!on_side(p) || !std::isfinite(p.curvature[0])) continue;
      ASSERT_GE(p.curvature[0], p.curvature[1]);
      ASSERT_GE(p.curvature[1], 0.0f);
      k1.push_back(p.curvature[0]);
   }
   ASSERT_GT(k1.size(), 300u);
   // Variance of projected normals: about r²/(4R²) for a uniform disc of neighbours on a cylinder.
   const double r = config.surface.curvature_radius;
   EXPECT_NEAR(median(k1), r * r / (4 * kR * kR), 0.5 * r * r / (4 * kR * kR));
}

TEST_F(ObjectCloudScene, SecondViewMergesWithoutDoubling) {
   ObjectCloud gamma;
   const SegmentationReport first = gamma.segment_and_merge(view0(), kEye0);
   const size_t after_first = gamma.size();

   // The same view again: every cluster point is in a voxel Γ holds.
   const SegmentationReport again = gamma.segment_and_merge(view0(), kEye0);
   EXPECT_EQ(again.outcome, SegmentationOutcome::no_new_points) << again.summary;
   EXPECT_EQ(again.added_points, 0u);
   EXPECT_EQ(again.duplicate_points, first.cluster_size);
   EXPECT_EQ(gamma.size(), after_first);
   EXPECT_EQ(again.view, 1u);

   // A view 60° round: overlapping surface is not added twice.
   const SegmentationReport second = gamma.segment_and_merge(view1(), kEye1);
   SCOPED_TRACE(second.summary);
   EXPECT_EQ(second.outcome, SegmentationOutcome::merged);
   EXPECT_GT(second.added_points, 100u);
   EXPECT_GT(second.duplicate_points, 100u);
   EXPECT_EQ(second.added_points + second.duplicate_points, second.cluster_size);
   EXPECT_EQ(gamma.size(), after_first + second.added_points);
   EXPECT_LT(gamma.size(), first.cluster_size + second.cluster_size);
   EXPECT_EQ(gamma.view_count(), 3u);

   // No two points of Γ share a voxel.
   const double v = gamma.config().voxel_size;
   std::vector<std::array<int64_t, 3>> voxels;
   for (const ObjectPoint &p : gamma.points())
      voxels.push_back({static_cast<int64_t>(std::floor(p.position[0] / v)), static_cast<int64_t>(std::floor(p.position[1] / v)),
                        static_cast<int64_t>(std::floor(p.position[2] / v))});
   std::sort(voxels.begin(), voxels.end());
   EXPECT_EQ(std::adjacent_find(voxels.begin(), voxels.end()), voxels.end());

   // Points keep their view's origin, and their normals face it.
   size_t from_second = 0;
   for (size_t i = 0; i < gamma.size(); ++i) {
      const ObjectPoint &p = gamma[i];
      ASSERT_TRUE(p.view == 0 || p.view == 2) << p.view;
      const gaze_vec3_t &o = gamma.sensor_origin(i);
      EXPECT_EQ(o.x, p.view == 0 ? kEye0.x : kEye1.x);
      from_second += p.view == 2;
      if (std::isfinite(p.normal[0])) {
         ASSERT_GE(p.normal[0] * (o.x - p.position[0]) + p.normal[1] * (o.y - p.position[1]) +
                       p.normal[2] * (o.z - p.position[2]),
                   0.0);
      }
   }
   EXPECT_EQ(from_second, second.added_points);
}

TEST_F(ObjectCloudScene, NonFinitePointsAreDroppedAndCounted) {
   std::vector<float> dirty = view0();
   const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
   size_t added = 0;
   for (size_t i = 0; i < 500; ++i) {
      const float bad[3][3] = {{nan, nan, nan}, {0.0f, inf, 0.1f}, {0.01f, 0.0f, -inf}};
      dirty.insert(dirty.begin() + static_cast<std::ptrdiff_t>(3 * (i * 37 % (dirty.size() / 3))), bad[i % 3], bad[i % 3] + 3);
      ++added;
   }
   const float far[3] = {1.0e6f, 0.0f, 0.0f};
   dirty.insert(dirty.end(), far, far + 3);

   ObjectCloud clean, noisy;
   clean.segment_and_merge(view0(), kEye0);
   const SegmentationReport r = noisy.segment_and_merge(dirty, kEye0);
   EXPECT_EQ(r.non_finite_points, added);
   EXPECT_EQ(r.out_of_range_points, 1u);
   EXPECT_EQ(r.input_points, view0().size() / 3 + added + 1);
   EXPECT_NE(r.summary.find("500 non-finite dropped"), std::string::npos) << r.summary;
   // The same finite points give the same Γ.
   EXPECT_TRUE(same_points(clean, noisy));
}

TEST_F(ObjectCloudScene, DeterministicBitForBitAndIndependentOfPointOrder) {
   ObjectCloud a, b;
   for (ObjectCloud *g : {&a, &b}) {
      g->segment_and_merge(view0(), kEye0);
      g->segment_and_merge(view1(), kEye1);
   }
   EXPECT_TRUE(same_points(a, b));

   // The points of each view shuffled: thinning picks each voxel's point by position, so Γ is the same.
   std::vector<float> shuffled0 = view0(), shuffled1 = view1();
   for (std::vector<float> *v : {&shuffled0, &shuffled1}) {
      std::vector<size_t> order(v->size() / 3);
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), std::mt19937(11));
      std::vector<float> out;
      for (const size_t i : order) out.insert(out.end(), v->begin() + 3 * i, v->begin() + 3 * i + 3);
      *v = out;
   }
   ObjectCloud c;
   c.segment_and_merge(shuffled0, kEye0);
   c.segment_and_merge(shuffled1, kEye1);
   EXPECT_TRUE(same_points(a, c));

   // Another seed: RANSAC draws other samples and still finds the table.
   PerceptionConfig other;
   other.seed = 12345;
   ObjectCloud d(other);
   const SegmentationReport r = d.segment_and_merge(view0(), kEye0);
   EXPECT_TRUE(r.plane.found);
   ObjectCloud e;
   EXPECT_NE(r.ransac_seed, e.segment_and_merge({}, kEye0).ransac_seed);
}

TEST_F(ObjectCloudScene, BoundingBoxIsPaddedAndTheCloudIsLentAsGazeCloud) {
   ObjectCloud gamma;
   EXPECT_TRUE(gamma.bounding_box().empty);
   EXPECT_EQ(gamma.as_cloud().count, 0u);
   EXPECT_EQ(gamma.as_cloud().positions, nullptr);
   gamma.segment_and_merge(view0(), kEye0);
   const ObjectBox tight = gamma.tight_bounding_box(), box = gamma.bounding_box();
   ASSERT_FALSE(tight.empty);
   const double pad = gamma.config().box_padding;
   EXPECT_DOUBLE_EQ(box.min.x, tight.min.x - pad);
   EXPECT_DOUBLE_EQ(box.max.z, tight.max.z + pad);
   // From 40° up the whole top disc and the +x half of the side are seen.
   EXPECT_NEAR(tight.min.x, -kR, 0.004);
   EXPECT_NEAR(tight.max.x, kR, 0.004);
   EXPECT_NEAR(tight.min.y, -kR, 0.004);
   EXPECT_NEAR(tight.max.z, kH, 0.004);
   for (const ObjectPoint &p : gamma.points()) {
      ASSERT_GE(p.position[0], tight.min.x);
      ASSERT_LE(p.position[1], tight.max.y);
   }

   const gaze_cloud_t cloud = gamma.as_cloud();
   EXPECT_EQ(cloud.count, gamma.size());
   EXPECT_EQ(cloud.stride, sizeof(ObjectPoint));
   const size_t i = gamma.size() / 2;
   const auto at = [&](const float *base, size_t k) {
      return reinterpret_cast<const float *>(reinterpret_cast<const char *>(base) + i * cloud.stride)[k];
   };
   EXPECT_EQ(at(cloud.positions, 2), gamma[i].position[2]);
   EXPECT_EQ(at(cloud.normals, 1), gamma[i].normal[1]);
   EXPECT_EQ(at(cloud.curvatures, 4), gamma[i].curvature[4]);
   EXPECT_EQ(cloud.sensor_origin.y, kEye0.y);

   gamma.clear();
   EXPECT_TRUE(gamma.empty());
   EXPECT_EQ(gamma.view_count(), 0u);
   EXPECT_FALSE(gamma.last_table_plane().found);
}

// ---- degenerate views: reported results, never errors ------------------------------------------

TEST(ObjectCloudDegenerate, EmptyAndAllNaNViewsAreEmptyViews) {
   ObjectCloud gamma;
   const SegmentationReport empty = gamma.segment_and_merge({}, {0, 0, 1});
   EXPECT_EQ(empty.outcome, SegmentationOutcome::empty_view);
   EXPECT_EQ(empty.input_points, 0u);
   EXPECT_FALSE(empty.summary.empty());
   const float nan = std::numeric_limits<float>::quiet_NaN();
   const SegmentationReport all_nan = gamma.segment_and_merge(std::vector<float>(300, nan), {0, 0, 1});
   EXPECT_EQ(all_nan.outcome, SegmentationOutcome::empty_view);
   EXPECT_EQ(all_nan.non_finite_points, 100u);
   EXPECT_EQ(all_nan.view, 1u);
   EXPECT_TRUE(gamma.empty());
   EXPECT_EQ(gamma.view_count(), 2u);
   EXPECT_EQ(segmentation_outcome_name(all_nan.outcome), std::string("empty_view"));
}

TEST(ObjectCloudDegenerate, TinyViewsGiveNoCluster) {
   for (const std::vector<float> &xyz : {std::vector<float>{0.0f, 0.0f, 0.05f}, std::vector<float>{0.0f, 0.0f, 0.05f, 0.0f, 0.001f, 0.05f},
                                         std::vector<float>{0.0f, 0.0f, 0.05f, 0.0f, 0.02f, 0.05f, 0.02f, 0.0f, 0.05f}}) {
      ObjectCloud gamma;
      const SegmentationReport r = gamma.segment_and_merge(xyz, {0.3, 0, 0.3});
      EXPECT_EQ(r.outcome, SegmentationOutcome::no_cluster) << r.summary;
      EXPECT_FALSE(r.plane.attempted);
      EXPECT_EQ(r.clusters_too_small, r.clusters);
      EXPECT_TRUE(gamma.empty());
   }
   // With min_size 1 a single point is an object: Γ has one point, with no normal and no curvature.
   PerceptionConfig config;
   config.cluster.min_size = 1;
   ObjectCloud gamma(config);
   const SegmentationReport r = gamma.segment_and_merge({0.0f, 0.0f, 0.05f, 0.0f, 0.001f, 0.05f}, {0.3, 0, 0.3});
   EXPECT_EQ(r.outcome, SegmentationOutcome::merged) << r.summary;
   EXPECT_EQ(gamma.size(), 1u);  // both points in one voxel
   EXPECT_EQ(r.points_without_normal, 1u);
   EXPECT_EQ(gamma.points_with_curvature(), 0u);
   EXPECT_TRUE(std::isnan(gamma[0].normal[0]));
}

TEST(ObjectCloudDegenerate, DegenerateGeometryIsNoPlaneNotAnError) {
   // 2000 points on one vertical line, and 2000 copies of one point: RANSAC finds no valid sample.
   std::vector<float> line, same;
   for (int i = 0; i < 2000; ++i) {
      const float l[3] = {0.0f, 0.0f, 0.05f + 0.00005f * i}, s[3] = {0.01f, 0.0f, 0.05f};
      line.insert(line.end(), l, l + 3);
      same.insert(same.end(), s, s + 3);
   }
   // Three points 3 mm apart: the only triple is below PCL's degenerate-sample area.
   const std::vector<float> close = {0.0f, 0.0f, 0.05f, 0.003f, 0.0f, 0.05f, 0.0f, 0.003f, 0.05f};
   PerceptionConfig config;
   config.table.min_inliers = 3;
   config.cluster.min_size = 1;
   ObjectCloud gamma(config);
   ::testing::internal::CaptureStderr();
   const SegmentationReport r = gamma.segment_and_merge(line, {0.5, 0, 0.5});
   const SegmentationReport s = gamma.segment_and_merge(same, {0.5, 0, 0.5});
   const SegmentationReport t = gamma.segment_and_merge(close, {0.5, 0, 0.5});
   EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");  // PCL said nothing
   EXPECT_TRUE(r.plane.attempted);
   EXPECT_FALSE(r.plane.found);
   EXPECT_EQ(r.outcome, SegmentationOutcome::merged) << r.summary;
   EXPECT_GT(r.points_without_curvature, 0u);  // a line has no surface
   EXPECT_FALSE(s.plane.found);
   EXPECT_EQ(s.view_points, 1u);
   EXPECT_TRUE(t.plane.attempted);
   EXPECT_FALSE(t.plane.found);
   EXPECT_EQ(t.plane.ransac_inliers, 0u);
}

TEST(ObjectCloudDegenerate, NoTableInViewIsNoPlaneAndTheCanIsStillKept) {
   test::Scene scene;
   scene.table = false;
   scene.ball = false;
   const gaze_vec3_t eye = test::eye_at(0.0, 40.0, 0.45);
   ObjectCloud gamma;
   const SegmentationReport r = gamma.segment_and_merge(test::render(scene, eye), eye);
   SCOPED_TRACE(r.summary);
   EXPECT_TRUE(r.plane.attempted);
   EXPECT_FALSE(r.plane.found);  // the can's flat top is horizontal but far above the table height
   EXPECT_EQ(r.plane.ransac_inliers, 0u);
   EXPECT_EQ(r.outcome, SegmentationOutcome::merged);
   EXPECT_EQ(r.clusters, 1u);
   EXPECT_EQ(r.added_points, r.view_points);
   EXPECT_FALSE(gamma.last_table_plane().found);
}

TEST(ObjectCloudDegenerate, TableOnlyLeavesNothing) {
   test::Scene scene;
   scene.can = false;
   scene.ball = false;
   const gaze_vec3_t eye = test::eye_at(0.0, 40.0, 0.45);
   ObjectCloud gamma;
   const SegmentationReport r = gamma.segment_and_merge(test::render(scene, eye), eye);
   EXPECT_TRUE(r.plane.found) << r.summary;
   EXPECT_EQ(r.outcome, SegmentationOutcome::nothing_left) << r.summary;
   EXPECT_EQ(r.plane.removed, r.view_points);
   EXPECT_TRUE(gamma.empty());
}

TEST(ObjectCloudDegenerate, OnlyAFarDistractorIsNoCluster) {
   test::Scene scene;
   scene.can = false;
   scene.ball_centre = {0.25, -0.25, 0.02};
   const gaze_vec3_t eye = test::eye_at(-45.0, 45.0, 0.5, {0.25, -0.25, 0.0});
   ObjectCloud gamma;
   const SegmentationReport r = gamma.segment_and_merge(test::render(scene, eye, {0.25, -0.25, 0.0}), eye);
   SCOPED_TRACE(r.summary);
   EXPECT_TRUE(r.plane.found);
   EXPECT_EQ(r.outcome, SegmentationOutcome::no_cluster);
   EXPECT_GE(r.clusters_too_far, 1u);
   EXPECT_FALSE(r.cluster_found);
   EXPECT_TRUE(gamma.empty());
}

TEST(ObjectCloudDegenerate, TableRemovalCanBeDisabled) {
   PerceptionConfig config;
   config.table.enabled = false;
   test::Scene scene;
   scene.table = false;
   ObjectCloud gamma(config);
   const gaze_vec3_t eye = test::eye_at(0.0, 40.0, 0.45);
   const SegmentationReport r = gamma.segment_and_merge(test::render(scene, eye), eye);
   EXPECT_FALSE(r.plane.attempted);
   EXPECT_EQ(r.plane.removed, 0u);
   EXPECT_EQ(r.clusters, 2u);  // can and ball
   EXPECT_EQ(r.outcome, SegmentationOutcome::merged);
   EXPECT_LT(std::hypot(r.cluster_centroid.x, r.cluster_centroid.y), 0.04);
   EXPECT_NE(r.summary.find("table removal disabled"), std::string::npos) << r.summary;
}

TEST(ObjectCloudArguments, BadArgumentsAreErrors) {
   ObjectCloud gamma;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"multiple of 3"},
                                  [&] { gamma.segment_and_merge({0.0f, 1.0f}, {0, 0, 0}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"sensor_origin"}, [&] {
      gamma.segment_and_merge({0.0f, 0.0f, 0.0f}, {std::numeric_limits<double>::quiet_NaN(), 0, 0});
   }));
   EXPECT_EQ(gamma.view_count(), 0u);  // a refused view is not a view
   PerceptionConfig bad;
   bad.voxel_size = 0.0;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"perception.voxel_size"}, [&] { ObjectCloud g(bad); }));
}

} // namespace
} // namespace gaze
