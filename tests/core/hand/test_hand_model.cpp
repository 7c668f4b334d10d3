// The hand description (core/hand/hand_model.h): loading and validation, the joint vector, limits,
// couplings and forward kinematics of the DLR-HIT II-like hand (docs/SIMULATION.md).
#include "core/hand/hand_model.h"

#include "core/common/error.h"
#include "core/views/camera_frame.h"
#include "tests/core/hand/hand_test_support.h"
#include "tests/core/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <random>

namespace {

using gaze::HandModel;
using gaze::test::throws_error;
using nlohmann::json;

const HandModel &dlr_hand() {
   static const HandModel hand = HandModel::load(GAZE_TEST_HAND_FILE);
   return hand;
}

/// Finger base poses in the palm frame, SIMULATION.md (x y z; roll pitch yaw).
struct Base {
   const char *finger;
   double xyz[3], rpy[3];
};
const Base kBases[] = {
    {"thumb", {0.0626, 0.0445, 0.0800}, {0.411, -1.084, 0.226}},
    {"index", {-0.0025, 0.0368, 0.1087}, {3.054, -M_PI / 2, 0}},
    {"middle", {-0.0037, 0.010, 0.1190}, {M_PI, -M_PI / 2, 0}},
    {"ring", {-0.0025, -0.0168, 0.1140}, {-3.054, -M_PI / 2, 0}},
    {"little", {0.0010, -0.0434, 0.0950}, {-2.967, -M_PI / 2, 0}},
};

/// Rz(yaw) Ry(pitch) Rx(roll), written out independently of rotation_from_rpy.
Eigen::Matrix3d rpy_matrix(const double rpy[3]) {
   const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]), cp = std::cos(rpy[1]), sp = std::sin(rpy[1]),
                cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
   Eigen::Matrix3d rx, ry, rz;
   rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
   ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
   rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
   return rz * ry * rx;
}

Eigen::Isometry3d base_pose(const Base &b) {
   Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
   t.linear() = rpy_matrix(b.rpy);
   t.translation() = Eigen::Vector3d(b.xyz[0], b.xyz[1], b.xyz[2]);
   return t;
}

/// A joint vector of the DLR hand with the given (finger, joint) values, others 0.
std::vector<double> dlr_joints(const std::map<std::string, double> &values) {
   const HandModel &hand = dlr_hand();
   std::vector<double> q(hand.joint_count(), 0.0);
   for (size_t i = 0; i < q.size(); ++i) {
      const auto it = values.find(hand.joint_name(i));
      if (it != values.end()) q[i] = it->second;
   }
   return q;
}

const gaze_pose_t kIdentity = {{0, 0, 0}, {0, 0, 0, 1}};

TEST(HandModel, LoadsTheDlrHit2LikeHand) {
   const HandModel &hand = dlr_hand();
   EXPECT_EQ(hand.name(), "dlr_hit2_like");
   EXPECT_EQ(hand.link_count(), 21u);
   EXPECT_EQ(hand.joint_count(), 15u);
   EXPECT_EQ(hand.primitive_count(), 23u);
   EXPECT_EQ(hand.root(), hand.link_index("palm"));
   const char *fingers[] = {"thumb", "index", "middle", "ring", "little"};
   const char *joints[] = {"abduction", "proximal", "middle"};
   for (size_t f = 0; f < 5; ++f)
      for (size_t j = 0; j < 3; ++j) EXPECT_EQ(hand.joint_name(3 * f + j), std::string(fingers[f]) + "_" + joints[j]);
   EXPECT_DOUBLE_EQ(hand.upper(1), 85 * M_PI / 180);
   EXPECT_DOUBLE_EQ(hand.lower(0), -20 * M_PI / 180);
}

