#include "core/views/view_set.h"

#include "core/common/pose_check.h"
#include "core/test_support.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace gaze {
namespace {

constexpr double kPi = 3.14159265358979323846;
double degrees(double radians) { return radians * 180.0 / kPi; }

/// Angle between the optical axis of `pose` and the ray from its position to `target`.
double pointing_error(const gaze_pose_t &pose, const gaze_vec3_t &target) {
   const Eigen::Vector3d to_target = (to_eigen(target) - to_eigen(pose.position)).normalized();
   const Eigen::Vector3d axis = optical_axis(pose);
   return std::atan2(axis.cross(to_target).norm(), axis.dot(to_target));
}

/// Expects R(q) to be a right-handed orthonormal frame and q to be unit.
::testing::AssertionResult proper_frame(const gaze_pose_t &pose) {
   const gaze_quat_t &q = pose.orientation;
   const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
   if (std::fabs(norm - 1.0) > 1e-12) return ::testing::AssertionFailure() << "|q| = " << norm;
   const Eigen::Matrix3d r = rotation_matrix(q);
   const double orthogonality = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
   if (orthogonality > 1e-12) return ::testing::AssertionFailure() << "|RᵀR − I| = " << orthogonality;
   if (std::fabs(r.determinant() - 1.0) > 1e-12) return ::testing::AssertionFailure() << "det = " << r.determinant();
   if ((r.col(0).cross(r.col(1)) - r.col(2)).norm() > 1e-12) return ::testing::AssertionFailure() << "x × y ≠ z";
   if (!r.allFinite()) return ::testing::AssertionFailure() << "not finite";
   return ::testing::AssertionSuccess();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_pose_bits(const gaze_pose_t &a, const gaze_pose_t &b) {
   return same_bits(a.position.x, b.position.x) && same_bits(a.position.y, b.position.y) &&
          same_bits(a.position.z, b.position.z) && same_bits(a.orientation.x, b.orientation.x) &&
          same_bits(a.orientation.y, b.orientation.y) && same_bits(a.orientation.z, b.orientation.z) &&
          same_bits(a.orientation.w, b.orientation.w);
}

/// Deterministic quaternions spread over SO(3) (no RNG state shared with other tests).
gaze_quat_t test_quaternion(int i) {
   const double a = std::sin(1.3 * i + 0.1), b = std::cos(0.7 * i + 0.4), c = std::sin(2.9 * i + 1.7),
                d = std::cos(1.9 * i + 2.3);
   const double n = std::sqrt(a * a + b * b + c * c + d * d);
   return {a / n, b / n, c / n, d / n};
}

// ---- Quaternions and frames ---------------------------------------------------------------------

TEST(CameraFrame, RotationMatrixOfKnownQuaternions) {
   EXPECT_TRUE(rotation_matrix({0, 0, 0, 1}).isApprox(Eigen::Matrix3d::Identity(), 1e-15));
   // 90° about world z, stored x, y, z, w: x → y.
   const double h = std::sqrt(0.5);
   const Eigen::Matrix3d r = rotation_matrix({0, 0, h, h});
   EXPECT_TRUE((r * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-15));
   // Slightly off-unit quaternions (within check_pose's tolerance) still give a rotation.
   EXPECT_NEAR(rotation_matrix({0, 0, 0, 1.0005}).determinant(), 1.0, 1e-12);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"zero"}, [] { rotation_matrix({0, 0, 0, 0}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"not finite"},
                                  [] { rotation_matrix({std::nan(""), 0, 0, 1}); }));
}

