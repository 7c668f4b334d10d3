// The nguyen2012 profile: the formulas of SIMULATION.md, axial noise statistics on a wall, grazing,
// transparency and random dropout, disparity steps, and determinism (seeds, thread counts).
#include "plugins/camera-sim/counter_rng.h"
#include "plugins/camera-sim/noise_model.h"
#include "plugins/camera-sim/sim_camera.h"
#include "tests/plugins/camera-sim/camera_sim_test_support.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

namespace gaze::camera_sim {
namespace {

using namespace test;

const gaze_intrinsics_t kCarmine = carmine_intrinsics();

SceneDescription wall_at(double z) {
   SceneDescription scene = bare_scene();
   scene.meshes.push_back(scene_mesh(wall_mesh(z)));
   return scene;
}

NoiseParams sensor(double dropout = 0.0) {
   NoiseParams p;
   p.dropout = dropout;
   return p;
}

/// Fraction of valid pixels in the window [c0, c1) × [r0, r1).
double valid_fraction(const std::vector<float> &depth, uint32_t c0, uint32_t c1, uint32_t r0, uint32_t r1) {
   size_t valid = 0;
   for (uint32_t r = r0; r < r1; ++r)
      for (uint32_t c = c0; c < c1; ++c) valid += depth[r * 640 + c] > 0;
   return static_cast<double>(valid) / ((c1 - c0) * (r1 - r0));
}

TEST(NoiseModel, FormulasAreThoseOfSimulationMd) {
   EXPECT_DOUBLE_EQ(axial_sigma(0.4, 0.0), 0.0012);
   EXPECT_DOUBLE_EQ(axial_sigma(1.0, 0.0), 0.0012 + 0.0019 * 0.36);
   const double theta = M_PI / 4;  // θ / (π/2 − θ) = 1
   EXPECT_NEAR(axial_sigma(0.5, theta), 0.0012 + 0.0019 * 0.01 + 0.0001 / std::sqrt(0.5), 1e-15);
   EXPECT_DOUBLE_EQ(lateral_sigma(0.0), 0.8);
   EXPECT_NEAR(lateral_sigma(theta), 0.835, 1e-12);
   // d = 583 · 0.075 / 1 = 43.725 px → 43.75 px → z = 43.725 / 43.75.
   EXPECT_NEAR(quantise_depth(1.0, 583.0, 0.075, 0.125), 43.725 / 43.75, 1e-7);
   EXPECT_EQ(quantise_depth(1e9, 583.0, 0.075, 0.125), 0.0f);
   // Every output of a frame lies on the disparity grid.
   SimulatedCamera camera(wall_at(0.9), sensor(), kCarmine);
   const std::vector<float> &depth = camera.capture(origin_pose(), 3);
   std::set<float> levels;
   for (float z : depth)
      if (z > 0) {
         const double steps = 583.0 * 0.075 / z / 0.125;
         ASSERT_NEAR(steps, std::nearbyint(steps), 1e-3) << z;
         levels.insert(z);
      }
   EXPECT_GE(levels.size(), 3u);  // σ_z at 0.9 m spans several disparity steps
}

/// The axial noise on a fronto-parallel wall at `z`, over the central 320 × 240 pixels of 4 frames.
void expect_axial_statistics(double z) {
   SimulatedCamera camera(wall_at(z), sensor(), kCarmine);
   double sum = 0, sum2 = 0, model_variance = 0;
   size_t n = 0;
   for (uint64_t seed = 1; seed <= 4; ++seed) {
      const std::vector<float> &depth = camera.capture(origin_pose(), seed);
      for (uint32_t row = 120; row < 360; ++row)
         for (uint32_t col = 160; col < 480; ++col) {
            const float v = depth[row * 640 + col];
            ASSERT_GT(v, 0) << row << " " << col;  // no dropout, no shadow, no grazing here
            const auto s = ray_slope(kCarmine, col, row);
            const double theta = std::acos(1.0 / std::sqrt(s[0] * s[0] + s[1] * s[1] + 1.0));
            model_variance += axial_sigma(z, theta) * axial_sigma(z, theta);
            sum += v - z;
            sum2 += (v - z) * (v - z);
            ++n;
         }
   }
   const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean), model = std::sqrt(model_variance / n);
   std::printf("[ noise    ] wall at %.2f m: mean error %+.2e m, sigma %.3e m, model %.3e m (ratio %.3f), %zu pixels\n", z,
               mean, sigma, model, sigma / model, n);
   EXPECT_LT(std::fabs(mean), 1e-4) << "mean error at " << z << " m";
   EXPECT_NEAR(sigma / model, 1.0, 0.15) << "sigma at " << z << " m";
}

TEST(NoiseModel, AxialNoiseHasTheModelsMeanAndSigmaAtHalfAMetre) { expect_axial_statistics(0.5); }
TEST(NoiseModel, AxialNoiseHasTheModelsMeanAndSigmaAtOneMetre) { expect_axial_statistics(1.0); }

TEST(NoiseModel, GrazingSurfacesDropOutBeyond75Degrees) {
   for (const double tilt_degrees : {70.0, 80.0}) {
      // A wall through (0, 0, 0.8) turned about the camera's y axis by the tilt.
      SceneDescription scene = bare_scene();
      scene.meshes.push_back(scene_mesh(wall_mesh(0.0, 4.0), false,
                                        rotation_pose(0, 1, 0, tilt_degrees * M_PI / 180, {0, 0, 0.8})));
      SimulatedCamera camera(scene, sensor(), kCarmine);
      const double fraction = valid_fraction(camera.capture(origin_pose(), 5), 310, 330, 230, 250);
      NoiseParams ideal;
      ideal.profile = NoiseProfile::ideal;
      SimulatedCamera exact(scene, ideal, kCarmine);
      EXPECT_EQ(valid_fraction(exact.capture(origin_pose(), 5), 310, 330, 230, 250), 1.0) << tilt_degrees;
      if (tilt_degrees < 75) { EXPECT_GT(fraction, 0.99) << tilt_degrees; }
      else { EXPECT_EQ(fraction, 0.0) << tilt_degrees; }
   }
}

TEST(NoiseModel, TransparentSurfacesMostlyDropOutElseShowWhatIsBehind) {
   SceneDescription scene = wall_at(1.0);
   scene.meshes.push_back(scene_mesh(box_mesh({-0.15, -0.15, 0.6}, {0.15, 0.15, 0.62}), true));
   // The glass covers |x|, |y| < 0.15 at 0.6 m: columns 174–465, rows 95–384; test well inside.
   auto window = [](const std::vector<float> &depth, size_t &valid, size_t &behind, size_t &total) {
      valid = behind = total = 0;
      for (uint32_t row = 110; row < 370; ++row)
         for (uint32_t col = 190; col < 450; ++col) {
            const float z = depth[row * 640 + col];
            ++total;
            valid += z > 0;
            behind += std::fabs(z - 1.0) < 0.02;
         }
   };
   size_t valid, behind, total;
   SimulatedCamera camera(scene, sensor(), kCarmine);
   window(camera.capture(origin_pose(), 11), valid, behind, total);
   const double dropped = 1.0 - static_cast<double>(valid) / total;
   std::printf("[ noise    ] transparent dropout %.4f (configured 0.9) over %zu pixels\n", dropped, total);
   EXPECT_NEAR(dropped, 0.9, 0.01);
   EXPECT_EQ(behind, valid);  // what is seen is the wall behind, never the glass

   NoiseParams clear = sensor();
   clear.transparent_dropout = 0.0;
   SimulatedCamera see_through(scene, clear, kCarmine);
   window(see_through.capture(origin_pose(), 11), valid, behind, total);
   EXPECT_EQ(valid, total);  // glass casts no IR shadow
   EXPECT_EQ(behind, total);

   NoiseParams ideal;
   ideal.profile = NoiseProfile::ideal;
   SimulatedCamera exact(scene, ideal, kCarmine);
   const std::vector<float> &truth = exact.capture(origin_pose(), 11);
   EXPECT_NEAR(truth[240 * 640 + 320], 0.6, 1e-5);  // the ideal camera sees the glass itself
}

TEST(NoiseModel, RandomDropoutHasTheConfiguredRate) {
   for (const double rate : {0.0, 0.02, 0.2}) {
      SimulatedCamera camera(wall_at(0.8), sensor(rate), kCarmine);
      const double lost = 1.0 - valid_fraction(camera.capture(origin_pose(), 21), 0, 640, 0, 480);
      EXPECT_NEAR(lost, rate, rate == 0 ? 0.0 : 0.1 * rate) << rate;
   }
}

TEST(NoiseModel, TheSameSeedGivesTheSameFrameAndAnotherSeedAnother) {
   SceneDescription scene;
   scene.meshes.push_back(scene_mesh(uv_sphere_mesh(0.05, 64, 32), false, {{0, 0, 0.05}, {0, 0, 0, 1}}));
   scene.meshes.push_back(scene_mesh(box_mesh({-0.04, -0.04, 0}, {0.04, 0.04, 0.1}), true, {{0.1, 0.12, 0}, {0, 0, 0, 1}}));
   const gaze_pose_t pose = look_at({0.45, 0.3, 0.5}, {0, 0, 0.04});
   SimulatedCamera camera(scene, NoiseParams{}, kCarmine);
   const std::vector<float> a = camera.capture(pose, 42);
   const std::vector<float> b = camera.capture(pose, 42);
   const std::vector<float> c = camera.capture(pose, 43);
   EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
   size_t differ = 0, valid = 0;
   for (size_t i = 0; i < a.size(); ++i) {
      differ += a[i] != c[i];
      valid += a[i] > 0;
   }
   EXPECT_GT(valid, 200000u);
   EXPECT_GT(differ, valid / 4);
   SimulatedCamera fresh(scene, NoiseParams{}, kCarmine);  // a new instance agrees too
   EXPECT_EQ(fresh.capture(pose, 42), a);
}

TEST(NoiseModel, TheFrameDoesNotDependOnTheThreadCount) {
   SceneDescription scene;
   scene.meshes.push_back(scene_mesh(uv_sphere_mesh(0.05, 64, 32), false, {{0, 0, 0.05}, {0, 0, 0, 1}}));
   const gaze_pose_t pose = look_at({0.4, -0.3, 0.45}, {0, 0, 0.04});
   SimulatedCamera camera(scene, NoiseParams{}, kCarmine);
   std::vector<float> one, two;
   {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      one = camera.capture(pose, 7);
   }
   {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      two = camera.capture(pose, 7);
   }
   EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(float)), 0);
}