TEST(HandModel, ZeroConfigurationGivesTheFingerBasePoses) {
   const HandModel &hand = dlr_hand();
   const std::vector<double> zero(hand.joint_count(), 0.0);
   const gaze_pose_t wrists[] = {kIdentity, gaze::test::pose_at(0.3, -0.2, 0.5, Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2))};
   for (const gaze_pose_t &wrist : wrists) {
      const std::vector<Eigen::Isometry3d> poses = hand.forward_kinematics(wrist, zero);
      const Eigen::Isometry3d w = gaze::to_isometry(wrist);
      EXPECT_LT((poses[hand.root()].matrix() - w.matrix()).cwiseAbs().maxCoeff(), 1e-12);
      for (const Base &b : kBases) {
         const Eigen::Isometry3d expected = w * base_pose(b);
         for (const char *link : {"_base", "_proximal"}) {
            const int i = hand.link_index(std::string(b.finger) + link);
            ASSERT_GE(i, 0) << b.finger << link;
            EXPECT_LT((poses[i].matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-9) << b.finger << link;
         }
      }
   }
}

TEST(HandModel, ProximalFlexionMovesTheFingertipAsHandComputed) {
   const HandModel &hand = dlr_hand();
   const double theta = 0.6;
   const std::vector<Eigen::Isometry3d> poses = hand.forward_kinematics(kIdentity, dlr_joints({{"index_proximal", theta}}));
   const Eigen::Isometry3d base = base_pose(kBases[1]);
   // In the base frame, flexion about −y by θ turns +x toward +z: (cos θ, 0, sin θ).
   const Eigen::Vector3d along(std::cos(theta), 0, std::sin(theta));
   const Eigen::Vector3d distal = base * (0.080 * along);  // 55 + 25 mm
   EXPECT_LT((poses[hand.link_index("index_distal")].translation() - distal).norm(), 1e-12);
   const std::vector<gaze_primitive_t> prims = hand.primitives(kIdentity, dlr_joints({{"index_proximal", theta}}));
   bool found = false;
   for (const gaze_primitive_t &p : prims) {
      if (p.link != static_cast<uint32_t>(hand.link_index("index_distal")) || p.shape != GAZE_PRIMITIVE_SPHERE) continue;
      found = true;
      const Eigen::Vector3d tip = base * (0.0945 * along);  // fingertip sphere 14.5 mm into the distal link
      EXPECT_LT((gaze::to_eigen(p.pose.position) - tip).norm(), 1e-9);
      EXPECT_DOUBLE_EQ(p.size[0], 0.0105);
   }
   EXPECT_TRUE(found);
   // The finger bends toward the thumb: the palm-frame x of the fingertip grows.
   const std::vector<Eigen::Isometry3d> straight = hand.forward_kinematics(kIdentity, dlr_joints({}));
   EXPECT_GT(poses[hand.link_index("index_distal")].translation().x(), straight[hand.link_index("index_distal")].translation().x() + 0.03);
}

TEST(HandModel, MiddleFlexionDrivesTheCoupledDistalJoint) {
   const HandModel &hand = dlr_hand();
   const double phi = 0.4;
   const std::vector<double> q = dlr_joints({{"middle_middle", phi}});
   std::vector<double> angles(hand.link_count());
   hand.joint_angles(q.data(), angles.data());
   EXPECT_DOUBLE_EQ(angles[hand.link_index("middle_distal")], phi);
   EXPECT_DOUBLE_EQ(angles[hand.link_index("middle_middle")], phi);
   const std::vector<gaze_primitive_t> prims = hand.primitives(kIdentity, q);
   const Eigen::Isometry3d base = base_pose(kBases[2]);
   const Eigen::Vector3d tip = base * Eigen::Vector3d(0.055 + 0.025 * std::cos(phi) + 0.0145 * std::cos(2 * phi), 0,
                                                      0.025 * std::sin(phi) + 0.0145 * std::sin(2 * phi));
   int seen = 0;
   for (const gaze_primitive_t &p : prims) {
      if (p.link != static_cast<uint32_t>(hand.link_index("middle_distal")) || p.shape != GAZE_PRIMITIVE_SPHERE) continue;
      ++seen;
      EXPECT_LT((gaze::to_eigen(p.pose.position) - tip).norm(), 1e-9);
   }
   EXPECT_EQ(seen, 1);
}

