// Ferrari–Canny ε (core/grasp/grasp_quality.h) and the Qhull wrapper (core/grasp/wrench_hull.h):
// hand-checked wrenches, closure and non-closure on a sphere, ε cross-checked without Qhull (the
// support function of the wrench set, a brute-force facet enumeration), invariances, degenerate and
// bad input.
#include "core/grasp/grasp_quality.h"

#include "core/grasp/wrench_hull.h"
#include "tests/core/test_support.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

namespace {

using gaze::ferrari_canny_epsilon;
using gaze::GraspQualityOptions;
using gaze::test::throws_error;

gaze_contact_t contact(const Eigen::Vector3d &position, const Eigen::Vector3d &outward_normal) {
   gaze_contact_t c{};
   c.weight = 1.0;
   c.position = {position.x(), position.y(), position.z()};
   c.normal = {outward_normal.x(), outward_normal.y(), outward_normal.z()};
   return c;
}

/// Contacts on the unit sphere about `centre` at the given outward directions (normal = direction).
std::vector<gaze_contact_t> on_sphere(const std::vector<Eigen::Vector3d> &directions,
                                      const Eigen::Vector3d &centre = Eigen::Vector3d::Zero(), double radius = 1.0) {
   std::vector<gaze_contact_t> out;
   for (const Eigen::Vector3d &d : directions) out.push_back(contact(centre + radius * d.normalized(), d.normalized()));
   return out;
}

/// The vertex directions of a regular tetrahedron; each is also the outward normal of the face
/// opposite the others' centroid, so these are the face normals of the dual tetrahedron.
std::vector<Eigen::Vector3d> tetrahedron() {
   return {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(-1, 1, -1), Eigen::Vector3d(-1, -1, 1)};
}

/// Support function of the wrench set, h(u) = max_i u·w_i for unit u: for a polytope holding the
/// origin, ε = min over unit u of h(u), computed here without Qhull.
double support(const std::vector<double> &w, const double *u) {
   double norm = 0;
   for (int k = 0; k < 6; ++k) norm += u[k] * u[k];
   norm = std::sqrt(norm);
   double best = -std::numeric_limits<double>::infinity();
   for (size_t i = 0; i + 6 <= w.size(); i += 6) {
      double dot = 0;
      for (int k = 0; k < 6; ++k) dot += w[i + k] * u[k] / norm;
      best = std::max(best, dot);
   }
   return best;
}

/// min over the supporting hyperplanes through 6 affinely independent wrenches of the origin's
/// signed distance (positive inside): the facet margin by enumeration, without Qhull.
double brute_force_margin(const std::vector<double> &w) {
   const int n = static_cast<int>(w.size() / 6);
   const auto point = [&](int i) { return Eigen::Map<const Eigen::Matrix<double, 6, 1>>(&w[6 * i]); };
   double best = std::numeric_limits<double>::infinity();
   std::vector<int> pick = {0, 1, 2, 3, 4, 5};
   while (true) {
      Eigen::Matrix<double, 6, 5> edges;
      for (int k = 1; k < 6; ++k) edges.col(k - 1) = point(pick[k]) - point(pick[0]);
      Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 6, 5>> qr(edges);
      qr.setThreshold(1e-9);
      if (qr.rank() == 5) {
         // The last column of Q is orthogonal to the five edge vectors: the hyperplane's normal.
         const Eigen::Matrix<double, 6, 1> a = qr.householderQ() * Eigen::Matrix<double, 6, 1>::Unit(5);
         const double b = a.dot(point(pick[0]));
         double above = -std::numeric_limits<double>::infinity(), below = std::numeric_limits<double>::infinity();
         for (int i = 0; i < n; ++i) {
            const double s = a.dot(point(i)) - b;
            above = std::max(above, s);
            below = std::min(below, s);
         }
         if (above <= 1e-12) best = std::min(best, b);        // all on a·x ≤ b: outward normal a
         else if (below >= -1e-12) best = std::min(best, -b); // all on a·x ≥ b: outward normal −a
      }
      int k = 5;  // next 6-subset in lexicographic order
      while (k >= 0 && pick[k] == n - 6 + k) --k;
      if (k < 0) break;
      ++pick[k];
      for (int j = k + 1; j < 6; ++j) pick[j] = pick[j - 1] + 1;
   }
   return best;
}

TEST(FerrariCanny, EdgeWrenchesMatchHandComputedValues) {
   // Contact at +x with outward normal +x, λ = 1: f = (−1, μ t), τ = p × f = (0, −f_z, f_y).
   const auto w = gaze::contact_wrenches({contact({1, 0, 0}, {1, 0, 0})}, Eigen::Vector3d::Zero(), 0.5, 8, 1.0);
   ASSERT_EQ(w.size(), 8u * 6u);
   for (size_t j = 0; j < 8; ++j) {
      const double *e = &w[6 * j];
      EXPECT_DOUBLE_EQ(e[0], -1.0);
      EXPECT_NEAR(std::hypot(e[1], e[2]), 0.5, 1e-15);
      EXPECT_NEAR(e[3], 0.0, 1e-15);
      EXPECT_NEAR(e[4], -e[2], 1e-15);
      EXPECT_NEAR(e[5], e[1], 1e-15);
   }
   // Consecutive edges are 45° apart about the normal.
   const double cosine = (w[1] * w[7] + w[2] * w[8]) / 0.25;
   EXPECT_NEAR(cosine, std::cos(M_PI / 4), 1e-12);
   // λ scales the torque part only.
   const auto w2 = gaze::contact_wrenches({contact({1, 0, 0}, {1, 0, 0})}, Eigen::Vector3d::Zero(), 0.5, 8, 2.0);
   EXPECT_DOUBLE_EQ(w2[4], 2 * w[4]);
   EXPECT_DOUBLE_EQ(w2[1], w[1]);
}

TEST(FerrariCanny, AntipodalPointContactsCannotResistTorqueAboutTheirAxis) {
   // Two point contacts with friction on a sphere: every force passes through the x axis's line
   // p_i, so p × f has no x component whatever μ: 5 dimensions, ε = 0.
   for (double mu : {0.3, 0.5, 1.0}) {
      GraspQualityOptions o;
      o.friction = mu;
      const auto q = ferrari_canny_epsilon(on_sphere({{1, 0, 0}, {-1, 0, 0}}), Eigen::Vector3d::Zero(), o);
      EXPECT_EQ(q.epsilon, 0.0);
      EXPECT_FALSE(q.force_closure);
      EXPECT_EQ(q.wrench_rank, 5);
      EXPECT_NE(q.reason.find("span 5 of 6"), std::string::npos) << q.reason;
   }
}

TEST(FerrariCanny, FrictionlessContactsOnASphereHaveNoTorque) {
   GraspQualityOptions o;
   o.friction = 0.0;
   const auto q = ferrari_canny_epsilon(on_sphere(tetrahedron()), Eigen::Vector3d::Zero(), o);
   EXPECT_EQ(q.epsilon, 0.0);
   EXPECT_EQ(q.wrench_rank, 3);
   EXPECT_FALSE(q.reason.empty());
}

TEST(FerrariCanny, TetrahedronContactsAreInForceClosureWithTheSupportFunctionMinimum) {
   const auto contacts = on_sphere(tetrahedron());
   const auto q = ferrari_canny_epsilon(contacts, Eigen::Vector3d::Zero());
   ASSERT_TRUE(q.force_closure) << q.reason;
   EXPECT_TRUE(q.reason.empty());
   EXPECT_EQ(q.wrench_rank, 6);
   EXPECT_EQ(q.wrench_count, 32u);
   EXPECT_DOUBLE_EQ(q.torque_scale, 1.0);
   EXPECT_GT(q.epsilon, 0.01);
   EXPECT_LT(q.epsilon, 1.0);  // no wrench is longer than sqrt(1 + μ²)·sqrt(2); the ball is far smaller

   const auto w = gaze::contact_wrenches(contacts, Eigen::Vector3d::Zero(), 0.5, 8, q.torque_scale);
   // The nearest facet's plane touches the wrench set at distance ε: h(u*) = ε.
   EXPECT_NEAR(support(w, q.weakest_wrench.data()), q.epsilon, 1e-9);
   // No direction has a smaller support: 20000 random directions.
   std::mt19937 rng(7);
   std::normal_distribution<double> normal;
   double sampled = std::numeric_limits<double>::infinity();
   for (int s = 0; s < 20000; ++s) {
      std::array<double, 6> u;
      for (double &c : u) c = normal(rng);
      const double h = support(w, u.data());
      EXPECT_GE(h, q.epsilon - 1e-12);
      sampled = std::min(sampled, h);
   }
   EXPECT_LT(sampled, 1.2 * q.epsilon);
}

TEST(FerrariCanny, MarginEqualsABruteForceFacetEnumeration) {
   // Tetrahedron grasps and random grasps, in and out of force closure, with 4- and 6-edge cones.
   std::mt19937 rng(13);
   std::normal_distribution<double> normal;
   std::vector<std::vector<gaze_contact_t>> grasps = {
       on_sphere(tetrahedron()), on_sphere({{0.3, 0, 1}, {-0.3, 0, 1}, {0, 0.3, 1}, {0, -0.3, 1}})};
   for (int g = 0; g < 6; ++g) {
      std::vector<Eigen::Vector3d> d;
      for (int i = 0; i < 3 + g % 2; ++i) d.emplace_back(normal(rng), normal(rng), normal(rng));
      grasps.push_back(on_sphere(d));
   }
   int closures = 0, open = 0;
   for (int edges : {4, 6}) {
      for (const auto &g : grasps) {
         if (edges == 6 && g.size() > 3) continue;  // C(24, 6) subsets at most
         GraspQualityOptions o;
         o.cone_edges = edges;
         const auto q = ferrari_canny_epsilon(g, Eigen::Vector3d::Zero(), o);
         ASSERT_EQ(q.wrench_rank, 6);
         const auto w = gaze::contact_wrenches(g, Eigen::Vector3d::Zero(), o.friction, edges, q.torque_scale);
         const double brute = brute_force_margin(w);
         EXPECT_NEAR(q.facet_margin, brute, 1e-9) << g.size() << " contacts, " << edges << " edges";
         EXPECT_EQ(q.force_closure, brute > gaze::kForceClosureTolerance);
         (q.force_closure ? closures : open)++;
      }
   }
   EXPECT_GT(closures, 1);
   EXPECT_GT(open, 1);
}

TEST(FerrariCanny, EpsilonGrowsWithFriction) {
   double previous = 0.0;
   for (double mu : {0.2, 0.35, 0.5, 0.8, 1.2}) {
      GraspQualityOptions o;
      o.friction = mu;
      const auto q = ferrari_canny_epsilon(on_sphere(tetrahedron()), Eigen::Vector3d::Zero(), o);
      ASSERT_TRUE(q.force_closure) << "mu " << mu << ": " << q.reason;
      EXPECT_GT(q.epsilon, previous) << "mu " << mu;
      previous = q.epsilon;
   }
}

TEST(FerrariCanny, TranslationAndUniformScalingLeaveEpsilonUnchanged) {
   const auto base = ferrari_canny_epsilon(on_sphere(tetrahedron()), Eigen::Vector3d::Zero());
   const Eigen::Vector3d centre(0.4, -1.3, 0.75);
   const auto moved = ferrari_canny_epsilon(on_sphere(tetrahedron(), centre), centre);
   EXPECT_NEAR(moved.epsilon, base.epsilon, 1e-12);
   // With the default λ = 1 / max |p − c| a grasp of a 3 cm sphere rates as one of a 1 m sphere…
   const auto small = ferrari_canny_epsilon(on_sphere(tetrahedron(), centre, 0.03), centre);
   EXPECT_NEAR(small.epsilon, base.epsilon, 1e-12);
   EXPECT_NEAR(small.torque_scale, 1 / 0.03, 1e-9);
   // …with a fixed λ it does not: Ferrari–Canny is not scale invariant by itself.
   GraspQualityOptions fixed;
   fixed.torque_scale = 1.0;
   const auto small_fixed = ferrari_canny_epsilon(on_sphere(tetrahedron(), centre, 0.03), centre, fixed);
   EXPECT_LT(small_fixed.epsilon, 0.5 * base.epsilon);
}

TEST(FerrariCanny, RotationChangesEpsilonOnlyWithinThePolygonalConeBounds) {
   // The cone polygon's phase about each normal follows the tangent basis, which does not rotate
   // with the grasp. Every phase of an inscribed m-gon lies between the cones of μ cos(π/m) and μ, so
   // ε(rotated, μ) ∈ [ε(μ cos(π/m)), ε(μ / cos(π/m))] of the unrotated grasp.
   const double mu = 0.5, shrink = std::cos(M_PI / 8);
   GraspQualityOptions low, high;
   low.friction = mu * shrink;
   high.friction = mu / shrink;
   const double lower = ferrari_canny_epsilon(on_sphere(tetrahedron()), Eigen::Vector3d::Zero(), low).epsilon;
   const double upper = ferrari_canny_epsilon(on_sphere(tetrahedron()), Eigen::Vector3d::Zero(), high).epsilon;
   std::mt19937 rng(3);
   std::normal_distribution<double> normal;
   for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Quaterniond r = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      std::vector<Eigen::Vector3d> directions;
      for (const auto &d : tetrahedron()) directions.push_back(r * d);
      const Eigen::Vector3d centre(normal(rng), normal(rng), normal(rng));
      const auto q = ferrari_canny_epsilon(on_sphere(directions, centre), centre);
      ASSERT_TRUE(q.force_closure) << q.reason;
      EXPECT_GE(q.epsilon, lower - 1e-12);
      EXPECT_LE(q.epsilon, upper + 1e-12);
   }
}

