// Signed clearance between the hand's primitives and a cloud (core/grasp/hand_clearance.h): points at
// hand-computed distances from each shape, agreement with the membership rule of the swept volume,
// the pruned search against the plain double loop, and bad input.
#include "core/grasp/hand_clearance.h"

#include "core/hand/hand_model.h"
#include "core/hand/posed_primitive.h"
#include "tests/core/test_support.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using gaze::hand_clearance;
using gaze::test::throws_error;

gaze_primitive_t primitive(gaze_primitive_shape_t shape, const Eigen::Vector3d &centre, const Eigen::Quaterniond &rotation,
                           double s0, double s1 = 0, double s2 = 0) {
   gaze_primitive_t p{};
   p.shape = shape;
   p.pose.position = {centre.x(), centre.y(), centre.z()};
   p.pose.orientation = {rotation.x(), rotation.y(), rotation.z(), rotation.w()};
   p.size[0] = s0;
   p.size[1] = s1;
   p.size[2] = s2;
   return p;
}

double distance_to(const gaze_primitive_t &p, const Eigen::Vector3d &x) {
   return gaze::signed_distance(gaze::posed_primitive(p, "p"), x);
}

const Eigen::Quaterniond kIdentity = Eigen::Quaterniond::Identity();

TEST(SignedDistance, Sphere) {
   const auto s = primitive(GAZE_PRIMITIVE_SPHERE, {1, 2, 3}, kIdentity, 0.1);
   EXPECT_NEAR(distance_to(s, {1.3, 2, 3}), 0.2, 1e-15);
   EXPECT_NEAR(distance_to(s, {1, 2, 3}), -0.1, 1e-15);
   EXPECT_NEAR(distance_to(s, {1, 2.05, 3}), -0.05, 1e-15);
   EXPECT_NEAR(distance_to(s, {1 + 0.3, 2 + 0.4, 3}), 0.4, 1e-15);
}

TEST(SignedDistance, CapsuleAlongWorldX) {
   // Local z turned onto world x: a quarter turn about y.
   const Eigen::Quaterniond turn(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
   const auto c = primitive(GAZE_PRIMITIVE_CAPSULE, {0, 0, 0}, turn, 0.05, 0.2);
   EXPECT_NEAR(distance_to(c, {0.5, 0, 0}), 0.25, 1e-12);     // beyond the end cap: |x − (0.2, 0, 0)| − r
   EXPECT_NEAR(distance_to(c, {-0.2, 0, 0.3}), 0.25, 1e-12);  // above the other end
   EXPECT_NEAR(distance_to(c, {0.1, 0.3, 0}), 0.25, 1e-12);   // beside the cylinder
   EXPECT_NEAR(distance_to(c, {0.1, 0.01, 0}), -0.04, 1e-12); // inside
   EXPECT_NEAR(distance_to(c, {0.5, 0.4, 0}), 0.5 - 0.05, 1e-12);  // (0.3, 0.4) from the end point
}

TEST(SignedDistance, RotatedBox) {
   // Half-extents (0.1, 0.2, 0.3), a quarter turn about z: local x is world y, local y is world −x.
   const Eigen::Quaterniond turn(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
   const Eigen::Vector3d centre(0.5, 0.5, 0.5);
   const auto b = primitive(GAZE_PRIMITIVE_BOX, centre, turn, 0.1, 0.2, 0.3);
   EXPECT_NEAR(distance_to(b, centre + Eigen::Vector3d(0, 0.5, 0)), 0.4, 1e-12);  // off a face ⟂ local x
   EXPECT_NEAR(distance_to(b, centre + Eigen::Vector3d(0.5, 0, 0)), 0.3, 1e-12);  // off a face ⟂ local y
   // Off an edge: local (0.4, 0.6, 0) is 0.3 and 0.4 beyond two faces; world = turn · local.
   EXPECT_NEAR(distance_to(b, centre + turn * Eigen::Vector3d(0.4, 0.6, 0)), 0.5, 1e-12);
   // Off a corner: (0.1 + 0.1, 0.2 + 0.2, 0.3 + 0.2) → sqrt(0.01 + 0.04 + 0.04) = 0.3.
   EXPECT_NEAR(distance_to(b, centre + turn * Eigen::Vector3d(0.2, -0.4, 0.5)), 0.3, 1e-12);
   EXPECT_NEAR(distance_to(b, centre), -0.1, 1e-12);                                  // nearest face: local x
   EXPECT_NEAR(distance_to(b, centre + turn * Eigen::Vector3d(0.05, 0.15, 0.25)), -0.05, 1e-12);
   EXPECT_NEAR(distance_to(b, centre + turn * Eigen::Vector3d(0.0, 0.0, -0.29)), -0.01, 1e-12);
}

TEST(SignedDistance, SignAgreesWithTheSweptVolumeMembershipRule) {
   std::mt19937 rng(17);
   std::uniform_real_distribution<double> uniform(-0.4, 0.4);
   const Eigen::Quaterniond r = Eigen::Quaterniond(0.3, -0.5, 0.2, 0.8).normalized();
   const gaze_primitive_t shapes[] = {primitive(GAZE_PRIMITIVE_SPHERE, {0.01, 0, 0}, r, 0.2),
                                      primitive(GAZE_PRIMITIVE_CAPSULE, {0, 0.02, 0}, r, 0.08, 0.15),
                                      primitive(GAZE_PRIMITIVE_BOX, {0, 0, 0.03}, r, 0.1, 0.2, 0.05)};
   for (const auto &s : shapes) {
      const gaze::PosedPrimitive p = gaze::posed_primitive(s, "p");
      int inside = 0;
      for (int i = 0; i < 20000; ++i) {
         const Eigen::Vector3d x(uniform(rng), uniform(rng), uniform(rng));
         const double d = gaze::signed_distance(p, x);
         EXPECT_EQ(d <= 0, p.contains(x.x(), x.y(), x.z())) << "shape " << s.shape << " d " << d;
         inside += d < 0;
         // 1-Lipschitz: a step of 1 mm moves the distance by at most 1 mm.
         const Eigen::Vector3d step = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)).normalized() * 1e-3;
         EXPECT_LE(std::fabs(gaze::signed_distance(p, x + step) - d), 1e-3 + 1e-12);
      }
      EXPECT_GT(inside, 100) << "shape " << s.shape;
   }
}