TEST(HandModel, CouplingRatioOfTheTestHand) {
   const HandModel hand = HandModel::from_json(gaze::test::test_hand_json());
   ASSERT_EQ(hand.joint_count(), 2u);  // j1, j2; j3 is coupled, tip_fixed is fixed
   EXPECT_EQ(hand.joint_name(0), "j1");
   EXPECT_EQ(hand.joint_name(1), "j2");
   const std::vector<double> q = {0.3, 0.8};
   const std::vector<Eigen::Isometry3d> poses = hand.forward_kinematics(kIdentity, q);
   const Eigen::Isometry3d relative = poses[2].inverse() * poses[3];
   const Eigen::Matrix3d expected = Eigen::AngleAxisd(0.4, -Eigen::Vector3d::UnitY()).toRotationMatrix();
   EXPECT_LT((relative.linear() - expected).cwiseAbs().maxCoeff(), 1e-12);
   EXPECT_LT((relative.translation() - Eigen::Vector3d(0.03, 0, 0)).norm(), 1e-12);
   // The fixed tip sits 20 mm along link3's x.
   EXPECT_LT(((poses[3].inverse() * poses[4]).translation() - Eigen::Vector3d(0.02, 0, 0)).norm(), 1e-12);
}

TEST(HandModel, LimitsAreCheckedNamingTheJoint) {
   const HandModel &hand = dlr_hand();
   std::vector<double> q = dlr_joints({});
   EXPECT_NO_THROW(hand.check_joints(q.data(), q.size(), "q"));
   q[4] = hand.upper(4) + 1e-3;  // index_proximal
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"q", "index_proximal", "outside its limits"},
                            [&] { hand.check_joints(q.data(), q.size(), "q"); }));
   q[4] = hand.upper(4) + 1e-7;  // within the tolerance
   EXPECT_NO_THROW(hand.check_joints(q.data(), q.size(), "q"));
   q[4] = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"index_proximal", "not finite"},
                            [&] { hand.check_joints(q.data(), q.size(), "q"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"14 joint values", "15"},
                            [&] { hand.check_joints(q.data(), 14, "q"); }));
   q = dlr_joints({{"little_abduction", -0.5}});
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"joint 12", "little_abduction"},
                            [&] { hand.forward_kinematics(kIdentity, q); }));
}