TEST(FerrariCanny, ContactsOnOneSideAreNotInForceClosure) {
   // Four contacts on the upper cap: the hull spans 6 dimensions but no force pushes up.
   const auto q = ferrari_canny_epsilon(
       on_sphere({{0.3, 0, 1}, {-0.3, 0, 1}, {0, 0.3, 1}, {0, -0.3, 1}}), Eigen::Vector3d::Zero());
   EXPECT_EQ(q.wrench_rank, 6);
   EXPECT_EQ(q.epsilon, 0.0);
   EXPECT_FALSE(q.force_closure);
   EXPECT_LT(q.facet_margin, 0.0);
   EXPECT_NE(q.reason.find("not strictly inside"), std::string::npos) << q.reason;
}

TEST(FerrariCanny, TooFewContactsGiveZeroWithAReason) {
   for (size_t n : {0u, 1u}) {
      std::vector<gaze_contact_t> contacts;
      if (n) contacts.push_back(contact({1, 0, 0}, {1, 0, 0}));
      const auto q = ferrari_canny_epsilon(contacts, Eigen::Vector3d::Zero());
      EXPECT_EQ(q.epsilon, 0.0);
      EXPECT_NE(q.reason.find("at least 2"), std::string::npos) << q.reason;
   }
   const auto at_centre = ferrari_canny_epsilon({contact({0, 0, 0}, {1, 0, 0}), contact({0, 0, 0}, {-1, 0, 0})},
                                                Eigen::Vector3d::Zero());
   EXPECT_EQ(at_centre.epsilon, 0.0);
   EXPECT_NE(at_centre.reason.find("reference point"), std::string::npos) << at_centre.reason;
}

