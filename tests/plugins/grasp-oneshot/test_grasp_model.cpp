// Learning on the training cylinder, and the model file: a round trip, and bad files named.
#include "core/common/error.h"
#include "core/grasp/link_shapes.h"
#include "tests/plugins/grasp-oneshot/oneshot_test_support.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>

namespace gaze::oneshot {
namespace {

const HandModel &hand() {
   static const HandModel h = HandModel::load(GAZE_TEST_HAND_FILE);
   return h;
}

const GraspModel &power_model() {
   static const GraspModel m = [] {
      const DemonstrationFile &d = test::power_demo();
      return learn_grasp_model(hand(), training_cloud(d), d.demonstration, d.parameters);
   }();
   return m;
}

TEST(OneShotLearn, LinksNearTheCylinderGetKernelsFarLinksAreExcluded) {
   const DemonstrationFile &d = test::power_demo();
   const std::vector<FeaturePoint> cloud = training_cloud(d);
   ASSERT_GT(cloud.size(), 1000u);
   size_t outward = 0, side = 0;
   for (const FeaturePoint &p : cloud)
      if (p.position.z() > 0.02 && p.position.z() < 0.13) {
         ++side;
         outward += p.normal.dot(Eigen::Vector3d(p.position.x(), p.position.y(), 0)) > 0;
      }
   EXPECT_GT(outward, side * 9 / 10) << "normals point out of the training cylinder";
   // Learned from this very cloud: the World's perception need not give bit-identical clouds twice,
   // and the per-link counts below are compared with the model's exactly.
   const GraspModel m = learn_grasp_model(hand(), cloud, d.demonstration, d.parameters);
   std::vector<Eigen::Isometry3d> poses(hand().link_count());
   // The model's grasp is the demonstration closed until touch: no link sinks into the training
   // cloud (one closure step, 3 mrad, moves a fingertip well under a millimetre), and the squeeze
   // restores the demonstrated closure.
   const std::vector<double> &grasp = m.approach.back().joints;
   ASSERT_EQ(m.squeeze.size(), grasp.size());
   double closed_less = 0;
   for (size_t j = 0; j < grasp.size(); ++j) {
      EXPECT_NEAR(grasp[j] + m.squeeze[j], d.demonstration.joints.back()[j], 1e-12) << hand().joint_name(j);
      EXPECT_GE(m.squeeze[j], -1e-12) << hand().joint_name(j);
      closed_less += m.squeeze[j];
   }
   EXPECT_GT(closed_less, 1.0) << "the demonstrated 0.6 rad sinks the fingers into the cylinder";
   hand().link_poses(d.demonstration.wrists.back(), grasp.data(), poses.data());
   const LinkShapes shapes(hand());
   for (size_t l = 0; l < hand().link_count(); ++l) {
      const int link = static_cast<int>(l);
      if (!shapes.has_primitives(link)) continue;
      double nearest = 1.0;
      for (const FeaturePoint &p : cloud) nearest = std::min(nearest, LinkShapes::distance(shapes.posed(link, poses[l]), p.position));
      if (link != hand().root()) {
         EXPECT_GT(nearest, 0.0) << hand().links()[l].name << " sinks into the training cloud";
      }
   }
   std::set<int> modelled;
   for (const ContactModel &c : m.contacts) modelled.insert(c.link);
   for (size_t l = 0; l < hand().link_count(); ++l) {
      const int link = static_cast<int>(l);
      if (!shapes.has_primitives(link)) {
         EXPECT_EQ(modelled.count(link), 0u) << hand().links()[l].name;
         continue;
      }
      size_t near = 0;
      for (const FeaturePoint &p : cloud) near += LinkShapes::distance(shapes.posed(link, poses[l]), p.position) <= 0.01;
      EXPECT_EQ(modelled.count(link) == 1, near >= d.parameters.min_points) << hand().links()[l].name << ": " << near;
   }
   EXPECT_GE(m.contacts.size(), 8u);
   EXPECT_FALSE(m.excluded_links.empty());
   for (const ContactModel &c : m.contacts) {
      double sum = 0;
      for (const ContactKernel &k : c.kernels) sum += k.weight;
      EXPECT_NEAR(sum, 1.0, 1e-9);
   }
   // The side of a 35 mm cylinder: k1 ≈ 1 / 0.035 m.
   const ContactKernel &k = m.contacts.front().kernels.front();
   EXPECT_NEAR(k.k1, 1 / 0.035, 8.0);
   // The hand 20 cm away from the cylinder touches nothing: no model.
   Demonstration away = d.demonstration;
   for (Eigen::Isometry3d &w : away.wrists) w.translation().x() -= 0.2;
   EXPECT_THROW(learn_grasp_model(hand(), cloud, away, d.parameters), Error);
}

TEST(OneShotModelFile, SaveLoadRoundTrip) {
   const std::string path = testing::TempDir() + "oneshot_power_model.json";
   save_grasp_model(power_model(), path);
   const GraspModel back = load_grasp_model(path);
   std::remove(path.c_str());
   const GraspModel &m = power_model();
   ASSERT_EQ(back.contacts.size(), m.contacts.size());
   for (size_t c = 0; c < m.contacts.size(); ++c) {
      ASSERT_EQ(back.contacts[c].kernels.size(), m.contacts[c].kernels.size());
      EXPECT_EQ(back.contacts[c].link_name, m.contacts[c].link_name);
      for (size_t k = 0; k < m.contacts[c].kernels.size(); ++k) {
         const ContactKernel &a = back.contacts[c].kernels[k], &b = m.contacts[c].kernels[k];
         EXPECT_LT((a.position - b.position).norm(), 1e-12);
         EXPECT_LT(a.orientation.angularDistance(b.orientation), 1e-9);
         EXPECT_NEAR(a.weight, b.weight, 1e-15);
         EXPECT_EQ(a.k1, b.k1);
      }
   }
   EXPECT_EQ(back.approach.size(), m.approach.size());
   EXPECT_EQ(back.squeeze, m.squeeze);
   EXPECT_TRUE(m.gravity_signed_frames);  // learned on surface_frame()'s gravity-signed frames
   EXPECT_EQ(back.gravity_signed_frames, m.gravity_signed_frames);

   EXPECT_NO_THROW(check_model_for_hand(back, hand(), path));
}

void expect_refused(const nlohmann::json &j, const std::string &needle) {
   try {
      grasp_model_from_json(j, "bad.json");
      ADD_FAILURE() << "accepted a model with " << needle;
   } catch (const Error &e) {
      EXPECT_EQ(e.status(), GAZE_ERROR_CONFIG);
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
   }
}

TEST(OneShotModelFile, BadModelsAreNamed) {
   const nlohmann::json good = grasp_model_to_json(power_model());
   nlohmann::json j = good;
   j["format"] = "gaze.grasp-model/0";
   expect_refused(j, "format");
   j = good;
   j["contacts"][1]["kernels"][2][9] = -1.0;
   expect_refused(j, "contacts[1].kernels[2]");
   j = good;
   j["contacts"][0]["kernels"][0] = {1, 2};
   expect_refused(j, "contacts[0].kernels[0]");
   j = good;
   j["approach"][0]["joints"] = {0.0};
   expect_refused(j, "approach[0].joints");
   j = good;
   j.erase("contacts");
   expect_refused(j, "contacts");
   j = good;
   j["surprise"] = 1;
   expect_refused(j, "surprise");
   j = good;
   j["frames"] = "sideways";
   expect_refused(j, "frames");
   // A model learned before the frames were signed has no "frames" key: unsigned.
   j = good;
   j.erase("frames");
   EXPECT_FALSE(grasp_model_from_json(j, "old.json").gravity_signed_frames);
   const std::string path = testing::TempDir() + "oneshot_not_json.json";
   std::ofstream(path) << "{ not json";
   EXPECT_THROW(load_grasp_model(path), Error);
   std::remove(path.c_str());
   try {
      load_grasp_model("/nonexistent/model.json");
      ADD_FAILURE();
   } catch (const Error &e) {
      EXPECT_EQ(e.status(), GAZE_ERROR_NOT_FOUND);
   }
   GraspModel other = power_model();
   other.contacts[0].link_name = "no_such_link";
   EXPECT_THROW(check_model_for_hand(other, hand(), "other.json"), Error);
}

} // namespace
} // namespace gaze::oneshot
