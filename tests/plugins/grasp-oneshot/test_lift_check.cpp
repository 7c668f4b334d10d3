// check_lifts (plugins/grasp-oneshot/lift_check.h): grasps tried in order by the MuJoCo lift test on a
// stand-in built from a cloud alone, until one lifts; the same verdicts on any thread count.
#include "plugins/grasp-oneshot/lift_check.h"

#include "core/common/error.h"
#include "core/test_support.h"
#include "tests/plugins/robot-sim/can_cloud.h"
#include "tests/plugins/robot-sim/side_grasp.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace {

using gaze::GraspRecord;
using gaze::HandModel;
using gaze::oneshot::check_lifts;
using gaze::oneshot::LiftCheckOptions;
using gaze::oneshot::LiftCheckResult;
using Eigen::Vector3d;

// The side grasp of the lift test's sanity checks as a planner's record.
GraspRecord record_of(const HandModel &hand, const gaze::sim::SideGraspParams &params) {
   gaze::sim::SideGrasp side;
   gaze::sim::make_side_grasp(hand, params, side);
   GraspRecord r;
   r.grasp_type = "power";
   r.joints = {side.open, side.closed};
   for (size_t i = 0; i < 2; ++i) {
      gaze_waypoint_t w = side.waypoints[i];
      w.joints = r.joints[i].data();
      r.waypoints.push_back(w);
   }
   return r;
}

class LiftCheck : public ::testing::Test {
protected:
   std::vector<GraspRecord> grasps(const std::vector<bool> &on_the_can) const {
      std::vector<GraspRecord> out;
      for (bool on : on_the_can) {
         gaze::sim::SideGraspParams p;
         if (!on) p.object_axis = Vector3d(0.0, 0.10, 0.0);  // closes on air beside the can
         out.push_back(record_of(hand_, p));
      }
      return out;
   }
   LiftCheckResult check(const std::vector<GraspRecord> &g, uint32_t count, uint32_t threads) const {
      LiftCheckOptions o;
      o.count = count;
      o.threads = threads;
      return check(g, o);
   }
   LiftCheckResult check(const std::vector<GraspRecord> &g, const LiftCheckOptions &o) const {
      return check_lifts(hand_, cloud_, normals_, g, o, std::chrono::steady_clock::now() + std::chrono::minutes(5));
   }

   HandModel hand_ = HandModel::load(GAZE_TEST_HAND_FILE);
   std::vector<Vector3d> cloud_, normals_;
   void SetUp() override { gaze::sim::can_cloud(0.033, 0.122, 0.003, cloud_, normals_); }
};

TEST_F(LiftCheck, TheFirstGraspThatLiftsTheStandInEndsTheCheck) {
   const auto g = grasps({false, true, true});
   const LiftCheckResult r = check(g, 3, 1);
   EXPECT_EQ(r.first_lifted, 1);
   EXPECT_FALSE(r.cut);
   ASSERT_EQ(r.verdicts.size(), 3u);
   EXPECT_TRUE(r.verdicts[0].tried);
   EXPECT_FALSE(r.verdicts[0].lifted);
   EXPECT_FALSE(r.verdicts[0].reason.empty());
   EXPECT_TRUE(r.verdicts[1].tried);
   EXPECT_TRUE(r.verdicts[1].lifted) << r.verdicts[1].reason;
   EXPECT_FALSE(r.verdicts[2].tried);  // not needed
}

TEST_F(LiftCheck, TwoThreadsGiveTheSameVerdicts) {
   const auto g = grasps({false, true, true});
   const LiftCheckResult one = check(g, 3, 1), two = check(g, 3, 2);
   EXPECT_EQ(two.first_lifted, one.first_lifted);
   for (size_t i = 0; i < g.size(); ++i) {
      EXPECT_EQ(two.verdicts[i].tried, one.verdicts[i].tried) << i;
      EXPECT_EQ(two.verdicts[i].lifted, one.verdicts[i].lifted) << i;
      EXPECT_EQ(two.verdicts[i].reason, one.verdicts[i].reason) << i;
   }
}

TEST_F(LiftCheck, WithWeightZeroEveryGraspIsTriedForTheRecord) {
   LiftCheckOptions o;
   o.count = 3;
   o.weight = 0.0;
   const LiftCheckResult r = check(grasps({true, false, true}), o);
   EXPECT_EQ(r.first_lifted, 0);
   for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(r.verdicts[i].tried) << i;
   EXPECT_FALSE(r.verdicts[1].lifted);
   EXPECT_TRUE(r.verdicts[2].lifted) << r.verdicts[2].reason;
}

TEST_F(LiftCheck, OnlyTheFirstCountAreTriedAndNoneMayLift) {
   const LiftCheckResult r = check(grasps({false, true}), 1, 1);
   EXPECT_EQ(r.first_lifted, -1);
   EXPECT_TRUE(r.verdicts[0].tried);
   EXPECT_FALSE(r.verdicts[1].tried);
   EXPECT_EQ(check(grasps({true}), 0, 1).verdicts[0].tried, false);  // count 0: no check
}

// The stand-in stands where the cloud is, and its rise is read there: with its frame anywhere else
// a turn of the object would read as a rise or a fall of the frame.
TEST_F(LiftCheck, TheStandInStandsWhereTheCloudIs) {
   std::vector<Vector3d> moved = cloud_;
   for (Vector3d &p : moved) p += Vector3d(0.5, -0.2, 0.0);
   gaze::sim::SideGraspParams there;
   there.object_axis = Vector3d(0.5, -0.2, 0.0);
   std::vector<GraspRecord> g;
   g.push_back(record_of(hand_, gaze::sim::SideGraspParams{}));  // where the can is not
   g.push_back(record_of(hand_, there));
   LiftCheckOptions o;
   o.count = 2;
   const LiftCheckResult r = check_lifts(hand_, moved, normals_, g, o, std::chrono::steady_clock::now() + std::chrono::minutes(5));
   EXPECT_EQ(r.first_lifted, 1) << r.verdicts[0].reason << "; " << r.verdicts[1].reason;
}