TEST(CameraFrame, QuaternionRoundTripThroughTheMatrix) {
   for (int i = 0; i < 500; ++i) {
      const gaze_quat_t q = canonical_quaternion(test_quaternion(i));
      EXPECT_GE(q.w, 0.0);
      const gaze_quat_t back = quaternion_from_rotation(rotation_matrix(q));
      EXPECT_NEAR(back.x, q.x, 1e-12) << i;
      EXPECT_NEAR(back.y, q.y, 1e-12) << i;
      EXPECT_NEAR(back.z, q.z, 1e-12) << i;
      EXPECT_NEAR(back.w, q.w, 1e-12) << i;
      // −q is the same rotation and comes back as the canonical +q.
      const gaze_quat_t back_negated = quaternion_from_rotation(rotation_matrix({-q.x, -q.y, -q.z, -q.w}));
      EXPECT_NEAR(back_negated.w, q.w, 1e-12) << i;
      EXPECT_TRUE(rotation_matrix(back).isApprox(rotation_matrix(q), 1e-12)) << i;
   }
   // 180° turns (w = 0): the first non-zero of x, y, z is made positive.
   const gaze_quat_t half_turn = quaternion_from_rotation(Eigen::Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal()));
   EXPECT_NEAR(half_turn.w, 0.0, 1e-15);
   EXPECT_NEAR(half_turn.x, 1.0, 1e-15);
   EXPECT_EQ(canonical_quaternion({0, -1, 0, 0}).y, 1.0);
}

TEST(CameraFrame, QuaternionFromRotationRefusesNonRotations) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"not orthonormal"},
                                  [] { quaternion_from_rotation(2.0 * Eigen::Matrix3d::Identity()); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"reflection"}, [] {
      quaternion_from_rotation(Eigen::Matrix3d(Eigen::Vector3d(1, 1, -1).asDiagonal()));
   }));
   Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
   bad(1, 2) = std::numeric_limits<double>::infinity();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"not finite"}, [&] { quaternion_from_rotation(bad); }));
}

TEST(CameraFrame, LookAtPointsTheOpticalAxisAndKeepsTheImageUpright) {
   const gaze_vec3_t target = {0.1, -0.2, 0.1};
   for (const gaze_vec3_t eye : {gaze_vec3_t{0.6, 0, 0.4}, gaze_vec3_t{-0.3, 0.3, 0.2}, gaze_vec3_t{0.1, -0.2, 0.9},
                                 gaze_vec3_t{0.1, -0.2, -0.5}, gaze_vec3_t{0.1 + 1e-9, -0.2, 0.8},
                                 gaze_vec3_t{2, 2, 0.1}}) {
      const gaze_pose_t pose = look_at(eye, target);
      EXPECT_TRUE(proper_frame(pose));
      EXPECT_LT(pointing_error(pose, target), 1e-9);
      EXPECT_EQ(pose.position.x, eye.x);
      const Eigen::Matrix3d r = rotation_matrix(pose.orientation);
      // x (image right) is horizontal whenever the axis is not vertical; y then points down.
      const Eigen::Vector3d axis = r.col(2);
      if (std::hypot(axis.x(), axis.y()) > 1e-3) {
         EXPECT_NEAR(r(2, 0), 0.0, 1e-12);
         EXPECT_LE(r(2, 1), 0.0);
      }
   }
   // Horizontal view along +x: right is world −y, down is world −z.
   const Eigen::Matrix3d r = rotation_matrix(look_at({0, 0, 0}, {1, 0, 0}).orientation);
   EXPECT_TRUE(r.col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-15));
   EXPECT_TRUE(r.col(1).isApprox(-Eigen::Vector3d::UnitZ(), 1e-15));
}

TEST(CameraFrame, LookAtStraightDownOrUpHasNoNaN) {
   const gaze_pose_t down = look_at({0, 0, 0.6}, {0, 0, 0.1});
   EXPECT_TRUE(proper_frame(down));
   const Eigen::Matrix3d r = rotation_matrix(down.orientation);
   EXPECT_TRUE(r.col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-15));
   // The documented fallback: the image's up (−y) is world +x.
   EXPECT_TRUE((-r.col(1)).isApprox(Eigen::Vector3d::UnitX(), 1e-15));
   const gaze_pose_t up = look_at({0, 0, -0.6}, {0, 0, 0.1});
   EXPECT_TRUE(proper_frame(up));
   EXPECT_LT(pointing_error(up, {0, 0, 0.1}), 1e-12);
   // A custom hint, and the fallback for an axis along it.
   const gaze_pose_t side = look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0});
   EXPECT_TRUE(proper_frame(side));
   EXPECT_LT(rotation_matrix(side.orientation)(1, 1), 0.0);  // y ≈ −hint
   EXPECT_TRUE(proper_frame(look_at({0, 0, 0}, {0, 3, 0}, {0, 1, 0})));
}