TEST(FerrariCanny, BadInputIsRefusedNamingTheField) {
   const double nan = std::numeric_limits<double>::quiet_NaN();
   auto contacts = on_sphere(tetrahedron());
   contacts[2].position.y = nan;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contacts[2].position", "not finite"},
                            [&] { ferrari_canny_epsilon(contacts, Eigen::Vector3d::Zero()); }));
   contacts = on_sphere(tetrahedron());
   contacts[1].normal = {0, 0, 0};
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contacts[1].normal", "zero"},
                            [&] { ferrari_canny_epsilon(contacts, Eigen::Vector3d::Zero()); }));
   contacts[1].normal = {nan, 0, 1};
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contacts[1].normal"},
                            [&] { ferrari_canny_epsilon(contacts, Eigen::Vector3d::Zero()); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"reference"},
                            [&] { ferrari_canny_epsilon(on_sphere(tetrahedron()), Eigen::Vector3d(nan, 0, 0)); }));
   GraspQualityOptions o;
   o.friction = -0.1;
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"friction"},
                            [&] { ferrari_canny_epsilon(on_sphere(tetrahedron()), Eigen::Vector3d::Zero(), o); }));
   o = {};
   o.cone_edges = 2;
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"cone_edges"},
                            [&] { ferrari_canny_epsilon(on_sphere(tetrahedron()), Eigen::Vector3d::Zero(), o); }));
   o = {};
   o.torque_scale = nan;
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"torque_scale"},
                            [&] { ferrari_canny_epsilon(on_sphere(tetrahedron()), Eigen::Vector3d::Zero(), o); }));
}