TEST(NoiseModel, CounterStreamsDependOnSeedAndIndexOnly) {
   CounterRng a(5, 100), b(5, 100), c(5, 101), d(6, 100);
   const uint64_t first = a.next();
   EXPECT_EQ(first, b.next());
   EXPECT_NE(first, c.next());
   EXPECT_NE(first, d.next());
   double sum = 0;
   for (int i = 0; i < 100000; ++i) sum += CounterRng(9, i).uniform();
   EXPECT_NEAR(sum / 1e5, 0.5, 0.005);
}

TEST(NoiseModel, TheZigguratDrawsAStandardNormal) {
   // The layers close: the top layer [0, x127] × [f(x127), 1] has the same area v as the others.
   const NormalZiggurat &z = NormalZiggurat::get();
   EXPECT_NEAR(z.x[127] * (1.0 - z.f[127]), NormalZiggurat::kV, 1e-9);
   const int n = 2000000;
   double m1 = 0, m2 = 0, m4 = 0;
   int beyond[4] = {0, 0, 0, 0};  // |x| > 1, 2, 3, 3.5 (the last in the tail beyond r = 3.44)
   for (int i = 0; i < n; ++i) {
      CounterRng rng(77, static_cast<uint64_t>(i));
      const double x = rng.normal();
      m1 += x;
      m2 += x * x;
      m4 += x * x * x * x;
      beyond[0] += std::fabs(x) > 1;
      beyond[1] += std::fabs(x) > 2;
      beyond[2] += std::fabs(x) > 3;
      beyond[3] += std::fabs(x) > 3.5;
   }
   EXPECT_NEAR(m1 / n, 0.0, 0.003);
   EXPECT_NEAR(m2 / n, 1.0, 0.003);
   EXPECT_NEAR(m4 / n, 3.0, 0.03);
   EXPECT_NEAR(beyond[0] / double(n), 0.317311, 0.0015);
   EXPECT_NEAR(beyond[1] / double(n), 0.045500, 0.0005);
   EXPECT_NEAR(beyond[2] / double(n), 0.002700, 0.00012);
   EXPECT_NEAR(beyond[3] / double(n), 0.000465, 0.00006);
}