TEST(CameraFrame, LookAtRefusesDegenerateArguments) {
   const double nan = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"eye and target coincide"},
                                  [] { look_at({1, 2, 3}, {1, 2, 3}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"eye", "not finite"}, [&] { look_at({nan, 0, 0}, {0, 0, 0}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"target", "not finite"}, [&] { look_at({1, 0, 0}, {0, nan, 0}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"up_hint is zero"}, [] { look_at({1, 0, 0}, {0, 0, 0}, {0, 0, 0}); }));
}

// ---- The hemisphere layout ----------------------------------------------------------------------

TEST(HemisphereViews, DefaultIsThirtyFourDistinctViewsAtTheCentre) {
   const HemisphereParameters p;
   const ViewSet set = hemisphere_views();
   ASSERT_EQ(set.size(), 34u);
   for (size_t i = 0; i < set.size(); ++i) {
      const gaze_view_t &v = set[i];
      EXPECT_EQ(v.index, i);
      EXPECT_EQ(v.reserved, 0u);
      EXPECT_TRUE(proper_frame(v.pose)) << i;
      EXPECT_LT(pointing_error(v.pose, p.centre), 1e-9) << i;
      // Image y has a downward world component: the picture is upright.
      EXPECT_LT(rotation_matrix(v.pose.orientation)(2, 1), -0.1) << i;
      EXPECT_NO_THROW(check_pose(v.pose, "view"));
      for (size_t j = 0; j < i; ++j) {
         const Eigen::Vector3d a = to_eigen(v.pose.position), b = to_eigen(set[j].pose.position);
         EXPECT_GT((a - b).norm(), 0.05) << i << " " << j;
      }
   }
}

TEST(HemisphereViews, RadiiAndElevationsAreAsConfigured) {
   const HemisphereParameters p;
   const ViewSet set = hemisphere_views(p);
   const double s_min = std::sin(20.0 * kPi / 180), s_max = std::sin(80.0 * kPi / 180);
   for (size_t shell = 0; shell < 2; ++shell) {
      std::vector<bool> level_used(17, false);
      for (size_t i = 0; i < 17; ++i) {
         const gaze_view_t &v = set[shell * 17 + i];
         const Eigen::Vector3d offset = to_eigen(v.pose.position) - to_eigen(p.centre);
         EXPECT_NEAR(offset.norm(), p.radii[shell], 1e-12);
         const double elevation = degrees(std::asin(offset.z() / offset.norm()));
         EXPECT_GT(elevation, 20.0);
         EXPECT_LT(elevation, 80.0);
         // Equal-area levels: (sin e − sin e_min) / (sin e_max − sin e_min) = (k + ½)/17, each once.
         const double level = (offset.z() / offset.norm() - s_min) / (s_max - s_min) * 17 - 0.5;
         const long k = std::lround(level);
         EXPECT_NEAR(level, static_cast<double>(k), 1e-9);
         ASSERT_TRUE(k >= 0 && k < 17);
         EXPECT_FALSE(level_used[static_cast<size_t>(k)]);
         level_used[static_cast<size_t>(k)] = true;
         // The listing starts at the spiral's middle point and goes up.
         EXPECT_EQ(static_cast<size_t>(k), (8 + i) % 17);
      }
   }
}

TEST(HemisphereViews, ViewZeroIsTheMiddleOfTheInnerShellAtAzimuthZero) {
   const ViewSet set = hemisphere_views();
   const Eigen::Vector3d offset = to_eigen(set[0].pose.position) - Eigen::Vector3d(0, 0, 0.1);
   EXPECT_NEAR(offset.norm(), 0.45, 1e-12);
   EXPECT_NEAR(std::atan2(offset.y(), offset.x()), 0.0, 1e-12);
   EXPECT_NEAR(degrees(std::asin(offset.z() / 0.45)), 41.56, 0.01);
   // The outer shell's middle point is turned by the 180° offset.
   const Eigen::Vector3d outer = to_eigen(set[17].pose.position) - Eigen::Vector3d(0, 0, 0.1);
   EXPECT_NEAR(std::fabs(std::atan2(outer.y(), outer.x())), kPi, 1e-12);
}

