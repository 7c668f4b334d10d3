// The hand in MuJoCo equals the hand in the core: the MJCF generated from data/hands/dlr_hit2_like.json
// loads in MuJoCo 2.2.2, has a body per link, a hinge per revolute joint and a geom per primitive, and
// for random configurations MuJoCo's forward kinematics puts every body where HandModel::link_poses
// does (≤ 1e-6 m, ≤ 1e-6 rad), with the geoms where HandModel::primitives puts them.
#include "plugins/robot-sim/hand_mjcf.h"

#include "core/test_support.h"

#include <mujoco/mujoco.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <string>

namespace gaze::sim {
namespace {

struct ModelDeleter {
   void operator()(mjModel *m) const { mj_deleteModel(m); }
};
struct DataDeleter {
   void operator()(mjData *d) const { mj_deleteData(d); }
};

/// Loads MJCF text through a temporary file (MuJoCo 2.2.2 reads models from files or a VFS).
std::unique_ptr<mjModel, ModelDeleter> load(const std::string &xml, std::string &error) {
   const std::string path = ::testing::TempDir() + "gaze_hand_" + std::to_string(::getpid()) + ".xml";
   std::ofstream(path) << xml;
   char message[1000] = {0};
   mjModel *m = mj_loadXML(path.c_str(), nullptr, message, sizeof message);
   std::remove(path.c_str());
   error = message;
   return std::unique_ptr<mjModel, ModelDeleter>(m);
}

class HandInMujoco : public ::testing::Test {
protected:
   HandModel hand_ = HandModel::load(GAZE_TEST_HAND_FILE);
   const gaze_pose_t wrist_{{0.1, -0.2, 0.3}, {0.2, -0.1, 0.3, 0.9273618495495703}};
};

TEST_F(HandInMujoco, LoadsWithABodyPerLinkAHingePerJointAndAGeomPerPrimitive) {
   std::string error;
   const auto model = load(hand_only_model_mjcf(hand_, wrist_), error);
   ASSERT_TRUE(model) << error;
   EXPECT_EQ(model->nbody, static_cast<int>(hand_.link_count()) + 2);  // world, mount, links
   int hinges = 0;
   for (const LinkDescription &l : hand_.links()) hinges += l.parent >= 0 && l.joint.type == JointType::revolute;
   EXPECT_EQ(model->njnt, hinges);
   EXPECT_EQ(model->ngeom, static_cast<int>(hand_.primitive_count()));
   EXPECT_EQ(model->neq, 5);  // one coupling per finger
   for (const LinkDescription &l : hand_.links())
      EXPECT_GE(mj_name2id(model.get(), mjOBJ_BODY, ("hand_" + l.name).c_str()), 0) << l.name;
}

TEST_F(HandInMujoco, ForwardKinematicsAgreesWithTheCoreForRandomConfigurations) {
   std::string error;
   const auto model = load(hand_only_model_mjcf(hand_, wrist_), error);
   ASSERT_TRUE(model) << error;
   const std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model.get()));
   std::mt19937_64 random(7);
   double worst_position = 0, worst_angle = 0, worst_geom = 0;
   for (int trial = 0; trial < 50; ++trial) {
      std::vector<double> joints(hand_.joint_count());
      for (size_t i = 0; i < joints.size(); ++i)
         joints[i] = std::uniform_real_distribution<double>(hand_.lower(i), hand_.upper(i))(random);
      std::vector<double> angles(hand_.link_count());
      hand_.joint_angles(joints.data(), angles.data());  // couplings applied: MuJoCo's equality holds them
      for (size_t link = 0; link < hand_.link_count(); ++link) {
         const LinkDescription &l = hand_.links()[link];
         if (l.parent < 0 || l.joint.type != JointType::revolute) continue;
         const int joint = mj_name2id(model.get(), mjOBJ_JOINT, ("hand_" + l.joint.name).c_str());
         ASSERT_GE(joint, 0) << l.joint.name;
         data->qpos[model->jnt_qposadr[joint]] = angles[link];
      }
      mj_kinematics(model.get(), data.get());
      std::vector<Eigen::Isometry3d> poses(hand_.link_count());
      hand_.link_poses(to_isometry(wrist_), joints.data(), poses.data());
      for (size_t link = 0; link < hand_.link_count(); ++link) {
         const int body = mj_name2id(model.get(), mjOBJ_BODY, ("hand_" + hand_.links()[link].name).c_str());
         const Eigen::Vector3d p(data->xpos[3 * body], data->xpos[3 * body + 1], data->xpos[3 * body + 2]);
         const Eigen::Quaterniond q(data->xquat[4 * body], data->xquat[4 * body + 1], data->xquat[4 * body + 2],
                                    data->xquat[4 * body + 3]);
         worst_position = std::max(worst_position, (p - poses[link].translation()).norm());
         worst_angle = std::max(worst_angle, q.angularDistance(Eigen::Quaterniond(poses[link].linear())));
      }
      const std::vector<gaze_primitive_t> primitives = hand_.primitives(wrist_, joints);
      for (int g = 0; g < model->ngeom; ++g) {
         const gaze_vec3_t &c = primitives[static_cast<size_t>(g)].pose.position;  // geoms in link order, as primitives
         worst_geom = std::max(worst_geom, (Eigen::Vector3d(data->geom_xpos[3 * g], data->geom_xpos[3 * g + 1],
                                                            data->geom_xpos[3 * g + 2]) -
                                            Eigen::Vector3d(c.x, c.y, c.z))
                                               .norm());
      }
   }
   EXPECT_LE(worst_position, 1e-6);
   EXPECT_LE(worst_angle, 1e-6);
   EXPECT_LE(worst_geom, 1e-6);
}

TEST_F(HandInMujoco, CouplingsAreJointEqualitiesOnTheMasterJoint) {
   const std::string couplings = hand_couplings_mjcf(hand_);
   EXPECT_NE(couplings.find("joint1=\"hand_index_distal\""), std::string::npos) << couplings;
   EXPECT_NE(couplings.find("joint2=\"hand_index_middle\""), std::string::npos) << couplings;
   EXPECT_NE(couplings.find("polycoef=\"0 1 0 0 0\""), std::string::npos) << couplings;
}

} // namespace
} // namespace gaze::sim