TEST(FerrariCanny, NonUnitNormalsAreNormalised) {
   auto contacts = on_sphere(tetrahedron());
   const auto unit = ferrari_canny_epsilon(contacts, Eigen::Vector3d::Zero());
   for (auto &c : contacts) c.normal = {3 * c.normal.x, 3 * c.normal.y, 3 * c.normal.z};
   EXPECT_DOUBLE_EQ(ferrari_canny_epsilon(contacts, Eigen::Vector3d::Zero()).epsilon, unit.epsilon);
}

TEST(FerrariCanny, ConcurrentCallsAgreeWithSerialOnes) {
   std::vector<std::vector<gaze_contact_t>> grasps;
   std::mt19937 rng(11);
   std::normal_distribution<double> normal;
   for (int g = 0; g < 16; ++g) {
      std::vector<Eigen::Vector3d> d;
      for (int i = 0; i < 4; ++i) d.emplace_back(normal(rng), normal(rng), normal(rng));
      grasps.push_back(on_sphere(d));
   }
   std::vector<double> serial, parallel(grasps.size());
   for (const auto &g : grasps) serial.push_back(ferrari_canny_epsilon(g, Eigen::Vector3d::Zero()).epsilon);
   std::vector<std::thread> threads;
   for (int t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
         for (size_t g = t; g < grasps.size(); g += 4)
            parallel[g] = ferrari_canny_epsilon(grasps[g], Eigen::Vector3d::Zero()).epsilon;
      });
   for (auto &t : threads) t.join();
   EXPECT_EQ(parallel, serial);
   EXPECT_GT(*std::max_element(serial.begin(), serial.end()), 0.0);
}