TEST(HemisphereViews, DirectionsAreRoughlyEvenlySpaced) {
   const ViewSet set = hemisphere_views();
   const Eigen::Vector3d centre(0, 0, 0.1);
   auto direction = [&](size_t i) { return (to_eigen(set[i].pose.position) - centre).normalized(); };
   double within = kPi, across = kPi;
   for (size_t i = 0; i < 34; ++i)
      for (size_t j = 0; j < i; ++j) {
         const double angle = std::acos(std::clamp(direction(i).dot(direction(j)), -1.0, 1.0));
         (i / 17 == j / 17 ? within : across) = std::min(i / 17 == j / 17 ? within : across, angle);
      }
   // Measured on the defaults: 25.1° within a shell, 13.2° between the shells.
   EXPECT_GT(degrees(within), 25.0);
   EXPECT_GT(degrees(across), 13.0);
}

TEST(HemisphereViews, OtherLayouts) {
   HemisphereParameters p;
   p.centre = {0.3, -0.1, 0.05};
   p.radii = {0.5, 0.6, 0.8};
   p.counts = {1, 5, 9};
   p.elevation_min_deg = 30;
   p.elevation_max_deg = 30;
   const ViewSet set = hemisphere_views(p);
   ASSERT_EQ(set.size(), 15u);
   for (const gaze_view_t &v : set.views()) {
      const Eigen::Vector3d offset = to_eigen(v.pose.position) - to_eigen(p.centre);
      EXPECT_NEAR(degrees(std::asin(offset.z() / offset.norm())), 30.0, 1e-9);
      EXPECT_LT(pointing_error(v.pose, p.centre), 1e-9);
   }
   // A ring at the zenith: every view straight down, no NaN.
   p.elevation_min_deg = p.elevation_max_deg = 90;
   const ViewSet zenith = hemisphere_views(p);
   for (const gaze_view_t &v : zenith.views()) EXPECT_TRUE(proper_frame(v.pose));
}

TEST(HemisphereViews, ParametersRefuseBadFieldsNamingThem) {
   auto refused = [](void (*edit)(HemisphereParameters &), std::initializer_list<const char *> fragments) {
      HemisphereParameters p;
      edit(p);
      return test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, fragments, [&] { hemisphere_views(p); });
   };
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.radii = {}; p.counts = {}; }, {"hemisphere.radii", "empty"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.counts = {17}; }, {"hemisphere.radii has 2", "hemisphere.counts has 1"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.radii[1] = -0.65; }, {"hemisphere.radii[1]", "positive"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.counts[0] = 0; }, {"hemisphere.counts[0]"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.counts = {600000, 600000}; }, {"limit"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.elevation_max_deg = 95; }, {"hemisphere.elevation_max_deg", "[0, 90]"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.elevation_min_deg = -5; }, {"hemisphere.elevation_min_deg"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.elevation_min_deg = 85; }, {"elevation_min_deg = 85 exceeds"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.azimuth_deg = std::nan(""); }, {"hemisphere.azimuth_deg"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.shell_azimuth_offset_deg = INFINITY; }, {"shell_azimuth_offset_deg"}));
   EXPECT_TRUE(refused([](HemisphereParameters &p) { p.centre.z = std::nan(""); }, {"hemisphere.centre"}));
}

TEST(HemisphereViews, ParametersFromJson) {
   const HemisphereParameters defaults = hemisphere_parameters_from_json(nlohmann::json::object());
   EXPECT_EQ(defaults.radii, (std::vector<double>{0.45, 0.65}));
   EXPECT_EQ(defaults.counts, (std::vector<uint32_t>{17, 17}));
   const HemisphereParameters p = hemisphere_parameters_from_json(nlohmann::json::parse(
       R"({"centre": [0.1, 0.2, 0.3], "radii": [0.5], "counts": [12], "elevation_min_deg": 10,
           "elevation_max_deg": 70, "azimuth_deg": 45, "shell_azimuth_offset_deg": 90})"));
   EXPECT_EQ(p.centre.y, 0.2);
   EXPECT_EQ(p.counts, (std::vector<uint32_t>{12}));
   EXPECT_EQ(p.elevation_max_deg, 70);
   EXPECT_EQ(hemisphere_views(p).size(), 12u);
   // Round trip through the writer.
   const nlohmann::json written = hemisphere_parameters_to_json(p);
   EXPECT_EQ(hemisphere_parameters_to_json(hemisphere_parameters_from_json(nlohmann::json::parse(written.dump()))), written);
   EXPECT_EQ(written.size(), 7u);
}

