// Query densities and the configuration model against values computed by hand on tiny models.
#include "plugins/grasp-oneshot/configuration_model.h"
#include "plugins/grasp-oneshot/query_density.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gaze::oneshot {
namespace {

Eigen::Isometry3d pose(const Eigen::Vector3d &t, double angle_about_z) {
   Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
   p.linear() = Eigen::AngleAxisd(angle_about_z, Eigen::Vector3d::UnitZ()).toRotationMatrix();
   p.translation() = t;
   return p;
}

TEST(OneShotQueryDensity, KernelSumMatchesTheFormula) {
   DensityOptions o;
   o.position_bandwidth = 0.01;
   o.rotation_bandwidth = 0.5;
   std::vector<PoseSample> samples(2);
   samples[0].weight = 3.0;  // normalised to 0.75 and 0.25
   samples[1].position = Eigen::Vector3d(0.02, 0, 0);
   samples[1].orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
   samples[1].weight = 1.0;
   const QueryDensity q(samples, o);
   const Eigen::Isometry3d at = pose({0.005, 0, 0}, 0.1);
   const double kappa = 4.0 / (0.5 * 0.5);
   const double r0 = std::cos(0.05), r1 = std::cos(0.15);  // |⟨q, q_m⟩| = cos(θ/2)
   const double expected = 0.75 * std::exp(-0.005 * 0.005 / (2e-4) + kappa * (r0 - 1)) +
                           0.25 * std::exp(-0.015 * 0.015 / (2e-4) + kappa * (r1 - 1));
   EXPECT_NEAR(q.value(at), expected, 1e-12);
   // Beyond 3σ_t (the hash's reach) a sample no longer counts.
   EXPECT_EQ(q.value(pose({0.1, 0, 0}, 0)), 0.0);
}

TEST(OneShotQueryDensity, SamplesComposeTheFrameAndTheKernel) {
   ContactModel model;
   model.link = 3;
   ContactKernel k;
   k.position = Eigen::Vector3d(0, 0, 0.02);  // the link 2 cm out along the normal
   k.k1 = 30;
   k.weight = 1.0;
   model.kernels = {k};
   FeaturePoint p;
   p.position = Eigen::Vector3d(0.1, 0.2, 0.3);
   p.normal = Eigen::Vector3d::UnitX();
   p.frame = surface_pose(p.position, surface_frame(p.normal, Eigen::Vector3d::UnitZ()));
   p.k1 = 30;
   DensityOptions o;
   o.samples = 20;
   std::mt19937_64 rng(5);
   const QueryDensity q = QueryDensity::build(model, {p}, o, rng);
   ASSERT_EQ(q.samples().size(), 20u);
   for (const PoseSample &s : q.samples()) EXPECT_LT((s.position - Eigen::Vector3d(0.12, 0.2, 0.3)).norm(), 1e-12);
   // A point whose curvature matches no kernel gives no sample.
   FeaturePoint flat = p;
   flat.k1 = 3000;
   std::mt19937_64 rng2(5);
   EXPECT_TRUE(QueryDensity::build(model, {flat}, o, rng2).empty());
}

// Kernels learned on gravity-signed frames are taken unturned where gravity signs the query point's
// frame; elsewhere, and for unsigned models, the k1 direction's sign is a coin flip (0 or π).
TEST(OneShotQueryDensity, SamplesTurnByPiUnlessGravitySignsTheFrame) {
   ContactModel model;
   model.link = 3;
   ContactKernel k;
   k.position = Eigen::Vector3d(0.01, 0, 0.02);  // 1 cm along the frame's x, 2 cm out
   k.k1 = 30;
   k.weight = 1.0;
   model.kernels = {k};
   const auto point = [](const Eigen::Vector3d &normal, const Eigen::Vector3d &direction) {
      FeaturePoint p;
      p.position = Eigen::Vector3d(0.1, 0.2, 0.3);
      p.normal = normal;
      const SurfaceFrame f = surface_frame(normal, direction);
      p.frame = surface_pose(p.position, f);
      p.from_curvature = f.from_curvature;
      p.k1 = 30;
      return p;
   };
   const FeaturePoint side = point(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());  // a can's side
   const FeaturePoint lid = point(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());   // its top
   DensityOptions o;
   o.samples = 64;
   // The number of samples on each side of the point along its frame's x.
   const auto sides = [&](const FeaturePoint &p, bool signed_kernels) {
      std::mt19937_64 rng(11);
      const QueryDensity q = QueryDensity::build(model, {p}, o, rng, signed_kernels);
      const Eigen::Vector3d x = p.frame.linear().col(0);
      std::pair<int, int> count{0, 0};
      for (const PoseSample &s : q.samples()) ((s.position - p.position).dot(x) > 0 ? count.first : count.second)++;
      return count;
   };
   EXPECT_EQ(sides(side, true), std::make_pair(64, 0));
   const auto unsigned_side = sides(side, false), signed_lid = sides(lid, true);
   EXPECT_GT(unsigned_side.first, 16);
   EXPECT_GT(unsigned_side.second, 16);
   EXPECT_GT(signed_lid.first, 16);
   EXPECT_GT(signed_lid.second, 16);
}

TEST(OneShotConfigurationModel, PathInterpolationAndLikelihood) {
   const HandModel hand = HandModel::load(GAZE_TEST_HAND_FILE);
   GraspModel m;
   m.joint_count = static_cast<uint32_t>(hand.joint_count());
   ApproachWaypoint a, b;
   a.joints.assign(hand.joint_count(), 0.0);
   b.joints.assign(hand.joint_count(), 0.0);
   b.joints[1] = 0.6;
   b.wrist.translation() = Eigen::Vector3d::Zero();
   a.wrist.translation() = Eigen::Vector3d(-0.1, 0, 0);
   m.approach = {a, b};
   const ConfigurationModel c(m, hand, 0.1, 1.0, 1);  // one kernel, at γ = 1
   EXPECT_NEAR(c.joints_at(0.5)[1], 0.3, 1e-12);
   EXPECT_NEAR(c.joints_at(1.5)[1], 0.9, 1e-12);
   EXPECT_NEAR(c.wrist_at(0.25).translation().x(), -0.075, 1e-12);
   // One kernel: log C = −|q − q_1|² / 2σ².
   EXPECT_NEAR(c.log_likelihood(c.joints_at(0.5)), -(0.3 * 0.3) / (2 * 0.01), 1e-12);
}

} // namespace
} // namespace gaze::oneshot
