// The lift test in MuJoCo 2.2.2 (docs/robot-sim.md): the scene of each of the 14 paper objects (mesh pieces included) loads
// and rests on the table without warnings; MuJoCo errors become failed outcomes; a power grasp around
// the coke can lifts it, the same grasp 10 cm aside closes on air, and a palm driven through the mug
// is reported with contacts before closure; reruns give identical outcomes.
#include "plugins/robot-sim/lift_test.h"
#include "tests/plugins/robot-sim/side_grasp.h"

#include "core/objects/paper_objects.h"
#include "core/test_support.h"

#include <mujoco/mujoco.h>

#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace gaze::sim {
namespace {

gaze_pose_t pose_of(const Eigen::Vector3d &p, const Eigen::Matrix3d &r) {
   Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
   t.translation() = p;
   t.linear() = r;
   return to_pose(t);
}

const gaze_pose_t kOnTable{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};

/// The hand far above the table, fingers down.
gaze_pose_t hand_away() {
   Eigen::Matrix3d r;
   r << 1, 0, 0, 0, -1, 0, 0, 0, -1;
   return pose_of({0.3, 0.3, 0.5}, r);
}

class LiftTestScene : public ::testing::TestWithParam<std::string> {
protected:
   HandModel hand_ = HandModel::load(GAZE_TEST_HAND_FILE);
};

TEST_P(LiftTestScene, LoadsAndTheObjectRestsForOneSecondWithoutWarnings) {
   const ObjectModel object = make_paper_object(GetParam());
   std::string error;
   MujocoModel sim = load_mjcf(lift_scene_mjcf(hand_, object, kOnTable, hand_away()), error);
   ASSERT_TRUE(sim.model) << error;
   mjModel *m = sim.model.get();
   mjData *d = sim.data.get();
   EXPECT_EQ(m->nu, static_cast<int>(hand_.joint_count()));
   EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
   EXPECT_EQ(m->opt.integrator, mjINT_IMPLICIT);
   EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
   const int body = mj_name2id(m, mjOBJ_BODY, "object");
   ASSERT_GE(body, 0);
   EXPECT_NEAR(m->body_mass[body], object.mass, 1e-9);
   mj_forward(m, d);
   const Eigen::Vector3d start(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
   ASSERT_TRUE(guarded_steps(m, d, 500, error)) << error;
   EXPECT_EQ(warnings_of(d), "");
   const Eigen::Vector3d end(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
   EXPECT_LT((end - start).norm(), 1e-3) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(LiftTest, LiftTestScene, ::testing::ValuesIn(paper_object_ids()));

TEST(LiftTestErrors, ABrokenModelIsAMessageNotAnExit) {
   std::string error;
   MujocoModel sim = load_mjcf("<mujoco><worldbody><geom type=\"nonsense\"/></worldbody></mujoco>", error);
   EXPECT_FALSE(sim.model);
   EXPECT_FALSE(error.empty());
}

TEST(LiftTestErrors, ARunTimeErrorBecomesAFailedStep) {
   std::string error;
   MujocoModel sim = load_mjcf("<mujoco><worldbody><body><freejoint/><geom size=\"0.1\"/></body></worldbody></mujoco>", error);
   ASSERT_TRUE(sim.model) << error;
   sim.data->qpos[0] = std::nan("");
   EXPECT_FALSE(guarded_steps(sim.model.get(), sim.data.get(), 10, error));
   EXPECT_NE(error.find("MuJoCo"), std::string::npos) << error;
}

class LiftTestSanity : public ::testing::Test {
protected:
   /// The lift test of the side power grasp `p` on the coke can.
   LiftOutcome lift_coke(const SideGraspParams &p = {}) const {
      SideGrasp g;
      make_side_grasp(hand_, p, g);
      return run_lift_test(hand_, make_paper_object("coke"), kOnTable, g.grasp);
   }
   /// The side grasp aimed 10 cm beside the can.
   static SideGraspParams aside() {
      SideGraspParams p;
      p.object_axis = Eigen::Vector3d(0.0, 0.10, 0.0);
      return p;
   }

   HandModel hand_ = HandModel::load(GAZE_TEST_HAND_FILE);
};

TEST_F(LiftTestSanity, APowerGraspAroundTheCokeCanLiftsItCleanly) {
   const LiftOutcome o = lift_coke();
   EXPECT_EQ(o.result, GAZE_GRASP_LIFTED) << o.reason;
   EXPECT_TRUE(o.lifted);
   EXPECT_TRUE(o.clean);
   EXPECT_GT(o.lifted_height, 0.8 * 0.15);
   EXPECT_LT(o.slip_translation, 0.01);
   EXPECT_EQ(o.contacts_before_closure, 0u);
   EXPECT_LT(o.displacement_before_closure, 1e-3);
   EXPECT_NEAR(o.simulated_seconds, 6.1, 1e-6);
   const gaze_grasp_outcome_t c = to_c_outcome(o);
   EXPECT_EQ(c.result, GAZE_GRASP_LIFTED);
   EXPECT_EQ(c.clean, 1);
   EXPECT_STREQ(c.reason, "lifted");
}

TEST_F(LiftTestSanity, TheSameGraspTenCentimetresAsideClosesOnAirAndFails) {
   const LiftOutcome o = lift_coke(aside());
   EXPECT_EQ(o.result, GAZE_GRASP_DROPPED) << o.reason;
   EXPECT_FALSE(o.lifted);
   EXPECT_FALSE(o.clean);
   EXPECT_LT(o.lifted_height, 0.01);
   EXPECT_FALSE(o.reason.empty());
}

// Where the modeller put the object's frame is no physics: the same can, its frame half a metre
// above it, slips as much. Measured at the frame's origin (as it was until the slip was taken at the
// centre of mass), the can's turn of about a degree in the hand read 5.8 mm of slip there and 2.0 mm
// with the frame at the base.
TEST_F(LiftTestSanity, TheSlipDoesNotDependOnWhereTheObjectFrameIs) {
   const ObjectModel coke = make_paper_object("coke");
   ObjectModel raised = coke;  // the same can, its frame 0.5 m above its base
   const Eigen::Vector3d up(0.0, 0.0, 0.5);
   for (ConvexPiece &piece : raised.pieces) piece.pose.translation() -= up;
   for (size_t i = 2; i < raised.mesh.vertices.size(); i += 3) raised.mesh.vertices[i] -= static_cast<float>(up.z());
   raised.centre_of_mass -= up;
   SideGrasp g;
   make_side_grasp(hand_, {}, g);
   const LiftOutcome base = run_lift_test(hand_, coke, kOnTable, g.grasp);
   const LiftOutcome high = run_lift_test(hand_, raised, {{0.0, 0.0, 0.5}, {0.0, 0.0, 0.0, 1.0}}, g.grasp);
   ASSERT_EQ(base.result, GAZE_GRASP_LIFTED) << base.reason;
   ASSERT_EQ(high.result, GAZE_GRASP_LIFTED) << high.reason;
   EXPECT_GT(base.slip_rotation, 0.01);  // it turns enough for the frame to matter (0.5 m × 0.01 = 5 mm)
   // MuJoCo integrates the two bodies in different coordinates: not bit for bit the same motion.
   EXPECT_NEAR(high.slip_rotation, base.slip_rotation, 0.01);
   EXPECT_NEAR(high.slip_translation, base.slip_translation, 1e-3) << base.slip_translation;
}

TEST_F(LiftTestSanity, PhasesShowTheGripAndWhereTheObjectWent) {
   const LiftOutcome o = lift_coke();
   ASSERT_EQ(o.result, GAZE_GRASP_LIFTED) << o.reason;
   std::vector<std::string> names;
   for (const LiftPhase &p : o.phases) names.push_back(p.name);
   EXPECT_EQ(names, (std::vector<std::string>{"approach", "close", "squeeze", "hold", "lift", "hold_lifted"}));
   const LiftPhase &approach = o.phases[0], &hold = o.phases[3], &lifted = o.phases[5];
   // A clean approach leaves the can where it settled and untouched.
   EXPECT_LT(Eigen::Vector3d(approach.shift[0], approach.shift[1], approach.shift[2]).norm(), 1e-3);
   EXPECT_EQ(approach.grip_force, 0.0);
   EXPECT_TRUE(approach.touching.empty());
   // Held: squeezed by the thumb and fingers (the servos' torque limit bounds the sum), then carried up.
   EXPECT_GT(hold.grip_force, 5.0);
   EXPECT_LT(hold.grip_force, 500.0);
   EXPECT_NE(std::find(hold.touching.begin(), hold.touching.end(), "thumb_distal"), hold.touching.end());
   EXPECT_NEAR(lifted.shift[2], 0.15, 0.03);
   EXPECT_GT(lifted.grip_force, 5.0);
   const std::string text = describe_phases(o.phases);
   EXPECT_EQ(text.rfind("approach: moved 0.0 mm", 0), 0u) << text;
   EXPECT_NE(text.find("; hold_lifted: moved 1"), std::string::npos) << text;

   const LiftOutcome missed = lift_coke(aside());
   ASSERT_EQ(missed.phases.size(), 6u) << missed.reason;
   EXPECT_EQ(missed.phases[3].grip_force, 0.0);
   EXPECT_TRUE(missed.phases[3].touching.empty());
   EXPECT_LT(missed.phases[5].shift[2], 0.01);
}

TEST_F(LiftTestSanity, APalmDrivenThroughTheMugIsReportedWithContactsBeforeClosure) {
   const ObjectModel mug = make_paper_object("mug1");
   SideGraspParams p;
   p.cx = 0.0;
   p.cz = 0.03;  // the mug's axis at the palm body: the approach runs the palm into the mug
   SideGrasp g;
   make_side_grasp(hand_, p, g);
   const LiftOutcome o = run_lift_test(hand_, mug, kOnTable, g.grasp);
   EXPECT_GT(o.contacts_before_closure, 0u) << o.reason;
   EXPECT_GT(o.displacement_before_closure, 0.003);
   EXPECT_FALSE(o.clean);
}

TEST_F(LiftTestSanity, RerunsGiveIdenticalOutcomes) {
   const LiftOutcome a = lift_coke(), b = lift_coke();
   EXPECT_EQ(a.result, b.result);
   EXPECT_EQ(a.lifted_height, b.lifted_height);
   EXPECT_EQ(a.slip_translation, b.slip_translation);
   EXPECT_EQ(a.slip_rotation, b.slip_rotation);
   EXPECT_EQ(a.displacement_before_closure, b.displacement_before_closure);
   EXPECT_EQ(a.contacts_before_closure, b.contacts_before_closure);
}

TEST_F(LiftTestSanity, BadTrajectoriesAreFailedOutcomes) {
   const ObjectModel coke = make_paper_object("coke");
   gaze_grasp_t empty{};
   LiftOutcome o = run_lift_test(hand_, coke, kOnTable, empty);
   EXPECT_EQ(o.result, GAZE_GRASP_ERROR);
   EXPECT_FALSE(o.reason.empty());
   SideGrasp g;
   make_side_grasp(hand_, SideGraspParams{}, g);
   g.waypoints[1].joint_count = 3;
   o = run_lift_test(hand_, coke, kOnTable, g.grasp);
   EXPECT_EQ(o.result, GAZE_GRASP_ERROR);
   EXPECT_NE(o.reason.find("waypoint 1: 3 joint values"), std::string::npos) << o.reason;
   g.waypoints[1].joint_count = static_cast<uint32_t>(g.closed.size());
   g.closed[2] = -1.0;  // thumb_middle's limits start at 0
   o = run_lift_test(hand_, coke, kOnTable, g.grasp);
   EXPECT_EQ(o.result, GAZE_GRASP_ERROR);
   EXPECT_NE(o.reason.find("waypoint 1: joint 2"), std::string::npos) << o.reason;
   EXPECT_NE(o.reason.find("outside its limits"), std::string::npos) << o.reason;
}

} // namespace
} // namespace gaze::sim