TEST(HandClearance, SmallestSignedDistanceOverPointsAndPrimitives) {
   const std::vector<gaze_primitive_t> hand = {primitive(GAZE_PRIMITIVE_SPHERE, {0, 0, 0}, kIdentity, 0.1),
                                               primitive(GAZE_PRIMITIVE_BOX, {1, 0, 0}, kIdentity, 0.1, 0.1, 0.1)};
   const float clear[] = {0.0f, 0.0f, 0.5f, 1.0f, 0.0f, 0.25f};  // 0.4 from the sphere, 0.15 from the box
   auto r = hand_clearance(hand, clear, 2);
   EXPECT_NEAR(r.clearance, 0.15, 1e-7);
   EXPECT_EQ(r.point, 1);
   EXPECT_EQ(r.primitive, 1);
   EXPECT_EQ(r.penetrating_points, 0u);

   const float touching[] = {0.0f, 0.0f, 0.5f, 1.0f, 0.0f, 0.04f, 0.0f, 0.02f, 0.0f};  // inside the box and the sphere
   r = hand_clearance(hand, touching, 3);
   EXPECT_NEAR(r.clearance, -0.08, 1e-7);  // the sphere's point is 0.08 deep, the box's 0.06
   EXPECT_EQ(r.point, 2);
   EXPECT_EQ(r.primitive, 0);
   EXPECT_EQ(r.penetrating_points, 2u);

   const auto none = hand_clearance(hand, nullptr, 0);
   EXPECT_TRUE(std::isinf(none.clearance) && none.clearance > 0);
   EXPECT_EQ(none.point, -1);
   EXPECT_TRUE(std::isinf(hand_clearance({}, clear, 2).clearance));
}

TEST(HandClearance, PrunedSearchMatchesThePlainLoopOnTheDlrHand) {
   const gaze::HandModel hand = gaze::HandModel::load(GAZE_TEST_HAND_FILE);
   gaze_pose_t wrist{};
   wrist.position = {0.0, 0.0, 0.1};
   wrist.orientation = {0, 0, 0, 1};
   std::vector<double> joints(hand.joint_count());
   for (size_t i = 0; i < joints.size(); ++i) joints[i] = 0.5 * (hand.lower(i) + hand.upper(i));
   const auto primitives = hand.primitives(wrist, joints);
   ASSERT_FALSE(primitives.empty());

   std::mt19937 rng(23);
   std::uniform_real_distribution<float> uniform(-0.15f, 0.15f);
   std::vector<float> cloud;
   for (int i = 0; i < 3000; ++i) cloud.insert(cloud.end(), {uniform(rng), uniform(rng), 0.1f + 1.5f * uniform(rng)});
   const auto r = hand_clearance(primitives, cloud.data(), cloud.size() / 3);

   double plain = std::numeric_limits<double>::infinity();
   size_t penetrating = 0;
   for (size_t i = 0; i < cloud.size() / 3; ++i) {
      const Eigen::Vector3d x(cloud[3 * i], cloud[3 * i + 1], cloud[3 * i + 2]);
      bool inside = false;
      for (size_t k = 0; k < primitives.size(); ++k) {
         const double d = distance_to(primitives[k], x);
         plain = std::min(plain, d);
         inside |= d < 0;
      }
      penetrating += inside;
   }
   EXPECT_EQ(r.clearance, plain);
   EXPECT_EQ(r.penetrating_points, penetrating);
   EXPECT_GT(penetrating, 0u);  // the box of points reaches into the palm
   ASSERT_GE(r.point, 0);
   const Eigen::Vector3d worst(cloud[3 * r.point], cloud[3 * r.point + 1], cloud[3 * r.point + 2]);
   EXPECT_EQ(distance_to(primitives[static_cast<size_t>(r.primitive)], worst), r.clearance);
}

TEST(HandClearance, BadInputIsRefusedNamingIt) {
   const std::vector<gaze_primitive_t> hand = {primitive(GAZE_PRIMITIVE_SPHERE, {0, 0, 0}, kIdentity, 0.1)};
   const float nan = std::numeric_limits<float>::quiet_NaN();
   const float cloud[] = {0, 0, 1, 0, nan, 1};
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"cloud point 1"}, [&] { hand_clearance(hand, cloud, 2); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"NULL"}, [&] { hand_clearance(hand, nullptr, 2); }));
   auto bad = hand;
   bad[0].size[0] = 0.0;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"primitives[0].size[0]"}, [&] { hand_clearance(bad, cloud, 1); }));
   bad = hand;
   bad[0].shape = 7;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"primitives[0].shape"}, [&] { hand_clearance(bad, cloud, 1); }));
   bad = hand;
   bad[0].pose.orientation = {0, 0, 0, 2};
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"primitives[0].pose"}, [&] { hand_clearance(bad, cloud, 1); }));
   bad = {primitive(GAZE_PRIMITIVE_BOX, {0, 0, 0}, kIdentity, 0.1, -0.1, 0.1)};
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"primitives[0].size[1]"}, [&] { hand_clearance(bad, cloud, 1); }));
}

} // namespace
