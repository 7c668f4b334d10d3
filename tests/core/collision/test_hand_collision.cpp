// HandCollision through FCL with the shipped hand: self-collision pairs, obstacles of points and
// voxels at known places, and a trajectory that drives the palm through a wall of points.
#include "core/collision/hand_collision.h"
#include "core/test_support.h"

#include <cmath>
#include <vector>

namespace gaze {
namespace {

class HandCollisionTest : public ::testing::Test {
protected:
   static void SetUpTestSuite() { hand_ = new HandModel(HandModel::load(GAZE_TEST_HAND_FILE)); }
   static void TearDownTestSuite() {
      delete hand_;
      hand_ = nullptr;
   }
   std::vector<double> zero() const { return std::vector<double>(hand_->joint_count(), 0.0); }
   int link(const char *name) const { return hand_->link_index(name); }

   static HandModel *hand_;
};

HandModel *HandCollisionTest::hand_ = nullptr;

TEST_F(HandCollisionTest, SkipsParentsAndPairsTouchingAtZeroAndFindsNoSelfCollisionThere) {
   const HandCollision collision(*hand_);
   const auto &skipped = collision.skipped_pairs();
   const auto has = [&](int a, int b) {
      return std::find(skipped.begin(), skipped.end(), LinkPair(std::min(a, b), std::max(a, b))) != skipped.end();
   };
   EXPECT_TRUE(has(link("index_proximal"), link("index_middle")));
   EXPECT_TRUE(has(link("palm"), link("thumb_base")));
   EXPECT_FALSE(has(link("index_distal"), link("thumb_distal")));
   EXPECT_FALSE(collision.self_collision(Eigen::Isometry3d::Identity(), zero().data()).colliding);
}

TEST_F(HandCollisionTest, ThumbCurledIntoThePalmCollidesWithItsFingers) {
   const HandCollision collision(*hand_);
   // Every flexion joint at its upper limit: the thumb closes over the curled fingers.
   std::vector<double> fist(hand_->joint_count());
   for (size_t i = 0; i < fist.size(); ++i)
      fist[i] = std::abs(hand_->links()[hand_->actuated_links()[i]].joint.axis.z()) < 0.5 ? hand_->upper(i) : 0.0;
   const CollisionReport report = collision.self_collision(Eigen::Isometry3d::Identity(), fist.data());
   EXPECT_TRUE(report.colliding);
   EXPECT_GT(report.max_penetration, 0.0);
}

TEST_F(HandCollisionTest, APointInsideThePalmCollidesAndOneFarAwayDoesNot) {
   const HandCollision collision(*hand_);
   // The palm body capsule runs across the palm at z = 0.04 m in the wrist frame.
   const float inside[3] = {0.0f, 0.0f, 0.04f}, far[3] = {0.5f, 0.5f, 0.5f};
   const CollisionReport hit =
       collision.against(ObstacleSet::from_points(inside, 1, 0.002), Eigen::Isometry3d::Identity(), zero().data());
   ASSERT_TRUE(hit.colliding);
   EXPECT_EQ(hit.links, std::vector<uint32_t>{static_cast<uint32_t>(link("palm"))});
   // The palm body's radius is 22 mm: a point on its axis with a 2 mm sphere overlaps by 24 mm.
   EXPECT_NEAR(hit.max_penetration, 0.024, 1e-3);
   EXPECT_FALSE(collision.against(ObstacleSet::from_points(far, 1, 0.002), Eigen::Isometry3d::Identity(), zero().data()).colliding);
}

TEST_F(HandCollisionTest, VoxelsCollideLikeBoxes) {
   const HandCollision collision(*hand_);
   const double voxels[6] = {0.0, 0.0, 0.04, 0.0, 0.0, 0.30};
   const CollisionReport report =
       collision.against(ObstacleSet::from_voxels(voxels, 2, 0.01), Eigen::Isometry3d::Identity(), zero().data());
   EXPECT_TRUE(report.colliding);
   EXPECT_EQ(report.colliding_primitives, 1u);
}

TEST_F(HandCollisionTest, AnApproachThroughAWallIsCaughtBetweenWaypoints) {
   const HandCollision collision(*hand_);
   // A wall of points at world z = 0.25 m; the wrist moves along +z from 0 to 0.5 m: both waypoints
   // are clear of the wall by far more than the hand's length, the path between is not.
   std::vector<float> wall;
   for (int i = -20; i <= 20; ++i)
      for (int j = -20; j <= 20; ++j) wall.insert(wall.end(), {0.005f * i, 0.005f * j, 0.25f});
   const ObstacleSet obstacles = ObstacleSet::from_points(wall.data(), wall.size() / 3, 0.003);
   EXPECT_EQ(obstacles.size(), 41u * 41u);
   Eigen::Isometry3d start = Eigen::Isometry3d::Identity(), end = Eigen::Isometry3d::Identity();
   start.translation() = Eigen::Vector3d(0, 0, -0.3);
   end.translation() = Eigen::Vector3d(0, 0, 0.5);
   int first_hit = -2;
   const CollisionReport report = collision.along(obstacles, {start, end}, {zero(), zero()}, 0.005, &first_hit);
   EXPECT_TRUE(report.colliding);
   EXPECT_EQ(first_hit, 0);
   EXPECT_FALSE(collision.against(obstacles, start, zero().data()).colliding);
   EXPECT_FALSE(collision.against(obstacles, end, zero().data()).colliding);
}

TEST_F(HandCollisionTest, BadInputIsNamed) {
   const HandCollision collision(*hand_);
   const float p[3] = {0, 0, 0};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"radius"}, [&] { ObstacleSet::from_points(p, 1, 0.0); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"NULL with a count"}, [&] { ObstacleSet::from_points(nullptr, 3, 0.01); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"a waypoint has 2 joints"}, [&] {
      collision.along(ObstacleSet(), {Eigen::Isometry3d::Identity()}, {{0.0, 0.0}}, 0.01);
   }));
}

} // namespace
} // namespace gaze