TEST(HandModel, MalformedDescriptionsAreRefusedNamingTheKey) {
   struct Case {
      const char *what;
      std::function<void(json &)> mutate;
      std::vector<const char *> fragments;
   };
   const double nan = std::numeric_limits<double>::quiet_NaN();
   const std::vector<Case> cases = {
       {"unknown top-level key", [](json &d) { d["colour"] = 1; }, {"colour", "unknown key"}},
       {"unknown joint key", [](json &d) { d["links"][1]["joint"]["damping"] = 0.1; }, {"links[1].joint.damping", "unknown key"}},
       {"wrong type", [](json &d) { d["links"][1]["joint"]["axis"] = "z"; }, {"links[1].joint.axis", "expected an array"}},
       {"wrong element type", [](json &d) { d["links"][2]["joint"]["origin"]["xyz"][1] = "0"; },
        {"links[2].joint.origin.xyz[1]", "expected a number"}},
       {"NaN", [nan](json &d) { d["links"][1]["joint"]["limits"]["lower"] = nan; }, {"links[1].joint.limits.lower", "not finite"}},
       {"lower > upper", [](json &d) { d["links"][1]["joint"]["limits"]["lower"] = 2.0; }, {"links[1].joint.limits", "lower 2 > upper 1"}},
       {"missing limits", [](json &d) { d["links"][1]["joint"].erase("limits"); }, {"links[1].joint.limits", "missing"}},
       {"coupling to an unknown joint", [](json &d) { d["links"][3]["joint"]["coupling"]["joint"] = "j9"; },
        {"links[3].joint.coupling.joint", "no joint is called \"j9\""}},
       {"coupling to a fixed joint", [](json &d) { d["links"][3]["joint"]["coupling"]["joint"] = "tip_fixed"; },
        {"links[3].joint.coupling.joint", "fixed"}},
       {"coupling to itself", [](json &d) { d["links"][3]["joint"]["coupling"]["joint"] = "j3"; },
        {"links[3].joint.coupling.joint", "itself"}},
       {"coupled range outside the limits", [](json &d) { d["links"][3]["joint"]["coupling"]["ratio"] = 5.0; },
        {"links[3].joint.limits", "coupled range"}},
       {"link cycle", [](json &d) { d["links"][1]["parent"] = "tip"; }, {"links[1].parent", "link cycle"}},
       {"unknown parent", [](json &d) { d["links"][2]["parent"] = "nowhere"; }, {"links[2].parent", "nowhere"}},
       {"duplicate link", [](json &d) { d["links"][2]["name"] = "link1"; }, {"links[2].name", "duplicate"}},
       {"duplicate joint", [](json &d) { d["links"][2]["joint"]["name"] = "j1"; }, {"links[2].joint.name", "duplicate"}},
       {"two roots",
        [](json &d) {
           d["links"][1].erase("parent");
           d["links"][1].erase("joint");
        },
        {"links[1].parent", "only one root"}},
       {"joint on the root", [](json &d) { d["links"][0]["joint"] = json::object(); }, {"links[0].joint", "root"}},
       {"unknown shape", [](json &d) { d["links"][1]["collision"][0]["shape"] = "cone"; }, {"links[1].collision[0].shape", "cone"}},
       {"negative radius", [](json &d) { d["links"][1]["collision"][0]["radius"] = -0.01; },
        {"links[1].collision[0].radius", "> 0"}},
       {"size of another shape", [](json &d) { d["links"][4]["collision"][0]["half_length"] = 0.01; },
        {"links[4].collision[0].half_length", "sphere"}},
       {"box extents", [](json &d) { d["links"][0]["collision"][0]["half_extents"] = {0.1, 0.1}; },
        {"links[0].collision[0].half_extents", "3 numbers"}},
       {"zero axis", [](json &d) { d["links"][1]["joint"]["axis"] = {0, 0, 0}; }, {"links[1].joint.axis", "zero"}},
       {"axis on a fixed joint", [](json &d) { d["links"][4]["joint"]["axis"] = {0, 0, 1}; }, {"links[4].joint.axis", "fixed"}},
       {"unknown joint type", [](json &d) { d["links"][1]["joint"]["type"] = "prismatic"; }, {"links[1].joint.type", "prismatic"}},
       {"wrong format", [](json &d) { d["format"] = "urdf"; }, {"format", "urdf"}},
       {"missing links", [](json &d) { d.erase("links"); }, {"links", "missing"}},
       {"inertial mass", [](json &d) { d["links"][0]["inertial"] = {{"mass", 0}, {"diagonal_inertia", {1, 1, 1}}}; },
        {"links[0].inertial.mass", "> 0"}},
       {"comment type", [](json &d) { d["links"][0]["comment"] = 3; }, {"links[0].comment", "string"}},
   };
   ASSERT_NO_THROW(HandModel::from_json(gaze::test::test_hand_json(), "test.json"));
   for (const Case &c : cases) {
      json d = gaze::test::test_hand_json();
      c.mutate(d);
      std::vector<const char *> fragments = c.fragments;
      fragments.insert(fragments.begin(), "test.json");
      ::testing::AssertionResult r = ::testing::AssertionFailure();
      try {
         HandModel::from_json(d, "test.json");
         r = ::testing::AssertionFailure() << "no gaze::Error thrown";
      } catch (const gaze::Error &e) {
         r = ::testing::AssertionSuccess();
         if (e.status() != GAZE_ERROR_CONFIG) r = ::testing::AssertionFailure() << "status " << e.status() << ": " << e.what();
         for (const char *f : fragments)
            if (std::string(e.what()).find(f) == std::string::npos)
               r = ::testing::AssertionFailure() << "message lacks \"" << f << "\": " << e.what();
      }
      EXPECT_TRUE(r) << c.what;
   }
}

TEST(HandModel, LoadReportsUnreadableAndInvalidFiles) {
   EXPECT_TRUE(throws_error(GAZE_ERROR_NOT_FOUND, {"/nonexistent/hand.json"}, [] { HandModel::load("/nonexistent/hand.json"); }));
   const std::string path = ::testing::TempDir() + "gaze_bad_hand.json";
   std::ofstream(path) << "{\"format\": \"gaze.hand/1\",";
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"gaze_bad_hand.json", "not valid JSON"}, [&] { HandModel::load(path); }));
}