TEST(NoiseModel, LateralNoiseBlursADepthStepByTheModelsSigma) {
   // The near wall (0.8 m) fills x < 0, the far one (1.0 m) x > 0: columns ≤ 319 see the near wall,
   // ≥ 320 the far one (the projector lights all of both). Column 319 − j reports the far wall when
   // round(σ_L N) ≥ j + 1, probability 1 − Φ((j + 0.5) / σ_L) with σ_L ≈ 0.8 px near the centre.
   SceneDescription scene = bare_scene();
   scene.meshes.push_back(scene_mesh(box_mesh({-3, -3, 0.8}, {0, 3, 0.801})));
   scene.meshes.push_back(scene_mesh(box_mesh({0, -3, 1.0}, {3, 3, 1.001})));
   SimulatedCamera camera(scene, sensor(), kCarmine);
   int crossed[3] = {0, 0, 0}, samples = 0;
   for (uint64_t seed = 1; seed <= 10; ++seed) {
      const std::vector<float> &depth = camera.capture(origin_pose(), seed);
      for (uint32_t row = 200; row <= 280; ++row, samples += 2)
         for (int j = 0; j < 3; ++j) {
            crossed[j] += depth[row * 640 + 319 - j] > 0.9f;  // near side showing the far wall
            crossed[j] += depth[row * 640 + 320 + j] < 0.9f;  // and the other way round
         }
   }
   auto model = [](int j) { return 0.5 * std::erfc((j + 0.5) / (0.8 * std::sqrt(2.0))); };
   for (int j = 0; j < 3; ++j) {
      const double measured = static_cast<double>(crossed[j]) / samples;
      std::printf("[ noise    ] depth step, %d px from the edge: %.4f cross (model %.4f)\n", j, measured, model(j));
      EXPECT_NEAR(measured, model(j), j == 0 ? 0.04 : 0.012) << j;
   }
   NoiseParams still = sensor();
   still.lateral_noise = false;
   SimulatedCamera sharp(scene, still, kCarmine);
   const std::vector<float> &depth = sharp.capture(origin_pose(), 1);
   for (uint32_t row = 200; row <= 280; ++row) {
      EXPECT_LT(depth[row * 640 + 319], 0.9f);
      EXPECT_GT(depth[row * 640 + 320], 0.9f);
   }
}

TEST(NoiseModel, RefusesParametersOutOfRange) {
   NoiseParams p;
   p.dropout = 1.5;
   EXPECT_THROW(check_noise_params(p), std::invalid_argument);
   p = NoiseParams{};
   p.max_incidence = 2.0;
   EXPECT_THROW(check_noise_params(p), std::invalid_argument);
   EXPECT_THROW(SimulatedCamera(bare_scene(), p, kCarmine), std::invalid_argument);
}

} // namespace
} // namespace gaze::camera_sim
