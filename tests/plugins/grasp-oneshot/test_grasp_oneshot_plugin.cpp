// gaze.grasp.oneshot as its real .so through the host, on a two-view cloud of a cylinder that is not
// the training one: grasps the host accepts, contacts consistent with the hand's kinematics, the
// same grasps for the same seed, bad configs refused.
#include "core/common/error.h"
#include "core/plugin/grasp_call.h"
#include "core/plugin/plugin_host.h"
#include "core/grasp/link_shapes.h"
#include "tests/plugins/grasp-oneshot/oneshot_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

namespace gaze {
namespace {

struct PackedCloud {
   std::vector<float> positions, normals, curvatures;
   gaze_cloud_t view() const {
      gaze_cloud_t c{};
      c.count = positions.size() / 3;
      c.stride = 0;
      c.positions = positions.data();
      c.normals = normals.data();
      c.curvatures = curvatures.data();
      return c;
   }
};

PackedCloud packed(const std::vector<oneshot::FeaturePoint> &cloud) {
   PackedCloud out;
   for (const oneshot::FeaturePoint &p : cloud) {
      for (int a = 0; a < 3; ++a) {
         out.positions.push_back(static_cast<float>(p.position[a]));
         out.normals.push_back(static_cast<float>(p.normal[a]));
      }
      out.curvatures.push_back(static_cast<float>(p.k1));
      out.curvatures.push_back(static_cast<float>(p.k2));
      for (int a = 0; a < 3; ++a) out.curvatures.push_back(static_cast<float>(p.frame.linear()(a, 0)));
   }
   return out;
}

class OneShotPlugin : public ::testing::Test {
protected:
   void SetUp() override { host_.load(GAZE_TEST_ONESHOT_PLUGIN); }
   std::vector<OwnedGrasp> plan(const ComponentInstance &s, uint64_t seed) {
      const PackedCloud cloud = packed(oneshot::test::two_view_cylinder());
      const gaze_cloud_t view = cloud.view();
      gaze_grasp_query_t q{};
      q.cloud = &view;
      q.seed = seed;
      q.max_grasps = 40;
      return plan_grasps(s, q);
   }
   /// The same small search planned on `seed` without and with the config keys `extra`.
   std::pair<std::vector<OwnedGrasp>, std::vector<OwnedGrasp>> without_and_with(const char *extra, uint64_t seed) {
      const std::string base = R"({"profile": "fast", "seeds": 60, "selected": 30, "time_limit": 1000)";
      const auto plain = host_.create("gaze.grasp.oneshot", (base + "}").c_str());
      const auto changed = host_.create("gaze.grasp.oneshot", (base + ", " + extra + "}").c_str());
      return {plan(*plain, seed), plan(*changed, seed)};
   }
   /// Whether two grasps start their reach at the same wrist pose, bit for bit (the same grasp).
   static bool same_grasp(const OwnedGrasp &x, const OwnedGrasp &y) {
      return std::memcmp(&x.view().trajectory.waypoints[0].wrist, &y.view().trajectory.waypoints[0].wrist, sizeof(gaze_pose_t)) == 0;
   }
   PluginHost host_;
   HandModel hand_ = HandModel::load(GAZE_TEST_HAND_FILE);
};

TEST_F(OneShotPlugin, PlansGraspsTheHostAcceptsWithFkConsistentContacts) {
   const auto s = host_.create("gaze.grasp.oneshot", R"({"profile": "fast"})");
   const std::vector<OwnedGrasp> grasps = plan(*s, 3);
   ASSERT_GT(grasps.size(), 10u);
   const LinkShapes shapes(hand_);
   for (const OwnedGrasp &owned : grasps) {
      const gaze_grasp_t g = owned.view();
      ASSERT_GE(g.trajectory.waypoint_count, 10u);
      ASSERT_GT(g.contact_count, 0u);
      EXPECT_EQ(g.trajectory.squeeze_joint_count, hand_.joint_count());
      const gaze_waypoint_t &last = g.trajectory.waypoints[g.trajectory.waypoint_count - 1];
      const std::vector<double> joints(last.joints, last.joints + last.joint_count);
      // The squeeze presses past the grasp (the models' closure past touch), within the limits.
      for (size_t j = 0; j < hand_.joint_count(); ++j) {
         const double squeeze = g.trajectory.squeeze_joints[j];
         EXPECT_GE(squeeze, joints[j] - 1e-12) << hand_.joint_name(j);
         EXPECT_GE(squeeze, hand_.lower(j)) << hand_.joint_name(j);
         EXPECT_LE(squeeze, hand_.upper(j)) << hand_.joint_name(j);
      }
      const std::vector<Eigen::Isometry3d> poses = hand_.forward_kinematics(last.wrist, joints);
      std::vector<uint32_t> links;
      for (uint32_t i = 0; i < g.contact_count; ++i) {
         const gaze_contact_t &c = g.contacts[i];
         const Eigen::Vector3d p(c.position.x, c.position.y, c.position.z);
         EXPECT_LE(LinkShapes::distance(shapes.posed(static_cast<int>(c.link), poses[c.link]), p), 0.01 + 1e-9);
         if (links.empty() || links.back() != c.link) links.push_back(c.link);
      }
      ASSERT_EQ(g.link_normal_count, links.size());
      EXPECT_TRUE(std::isfinite(g.clearance));
   }
   EXPECT_TRUE(std::isfinite(grasps.front().view().quality));
   // F_τ points from each link's core toward its contacts: at a real contact that opposes their
   // outward normals (SPEC.md Eq. 4), f·n < 0; a link sunk past the surface would point along them.
   // The models are learned at touch and collisions are weighed, so the best grasps' links do not
   // sink: nearly every link of the best ten opposes the mean normal of its contacts, and nearly
   // every single contact its link's F_τ (the few others touch Γ sideways, f·n ≈ 0).
   size_t contacts = 0, opposing_contacts = 0, links_seen = 0, links_opposing = 0;
   for (size_t r = 0; r < std::min<size_t>(grasps.size(), 10); ++r) {
      const gaze_grasp_t g = grasps[r].view();
      size_t link = 0;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (uint32_t i = 0; i < g.contact_count; ++i) {
         const gaze_vec3_t &f = g.link_normals[link], &n = g.contacts[i].normal;
         const Eigen::Vector3d fv(f.x, f.y, f.z), nv(n.x, n.y, n.z);
         ++contacts;
         opposing_contacts += fv.dot(nv) < 0;
         mean += g.contacts[i].weight * nv;
         if (i + 1 == g.contact_count || g.contacts[i + 1].link != g.contacts[i].link) {
            ++links_seen;
            links_opposing += fv.dot(mean) < 0;
            mean.setZero();
            ++link;
         }
      }
   }
   RecordProperty("contacts_opposing_their_link_normal", std::to_string(opposing_contacts) + " of " + std::to_string(contacts));
   RecordProperty("links_opposing_their_contact_normals", std::to_string(links_opposing) + " of " + std::to_string(links_seen));
   std::printf("F_tau opposes n: %zu of %zu contacts, %zu of %zu links\n", opposing_contacts, contacts, links_opposing, links_seen);
   EXPECT_GE(opposing_contacts * 10, contacts * 9);
   EXPECT_GE(links_opposing * 10, links_seen * 9);
}

TEST_F(OneShotPlugin, SameSeedSameGrasps) {
   // A time limit far beyond the work: a run the limit cuts depends on the machine's speed.
   const auto s = host_.create("gaze.grasp.oneshot", R"({"profile": "fast", "seeds": 60, "selected": 30, "time_limit": 1000})");
   const std::vector<OwnedGrasp> a = plan(*s, 11), b = plan(*s, 11);
   ASSERT_EQ(a.size(), b.size());
   ASSERT_FALSE(a.empty());
   for (size_t i = 0; i < a.size(); ++i) {
      const gaze_grasp_t ga = a[i].view(), gb = b[i].view();
      EXPECT_EQ(ga.log_likelihood, gb.log_likelihood);
      EXPECT_EQ(ga.contact_count, gb.contact_count);
      EXPECT_EQ(ga.trajectory.waypoints[0].wrist.position.x, gb.trajectory.waypoints[0].wrist.position.x);
   }
}

TEST_F(OneShotPlugin, TheThreadCountChangesNoGrasp) {
   // Each seed anneals on its own stream: one thread and three give the same grasps, bit for bit.
   const char *base = R"("profile": "fast", "seeds": 60, "selected": 30, "polish_count": 4, "time_limit": 1000)";
   const auto one = host_.create("gaze.grasp.oneshot", (std::string("{") + base + R"(, "threads": 1})").c_str());
   const auto three = host_.create("gaze.grasp.oneshot", (std::string("{") + base + R"(, "threads": 3})").c_str());
   const std::vector<OwnedGrasp> a = plan(*one, 5), b = plan(*three, 5);
   ASSERT_EQ(a.size(), b.size());
   ASSERT_FALSE(a.empty());
   for (size_t i = 0; i < a.size(); ++i) {
      const gaze_grasp_t ga = a[i].view(), gb = b[i].view();
      EXPECT_EQ(ga.log_likelihood, gb.log_likelihood) << "grasp " << i;
      ASSERT_EQ(ga.trajectory.waypoint_count, gb.trajectory.waypoint_count);
      for (uint32_t w = 0; w < ga.trajectory.waypoint_count; ++w)
         EXPECT_EQ(0, std::memcmp(&ga.trajectory.waypoints[w].wrist, &gb.trajectory.waypoints[w].wrist, sizeof(gaze_pose_t)))
             << "grasp " << i << " waypoint " << w;
   }
   EXPECT_THROW(host_.create("gaze.grasp.oneshot", R"({"threads": 1000})"), Error);
}

TEST_F(OneShotPlugin, QualityWeightAddsWLogEpsilonToTheScoreAndReranks) {
   // The same search with and without ε as an expert: the same grasps, each scored
   // log_likelihood + w ln(ε + 10⁻³) (ε 0 where it was not computed), best first by that.
   const auto [a, b] = without_and_with(R"("quality_weight": 2)", 9);
   ASSERT_EQ(a.size(), b.size());
   ASSERT_FALSE(a.empty());
   size_t matched = 0;
   for (const OwnedGrasp &owned : b) {
      const gaze_grasp_t gb = owned.view();
      for (const OwnedGrasp &other : a) {
         if (!same_grasp(owned, other)) continue;
         const gaze_grasp_t ga = other.view();
         const double epsilon = std::isfinite(ga.quality) ? ga.quality : 0.0;
         EXPECT_NEAR(gb.log_likelihood, ga.log_likelihood + 2 * std::log(epsilon + 1e-3), 1e-9);
         ++matched;
      }
   }
   EXPECT_EQ(matched, b.size());
   for (size_t i = 1; i < b.size(); ++i) EXPECT_GE(b[i - 1].view().log_likelihood, b[i].view().log_likelihood);
   EXPECT_THROW(host_.create("gaze.grasp.oneshot", R"({"quality_weight": -1})"), Error);
}

TEST_F(OneShotPlugin, TheLiftCheckMovesTheFirstGraspThatLiftsItsStandInToTheFront) {
   // The same search with and without the check: the same grasps; the first of the best 4 that
   // lifts Γ's stand-in in MuJoCo gains the weight and comes first, the others keep their order.
   // On seed 12, with the stand-in built from Γ's points as seen (no settling, no inset), the best
   // three do not lift it and the fourth does.
   const auto [a, b] = without_and_with(R"("lift_check": 4, "lift_check_smoothing": 0, "lift_check_inset": 0)", 12);
   ASSERT_EQ(a.size(), b.size());
   ASSERT_GE(a.size(), 4u);
   size_t lifted = a.size();
   for (size_t i = 0; i < 4; ++i)
      if (same_grasp(b[0], a[i])) lifted = i;
   ASSERT_EQ(lifted, 3u) << "the first grasp is the fourth best";
   EXPECT_NEAR(b[0].view().log_likelihood, a[lifted].view().log_likelihood + 100.0, 1e-9);
   for (size_t i = 0, j = 1; i < a.size(); ++i) {
      if (i == lifted) continue;
      ASSERT_TRUE(same_grasp(a[i], b[j])) << i;
      EXPECT_EQ(a[i].view().log_likelihood, b[j].view().log_likelihood);
      ++j;
   }
   EXPECT_THROW(host_.create("gaze.grasp.oneshot", R"({"lift_check_mass": 0})"), Error);
   EXPECT_THROW(host_.create("gaze.grasp.oneshot", R"({"lift_check": -1})"), Error);
   EXPECT_THROW(host_.create("gaze.grasp.oneshot", R"({"lift_check_smoothing": -0.001})"), Error);
   EXPECT_THROW(host_.create("gaze.grasp.oneshot", R"({"lift_check_inset": "half a cell"})"), Error);
}

TEST_F(OneShotPlugin, AnEmptyCloudIsNoGraspAndBadConfigsAreRefused) {
   const auto s = host_.create("gaze.grasp.oneshot", "{}");
   gaze_cloud_t empty{};
   gaze_grasp_query_t q{};
   q.cloud = &empty;
   EXPECT_TRUE(plan_grasps(*s, q).empty());
   EXPECT_THROW(host_.create("gaze.grasp.oneshot", R"({"profile": "slow"})"), Error);
   EXPECT_THROW(host_.create("gaze.grasp.oneshot", R"({"models": ["/nonexistent.json"]})"), Error);
   EXPECT_THROW(host_.create("gaze.grasp.oneshot", R"({"gamma_min": 1.2, "gamma_max": 1.0})"), Error);
}

} // namespace
} // namespace gaze