TEST(HandModel, PrimitivesAreInTheWorldFrame) {
   const HandModel &hand = dlr_hand();
   const gaze_pose_t wrist = gaze::test::pose_at(0.1, 0.2, 0.3, Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())));
   const std::vector<gaze_primitive_t> prims = hand.primitives(wrist, dlr_joints({}));
   ASSERT_EQ(prims.size(), hand.primitive_count());
   const Eigen::Isometry3d w = gaze::to_isometry(wrist);
   // The index proximal capsule runs from the base 55 mm along the finger (base x), its local z.
   const int link = hand.link_index("index_proximal");
   int seen = 0;
   for (const gaze_primitive_t &p : prims) {
      if (p.link != static_cast<uint32_t>(link)) continue;
      ++seen;
      EXPECT_EQ(p.shape, GAZE_PRIMITIVE_CAPSULE);
      EXPECT_DOUBLE_EQ(p.size[0], 0.01);
      EXPECT_DOUBLE_EQ(p.size[1], 0.0275);
      const Eigen::Isometry3d base = w * base_pose(kBases[1]);
      EXPECT_LT((gaze::to_eigen(p.pose.position) - base * Eigen::Vector3d(0.0275, 0, 0)).norm(), 1e-9);
      const Eigen::Vector3d axis = gaze::rotation_matrix(p.pose.orientation).col(2);
      EXPECT_LT((axis - base.linear().col(0)).norm(), 1e-9);
      EXPECT_GE(p.pose.orientation.w, 0.0);
   }
   EXPECT_EQ(seen, 1);
}

TEST(HandModel, TravelBoundHoldsForRandomMotions) {
   const HandModel &hand = dlr_hand();
   std::mt19937 rng(7);
   std::uniform_real_distribution<double> u(0.0, 1.0);
   std::vector<Eigen::Isometry3d> pa(hand.link_count()), pt(hand.link_count());
   for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> qa(hand.joint_count()), qb(hand.joint_count()), q(hand.joint_count());
      for (size_t j = 0; j < qa.size(); ++j) {
         qa[j] = hand.lower(j) + u(rng) * (hand.upper(j) - hand.lower(j));
         qb[j] = hand.lower(j) + u(rng) * (hand.upper(j) - hand.lower(j));
      }
      const Eigen::Quaterniond ra = Eigen::Quaterniond::UnitRandom(), rb = Eigen::Quaterniond::UnitRandom();
      Eigen::Isometry3d wa = Eigen::Isometry3d::Identity(), wb = Eigen::Isometry3d::Identity();
      wa.linear() = ra.toRotationMatrix();
      wb.linear() = rb.toRotationMatrix();
      wb.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.1;
      const double bound = hand.travel_bound(wa, qa.data(), wb, qb.data());
      // Path length of the far corners of every primitive, by fine sampling.
      std::vector<double> length(hand.primitive_count() * 2, 0.0);
      std::vector<Eigen::Vector3d> last;
      const int steps = 400;
      for (int s = 0; s <= steps; ++s) {
         const double t = static_cast<double>(s) / steps;
         Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
         w.linear() = ra.slerp(t, rb).toRotationMatrix();
         w.translation() = t * wb.translation();
         for (size_t j = 0; j < q.size(); ++j) q[j] = (1 - t) * qa[j] + t * qb[j];
         hand.link_poses(w, q.data(), pt.data());
         std::vector<Eigen::Vector3d> points;
         for (size_t i = 0; i < hand.link_count(); ++i)
            for (const gaze::LinkPrimitive &p : hand.links()[i].collision) {
               const Eigen::Isometry3d pose = pt[i] * p.origin;
               const double reach = p.shape == GAZE_PRIMITIVE_CAPSULE ? p.size[1] + p.size[0] : p.size[0];
               points.push_back(pose * Eigen::Vector3d(0, 0, reach));
               points.push_back(pose * Eigen::Vector3d(0, 0, -reach));
            }
         if (!last.empty())
            for (size_t k = 0; k < points.size(); ++k) length[k] += (points[k] - last[k]).norm();
         last = points;
      }
      const double longest = *std::max_element(length.begin(), length.end());
      EXPECT_LE(longest, bound * (1 + 1e-9)) << "trial " << trial;
      EXPECT_GT(longest, 0.2 * bound) << "trial " << trial << ": the bound should not be absurdly loose";
   }
}

} // namespace