TEST(ObjectTorqueScale, IsTheReciprocalLargestDistanceOverFinitePoints) {
   const float nan = std::numeric_limits<float>::quiet_NaN();
   const float xyz[] = {1, 0, 0, 0, 2, 0, nan, 0, 0, 0, 0, -0.5f};
   EXPECT_DOUBLE_EQ(gaze::object_torque_scale(xyz, 4, Eigen::Vector3d::Zero()), 0.5);
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"no finite point"},
                            [&] { gaze::object_torque_scale(xyz + 6, 1, Eigen::Vector3d::Zero()); }));
}

TEST(WrenchHull, QhullFailuresComeBackAsResultsWithoutOutput) {
   // Points on a 5-d hyperplane of R^6 (last coordinate 0): Qhull's initial simplex is flat.
   std::mt19937 rng(5);
   std::uniform_real_distribution<double> uniform(-1, 1);
   std::vector<double> flat;
   for (int i = 0; i < 40; ++i)
      for (int k = 0; k < 6; ++k) flat.push_back(k == 5 ? 0.0 : uniform(rng));
   testing::internal::CaptureStderr();
   testing::internal::CaptureStdout();
   const auto r = gaze::hull_origin_margin(flat, 6);
   const auto few = gaze::hull_origin_margin(std::vector<double>(flat.begin(), flat.begin() + 18), 6);
   const auto odd = gaze::hull_origin_margin(std::vector<double>(7, 0.0), 6);
   EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
   EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
   EXPECT_FALSE(r.built);
   EXPECT_NE(r.qhull_code, 0);
   EXPECT_NE(r.error.find("QH"), std::string::npos) << r.error;
   EXPECT_FALSE(few.built);
   EXPECT_FALSE(few.error.empty());
   EXPECT_FALSE(odd.built);
   EXPECT_NE(odd.error.find("multiple"), std::string::npos) << odd.error;
}

TEST(WrenchHull, AnUnmergedPrecisionFailureFallsBackToMerging) {
   // Contacts at ±x, ±y on a sphere with 6-edge cones: many coplanar wrenches, on which the
   // unmerged pass reports a precision error; the merged pass agrees with the enumeration.
   const auto w = gaze::contact_wrenches(on_sphere({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}}),
                                         Eigen::Vector3d::Zero(), 0.5, 6, 1.0);
   testing::internal::CaptureStderr();
   const auto r = gaze::hull_origin_margin(w, 6);
   EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
   ASSERT_TRUE(r.built) << r.error;
   EXPECT_TRUE(r.merged);
   EXPECT_NEAR(r.margin, brute_force_margin(w), 1e-9);
   EXPECT_GT(r.margin, 0.0);
   // The tetrahedron's wrenches need no merging.
   const auto t = gaze::hull_origin_margin(
       gaze::contact_wrenches(on_sphere(tetrahedron()), Eigen::Vector3d::Zero(), 0.5, 8, 1.0), 6);
   ASSERT_TRUE(t.built) << t.error;
   EXPECT_FALSE(t.merged);
}

TEST(WrenchHull, CubeAboutTheOriginHasMarginOne) {
   // The 64 corners of [−1, 1]^6: 12 facets at distance 1 (more when Qhull leaves them triangulated).
   std::vector<double> cube;
   for (int corner = 0; corner < 64; ++corner)
      for (int k = 0; k < 6; ++k) cube.push_back((corner >> k) & 1 ? 1.0 : -1.0);
   const auto r = gaze::hull_origin_margin(cube, 6);
   ASSERT_TRUE(r.built) << r.error;
   EXPECT_NEAR(r.margin, 1.0, 1e-12);
   EXPECT_GE(r.facet_count, 12u);
   // Shifted by 0.25 along axis 2: the nearest facet is x_2 = 1 at 0.75, outward normal +e_2.
   for (size_t i = 2; i < cube.size(); i += 6) cube[i] -= 0.25;
   const auto shifted = gaze::hull_origin_margin(cube, 6);
   ASSERT_TRUE(shifted.built) << shifted.error;
   EXPECT_NEAR(shifted.margin, 0.75, 1e-12);
   EXPECT_NEAR(shifted.nearest_normal[2], 1.0, 1e-12);
}

} // namespace