TEST(HemisphereViews, ParametersFromJsonBuiltInCppAcceptSignedIntegers) {
   const nlohmann::json built = {{"counts", {12, 5}}};  // nlohmann stores these as signed integers
   const HemisphereParameters p = hemisphere_parameters_from_json(built);
   ASSERT_EQ(p.counts.size(), 2u);
   EXPECT_EQ(p.counts[0], 12u);
   EXPECT_EQ(p.counts[1], 5u);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"counts[0]"},
                                  [] { hemisphere_parameters_from_json(nlohmann::json{{"counts", {-3, 5}}}); }));
}

TEST(HemisphereViews, ParametersFromJsonRefuseMistakesNamingTheKey) {
   auto refused = [](const char *text, std::initializer_list<const char *> fragments) {
      return test::throws_error(GAZE_ERROR_CONFIG, fragments,
                                [&] { hemisphere_parameters_from_json(nlohmann::json::parse(text)); });
   };
   EXPECT_TRUE(refused(R"([1])", {"hemisphere", "expected a JSON object"}));
   EXPECT_TRUE(refused(R"({"radius": [0.5]})", {"unknown key \"radius\"", "radii"}));
   EXPECT_TRUE(refused(R"({"centre": [0, 0]})", {"hemisphere.centre", "array of 3 numbers"}));
   EXPECT_TRUE(refused(R"({"radii": [0.5, "far"]})", {"hemisphere.radii[1]", "expected a number, got string"}));
   EXPECT_TRUE(refused(R"({"radii": 0.5})", {"hemisphere.radii", "expected an array"}));
   EXPECT_TRUE(refused(R"({"counts": [17, 17.5]})", {"hemisphere.counts[1]", "integer"}));
   EXPECT_TRUE(refused(R"({"counts": [-3, 17]})", {"hemisphere.counts[0]"}));
   EXPECT_TRUE(refused(R"({"counts": [0, 17]})", {"hemisphere.counts[0] = 0"}));
   EXPECT_TRUE(refused(R"({"counts": [17]})", {"hemisphere.counts has 1"}));
   EXPECT_TRUE(refused(R"({"elevation_min_deg": "low"})", {"hemisphere.elevation_min_deg", "expected a number"}));
   EXPECT_TRUE(refused(R"({"elevation_max_deg": 120})", {"hemisphere.elevation_max_deg", "[0, 90]"}));
}

// ---- Explicit sets and JSON ---------------------------------------------------------------------

TEST(ViewSetJson, RoundTripIsExact) {
   const ViewSet set = hemisphere_views();
   const std::string text = view_set_to_json(set).dump();
   const ViewSet back = view_set_from_json_text(text);
   ASSERT_EQ(back.size(), set.size());
   for (size_t i = 0; i < set.size(); ++i) {
      EXPECT_TRUE(same_pose_bits(back[i].pose, set[i].pose)) << i;
      EXPECT_EQ(back[i].index, i);
   }
   EXPECT_EQ(view_set_to_json(back), view_set_to_json(set));
   EXPECT_EQ(view_set_from_json_text("[]").size(), 0u);
}

TEST(ViewSetJson, ReadsOrientationsAndLookAtTargets) {
   const ViewSet set = view_set_from_json_text(R"([
      {"position": [0.5, 0, 0.4], "orientation": [0, 0, 0, 1]},
      {"position": [0.5, 0, 0.4], "look_at": [0, 0, 0.1]},
      {"look_at": [0, 0, 0.1], "position": [0, 0, 0.7]},
      {"position": [1, 2, 3], "orientation": [0, 0, 0, -1.0004]}
   ])");
   ASSERT_EQ(set.size(), 4u);
   EXPECT_EQ(set[0].pose.orientation.w, 1.0);
   EXPECT_TRUE(same_pose_bits(set[1].pose, look_at({0.5, 0, 0.4}, {0, 0, 0.1})));
   EXPECT_LT(pointing_error(set[2].pose, {0, 0, 0.1}), 1e-12);
   EXPECT_EQ(set[3].pose.orientation.w, 1.0);  // normalised, sign made canonical
   EXPECT_EQ(set.at(3).index, 3u);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"view index 4", "4 views"}, [&] { set.at(4); }));
   EXPECT_EQ(set.poses().size(), 4u);
}