TEST_F(LiftCheck, APassedDeadlineTriesNothingAndSaysItWasCut) {
   LiftCheckOptions o;
   o.count = 2;
   const LiftCheckResult r = check_lifts(hand_, cloud_, normals_, grasps({true, true}), o, std::chrono::steady_clock::now());
   EXPECT_TRUE(r.cut);
   EXPECT_EQ(r.first_lifted, -1);
   EXPECT_FALSE(r.verdicts[0].tried);
}

// With a shift, a grasp passes only if it also lifts the stand-in moved along ±x and ±y; the
// tests run in that order and each is kept.
TEST_F(LiftCheck, AShiftAddsFourMovedStandInsThatMustLiftToo) {
   LiftCheckOptions o;
   o.count = 1;
   o.shift = 0.003;
   o.weight = 0.0;
   const LiftCheckResult r = check(grasps({true}), o);
   const auto &v = r.verdicts[0];
   ASSERT_EQ(v.trials.size(), 5u);
   const char *names[] = {"as built", "moved +3.0 mm x", "moved -3.0 mm x", "moved +3.0 mm y", "moved -3.0 mm y"};
   bool all = true;
   for (size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(v.trials[i].stand_in, names[i]);
      all = all && v.trials[i].lifted;
   }
   EXPECT_EQ(v.lifted, all);
   EXPECT_EQ(r.first_lifted, all ? 0 : -1);
   EXPECT_TRUE(v.trials[0].lifted) << v.trials[0].reason;  // the grasp holds the can where Γ put it
}

// Moved 4 cm (more than the can's radius) along one of the axes, the can is out of the side grasp's
// reach or in its way: the verdict fails at that test, names it, and (weight > 0) skips the rest,
// on any thread count.
TEST_F(LiftCheck, AGraspThatHoldsOnlyWhereGammaPutTheObjectFails) {
   LiftCheckOptions o;
   o.count = 2;
   o.shift = 0.04;
   for (uint32_t threads : {1u, 2u}) {
      o.threads = threads;
      const LiftCheckResult r = check(grasps({true, true}), o);
      const auto &v = r.verdicts[0];
      EXPECT_TRUE(v.tried);
      EXPECT_FALSE(v.lifted);
      ASSERT_FALSE(v.trials.empty());
      EXPECT_TRUE(v.trials[0].lifted) << v.trials[0].reason;
      EXPECT_FALSE(v.trials.back().lifted);
      EXPECT_EQ(v.reason, v.trials.back().stand_in + ": " + v.trials.back().reason);
      EXPECT_EQ(r.first_lifted, -1) << threads;
      EXPECT_EQ(r.verdicts[1].trials.size(), v.trials.size()) << threads;  // the same grasp, the same tests
   }
}

TEST_F(LiftCheck, ATurnAddsTwoTurnedStandIns) {
   LiftCheckOptions o;
   o.count = 1;
   o.turn = 0.1;
   o.weight = 0.0;
   const LiftCheckResult r = check(grasps({true}), o);
   const auto &v = r.verdicts[0];
   ASSERT_EQ(v.trials.size(), 3u);
   EXPECT_EQ(v.trials[1].stand_in, "turned +5.7 deg");
   EXPECT_EQ(v.trials[2].stand_in, "turned -5.7 deg");
   // The can is round: turned about its own axis it is the same can, and the grasp lifts it each time.
   for (const auto &t : v.trials) EXPECT_TRUE(t.lifted) << t.stand_in << ": " << t.reason;
   EXPECT_TRUE(v.lifted);
}

TEST_F(LiftCheck, ANegativeShiftOrTurnOrNoFrictionIsAnErrorNamingIt) {
   LiftCheckOptions o;
   o.count = 1;
   for (int which = 0; which < 3; ++which) {
      LiftCheckOptions bad = o;
      if (which == 0) bad.shift = -0.001;
      if (which == 1) bad.turn = std::nan("");
      if (which == 2) bad.hand_friction = 0.0;
      EXPECT_TRUE(gaze::test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"check_lifts", "shift and turn"}, [&] {
         check_lifts(hand_, cloud_, normals_, grasps({true}), bad, std::chrono::steady_clock::now() + std::chrono::minutes(1));
      })) << which;
   }
}

TEST_F(LiftCheck, ABadStandInIsAnErrorNamingIt) {
   LiftCheckOptions o;
   o.count = 1;
   o.mass = -1;
   EXPECT_TRUE(gaze::test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"object_from_points", "mass"}, [&] {
      check_lifts(hand_, cloud_, normals_, grasps({true}), o, std::chrono::steady_clock::now() + std::chrono::minutes(1));
   }));
}

TEST_F(LiftCheck, NormalsThatDoNotMatchThePointsAreAnErrorNamingThem) {
   LiftCheckOptions o;
   o.count = 1;
   const std::vector<Vector3d> fewer(normals_.begin(), normals_.end() - 1);
   EXPECT_TRUE(gaze::test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"settle_on_surface", "normals"}, [&] {
      check_lifts(hand_, cloud_, fewer, grasps({true}), o, std::chrono::steady_clock::now() + std::chrono::minutes(1));
   }));
}

} // namespace