TEST(ViewSetJson, RefusesEachMalformedEntryNamingIndexAndField) {
   auto refused = [](const std::string &entry, std::initializer_list<const char *> fragments) {
      const std::string text = R"([{"position": [0, 0, 1], "look_at": [0, 0, 0]}, )" + entry + "]";
      return test::throws_error(GAZE_ERROR_CONFIG, fragments, [&] { view_set_from_json_text(text); });
   };
   EXPECT_TRUE(refused(R"(3)", {"views[1]", "expected an object, got number"}));
   EXPECT_TRUE(refused(R"({"orientation": [0, 0, 0, 1]})", {"views[1]", "missing key \"position\""}));
   EXPECT_TRUE(refused(R"({"position": [0, 0, 1]})", {"views[1]", "missing key \"orientation\" or \"look_at\""}));
   EXPECT_TRUE(refused(R"({"position": [0, 0, 1], "orientation": [0, 0, 0, 1], "look_at": [0, 0, 0]})",
                       {"views[1]", "both"}));
   EXPECT_TRUE(refused(R"({"position": [0, 0, 1], "orientation": [0, 0, 0, 1], "index": 1})",
                       {"views[1]", "unknown key \"index\""}));
   EXPECT_TRUE(refused(R"({"position": [0, 0], "orientation": [0, 0, 0, 1]})",
                       {"views[1].position", "array of 3 numbers, got an array of 2"}));
   EXPECT_TRUE(refused(R"({"position": {"x": 0}, "orientation": [0, 0, 0, 1]})", {"views[1].position", "got object"}));
   EXPECT_TRUE(refused(R"({"position": [0, "0", 1], "orientation": [0, 0, 0, 1]})",
                       {"views[1].position[1]", "expected a number, got string"}));
   EXPECT_TRUE(refused(R"({"position": [0, 0, 1], "orientation": [0, 0, 1]})",
                       {"views[1].orientation", "array of 4 numbers"}));
   EXPECT_TRUE(refused(R"({"position": [0, 0, 1], "orientation": [0, 0, 0, 2]})",
                       {"views[1].orientation", "norm 2", "unit length"}));
   EXPECT_TRUE(refused(R"({"position": [0, 0, 1], "orientation": [0, 0, null, 1]})",
                       {"views[1].orientation[2]", "got null"}));
   EXPECT_TRUE(refused(R"({"position": [0, 0, 1], "look_at": [0, 0, 1]})", {"views[1].look_at", "coincides"}));
   EXPECT_TRUE(refused(R"({"position": [0, 0, 1], "look_at": true})", {"views[1].look_at", "got boolean"}));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"views", "expected a JSON array", "object"},
                                  [] { view_set_from_json_text(R"({"views": []})"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"views", "not valid JSON"}, [] { view_set_from_json_text("[{"); }));
   // Non-finite numbers cannot be written in JSON text, but a json value built in C++ can hold them.
   nlohmann::json list = nlohmann::json::array();
   list.push_back({{"position", {0.0, std::numeric_limits<double>::infinity(), 1.0}}, {"orientation", {0, 0, 0, 1}}});
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"views[0].position[1]", "not finite"}, [&] { view_set_from_json(list); }));
}

TEST(ViewSet, ExplicitPosesAreCheckedAndNumbered) {
   const ViewSet set({look_at({0.5, 0, 0.5}, {0, 0, 0}), {{0, 0, 1}, {0, 0, 0, -1}}});
   ASSERT_EQ(set.size(), 2u);
   EXPECT_EQ(set[1].index, 1u);
   EXPECT_EQ(set[1].pose.orientation.w, 1.0);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"views[1]", "norm"},
                                  [] { ViewSet bad({{{0, 0, 1}, {0, 0, 0, 1}}, {{0, 0, 1}, {0, 0, 0, 3}}}); }));
   EXPECT_TRUE(ViewSet().empty());
}

} // namespace
} // namespace gaze
