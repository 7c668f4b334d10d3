// The ray caster against analytic answers: planes (fronto-parallel and tilted), a sphere mesh, the
// frustum and the range, normals, packets against single rays, the IR projector's shadow, and the
// same image for 1 and 2 threads.
#include "plugins/camera-sim/depth_renderer.h"
#include "plugins/camera-sim/sim_camera.h"
#include "tests/plugins/camera-sim/camera_sim_test_support.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>

namespace gaze::camera_sim {
namespace {

using namespace test;

const gaze_intrinsics_t kCarmine = carmine_intrinsics();

RenderedImage render(const SceneDescription &scene, const gaze_pose_t &pose, RenderOptions options = {}) {
   const DepthRenderer renderer(scene);
   RenderedImage image;
   renderer.render(pose, kCarmine, options, image);
   return image;
}

TEST(DepthRenderer, AFrontoParallelWallIsExactWithNormalsFacingTheCamera) {
   SceneDescription scene = bare_scene();
   scene.meshes.push_back(scene_mesh(wall_mesh(0.8)));
   const RenderedImage image = render(scene, origin_pose());
   ASSERT_EQ(image.width, 640u);
   ASSERT_EQ(image.height, 480u);
   double worst = 0, worst_normal = 0;
   for (size_t i = 0; i < image.depth.size(); ++i) {
      worst = std::max(worst, std::fabs(image.depth[i] - 0.8));
      worst_normal = std::max({worst_normal, static_cast<double>(std::fabs(image.normal[3 * i])), static_cast<double>(std::fabs(image.normal[3 * i + 1])),
                               static_cast<double>(std::fabs(image.normal[3 * i + 2] + 1.0f))});
      EXPECT_EQ(image.flags[i], 0) << i;
   }
   EXPECT_LT(worst, 1e-5);
   EXPECT_LT(worst_normal, 1e-6);
}

TEST(DepthRenderer, ATiltedPlaneMatchesTheAnalyticDepthAndNormal) {
   // The plane n · p = d through (0, 0, 0.9), n tilted 35° about the camera's y axis and 20° about x.
   const double a = 35 * M_PI / 180, b = 20 * M_PI / 180;
   const std::array<double, 3> n = {std::sin(a) * std::cos(b), std::sin(b), -std::cos(a) * std::cos(b)};
   const double d = n[2] * 0.9;
   // Build it as a wall at z = 0 rotated so its −z normal becomes n, then moved to (0, 0, 0.9).
   const std::array<double, 3> zc = {-n[0], -n[1], -n[2]};
   std::array<double, 3> xc = {zc[2], 0, -zc[0]};
   const double xn = std::sqrt(xc[0] * xc[0] + xc[2] * xc[2]);
   xc = {xc[0] / xn, 0, xc[2] / xn};
   const std::array<double, 3> yc = {zc[1] * xc[2] - zc[2] * xc[1], zc[2] * xc[0] - zc[0] * xc[2],
                                     zc[0] * xc[1] - zc[1] * xc[0]};
   SceneDescription scene = bare_scene();
   scene.meshes.push_back(scene_mesh(wall_mesh(0.0, 3.0), false, {{0, 0, 0.9}, quaternion_of_columns(xc, yc, zc)}));
   const RenderedImage image = render(scene, origin_pose());
   double worst = 0, worst_normal = 0;
   size_t hits = 0;
   for (uint32_t row = 0; row < 480; row += 3)
      for (uint32_t col = 0; col < 640; col += 3) {
         const size_t i = row * 640 + col;
         const auto s = ray_slope(kCarmine, col, row);
         const double z = d / (n[0] * s[0] + n[1] * s[1] + n[2]);
         ASSERT_GT(image.depth[i], 0) << row << " " << col;
         worst = std::max(worst, std::fabs(image.depth[i] - z));
         for (int k = 0; k < 3; ++k) worst_normal = std::max(worst_normal, std::fabs(image.normal[3 * i + k] - n[k]));
         ++hits;
      }
   EXPECT_GT(hits, 30000u);
   EXPECT_LT(worst, 1e-5);
   EXPECT_LT(worst_normal, 1e-5);
}

TEST(DepthRenderer, ASphereMeshMatchesTheAnalyticSphere) {
   const double r = 0.1;
   const std::array<double, 3> c = {0.05, -0.02, 0.7};
   SceneDescription scene = bare_scene();
   scene.meshes.push_back(scene_mesh(uv_sphere_mesh(r, 256, 128), false, {{c[0], c[1], c[2]}, {0, 0, 0, 1}}));
   const RenderedImage image = render(scene, origin_pose());
   size_t compared = 0, disagree = 0;
   double worst = 0, worst_cos = 1;
   for (uint32_t row = 0; row < 480; ++row)
      for (uint32_t col = 0; col < 640; ++col) {
         const size_t i = row * 640 + col;
         const auto s = ray_slope(kCarmine, col, row);
         const std::array<double, 3> dir = {s[0], s[1], 1.0};
         // |t·dir − c|² = r²: a t² − 2 b t + (|c|² − r²) = 0.
         const double qa = dir[0] * dir[0] + dir[1] * dir[1] + 1.0;
         const double qb = dir[0] * c[0] + dir[1] * c[1] + c[2];
         const double qc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] - r * r;
         const double disc = qb * qb - qa * qc;
         if (disc <= 0) {
            disagree += image.depth[i] > 0;
            continue;
         }
         const double t = (qb - std::sqrt(disc)) / qa;  // z, as dir has z = 1
         const std::array<double, 3> normal = {(t * dir[0] - c[0]) / r, (t * dir[1] - c[1]) / r, (t - c[2]) / r};
         const double incidence = -(normal[0] * dir[0] + normal[1] * dir[1] + normal[2]) / std::sqrt(qa);
         if (incidence < 0.5) continue;  // near the silhouette the facets differ most; compare the rest
         if (image.depth[i] <= 0) {
            ++disagree;
            continue;
         }
         ++compared;
         worst = std::max(worst, std::fabs(image.depth[i] - t));
         const float *m = &image.normal[3 * i];
         worst_cos = std::min(worst_cos, m[0] * normal[0] + m[1] * normal[1] + m[2] * normal[2]);
      }
   EXPECT_GT(compared, 15000u);  // the disc is ~83 px in radius; incidence ≥ 60° keeps 3/4 of it
   EXPECT_EQ(disagree, 0u);
   EXPECT_LT(worst, 1e-4);                           // facets of a 256 × 128 sphere sag 15 µm radially
   EXPECT_GT(worst_cos, std::cos(2.0 * M_PI / 180));  // facet normals within 2° of the sphere's
}

TEST(DepthRenderer, OnlyWhatIsInsideTheFrustumIsSeen) {
   // A strip at z = 1 covering x ∈ [0.1, 0.3]; a box far to the side, outside the field of view.
   SceneDescription scene = bare_scene();
   scene.meshes.push_back(scene_mesh(box_mesh({0.1, -2, 1.0}, {0.3, 2, 1.001})));
   scene.meshes.push_back(scene_mesh(box_mesh({2.0, -0.1, 0.9}, {2.2, 0.1, 1.1})));
   const RenderedImage image = render(scene, origin_pose());
   for (uint32_t row = 0; row < 480; row += 7)
      for (uint32_t col = 0; col < 640; ++col) {
         const double x = ray_slope(kCarmine, col, row)[0];  // at z = 1
         if (std::fabs(x - 0.1) < 1e-4 || std::fabs(x - 0.3) < 1e-4) continue;
         const bool inside = x > 0.1 && x < 0.3;
         const float z = image.depth[row * 640 + col];
         EXPECT_EQ(z > 0, inside) << row << " " << col;
         if (inside) { EXPECT_NEAR(z, 1.0, 1e-5); }
      }
}

TEST(DepthRenderer, TheIdealProfileKeepsOnlyTheRange) {
   for (const double z : {0.30, 0.345, 0.36, 1.0, 1.39, 1.41, 1.6}) {
      SceneDescription scene = bare_scene();
      scene.meshes.push_back(scene_mesh(wall_mesh(z)));
      NoiseParams ideal;
      ideal.profile = NoiseProfile::ideal;
      SimulatedCamera camera(scene, ideal, kCarmine);
      const std::vector<float> &depth = camera.capture(origin_pose(), 1);
      const bool in_range = z >= 0.35 && z <= 1.4;
      size_t valid = 0;
      for (float v : depth) {
         valid += v > 0;
         if (v > 0) { EXPECT_NEAR(v, z, 1e-5); }
      }
      EXPECT_EQ(valid, in_range ? depth.size() : 0u) << "wall at " << z;
   }
}

TEST(DepthRenderer, PacketsAgreeWithSingleRays) {
   SceneDescription scene;  // the default table
   scene.meshes.push_back(scene_mesh(uv_sphere_mesh(0.06, 96, 48), false, {{0.02, 0.01, 0.06}, {0, 0, 0, 1}}));
   scene.meshes.push_back(scene_mesh(box_mesh({-0.2, 0.1, 0}, {-0.1, 0.2, 0.15})));
   const DepthRenderer renderer(scene);
   const gaze_pose_t pose = look_at({0.45, -0.35, 0.5}, {0, 0, 0.05});
   RenderedImage packets;
   renderer.render(pose, kCarmine, {}, packets);
   std::vector<float> single;
   renderer.render_single_rays(pose, kCarmine, single);
   size_t hits = 0, mismatched = 0;
   double worst = 0;
   for (size_t i = 0; i < single.size(); ++i) {
      hits += single[i] > 0;
      if ((single[i] > 0) != (packets.depth[i] > 0)) ++mismatched;
      else worst = std::max(worst, static_cast<double>(std::fabs(single[i] - packets.depth[i])));
   }
   EXPECT_GT(hits, 100000u);
   EXPECT_EQ(mismatched, 0u);
   EXPECT_LT(worst, 1e-6);
   EXPECT_EQ(renderer.triangle_count(), 12u + 2u * 96u * 47u + 12u);
}

TEST(DepthRenderer, AnObjectBeforeAWallShadowsABandOnTheSideAwayFromTheProjector) {
   // Camera at the origin, projector at x = +0.075. A 0.1 m box face at z = 0.6, a wall at z = 1.2.
   // From the camera the wall is hidden for |x| < 0.1; the projector, through the box's left edge,
   // leaves the wall unlit from x = 0.075 − 0.125 · 2 = −0.175 to −0.1: columns 235–270 on the left
   // (the side away from the projector); the right side is lit.
   SceneDescription scene = bare_scene();
   scene.meshes.push_back(scene_mesh(wall_mesh(1.2)));
   scene.meshes.push_back(scene_mesh(box_mesh({-0.05, -0.05, 0.6}, {0.05, 0.05, 0.62})));
   const RenderedImage image = render(scene, origin_pose());
   const double left_end = kCarmine.cx + kCarmine.fx * (-0.175 / 1.2), left_start = kCarmine.cx + kCarmine.fx * (-0.1 / 1.2);
   for (uint32_t row = 200; row < 280; ++row) {  // rows where the box hides the wall (|y| < 0.05 at 0.6 m)
      size_t left = 0, right = 0, box_shadowed = 0;
      for (uint32_t col = 0; col < 640; ++col) {
         const size_t i = row * 640 + col;
         const bool shadowed = image.flags[i] & kSurfaceShadowed;
         if (std::fabs(image.depth[i] - 0.6) < 1e-4) box_shadowed += shadowed;
         else if (col < kCarmine.cx) left += shadowed;
         else right += shadowed;
         if (col > left_end + 1 && col < left_start - 1) { EXPECT_TRUE(shadowed) << row << " " << col; }
         if (col < left_end - 1) { EXPECT_FALSE(shadowed) << row << " " << col; }
      }
      EXPECT_NEAR(static_cast<double>(left), left_start - left_end, 2.0) << "row " << row;
      EXPECT_EQ(right, 0u) << "row " << row;
      EXPECT_EQ(box_shadowed, 0u) << "row " << row;
   }
   // Without the shadow rays nothing is flagged.
   RenderOptions off;
   off.projector_shadows = false;
   const RenderedImage plain = render(scene, origin_pose(), off);
   for (uint8_t f : plain.flags) ASSERT_EQ(f & kSurfaceShadowed, 0);
}

TEST(DepthRenderer, TheImageDoesNotDependOnTheThreadCount) {
   SceneDescription scene;
   scene.meshes.push_back(scene_mesh(uv_sphere_mesh(0.05, 64, 32), false, {{0, 0, 0.05}, {0, 0, 0, 1}}));
   scene.meshes.push_back(scene_mesh(box_mesh({-0.1, -0.1, 0}, {0.1, 0.1, 0.02}), true, {{0.1, 0.15, 0}, {0, 0, 0, 1}}));
   const DepthRenderer renderer(scene);
   const gaze_pose_t pose = look_at({0.4, 0.3, 0.45}, {0, 0, 0.03});
   RenderedImage one, two;
   {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      renderer.render(pose, kCarmine, {}, one);
   }
   {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      renderer.render(pose, kCarmine, {}, two);
   }
   EXPECT_EQ(std::memcmp(one.depth.data(), two.depth.data(), one.depth.size() * sizeof(float)), 0);
   EXPECT_EQ(std::memcmp(one.normal.data(), two.normal.data(), one.normal.size() * sizeof(float)), 0);
   EXPECT_EQ(std::memcmp(one.behind_depth.data(), two.behind_depth.data(), one.behind_depth.size() * sizeof(float)), 0);
   EXPECT_EQ(one.flags, two.flags);
}

TEST(DepthRenderer, ImageWidthsThatAreNoMultipleOfEightUseAPartialLastPacket) {
   SceneDescription scene = bare_scene();
   scene.meshes.push_back(scene_mesh(wall_mesh(1.0)));
   const DepthRenderer renderer(scene);
   const gaze_intrinsics_t small = {13, 7, 10.0, 10.0, 6.0, 3.0, 0.1, 5.0};
   RenderedImage image;
   renderer.render(origin_pose(), small, {}, image);
   ASSERT_EQ(image.depth.size(), 91u);
   for (float z : image.depth) EXPECT_NEAR(z, 1.0, 1e-6);
   std::vector<float> single;
   renderer.render_single_rays(origin_pose(), small, single);
   EXPECT_EQ(single, image.depth);
}

TEST(DepthRenderer, RefusesABadPose) {
   const DepthRenderer renderer(bare_scene());
   RenderedImage image;
   gaze_pose_t pose = origin_pose();
   pose.orientation.w = 2;
   EXPECT_THROW(renderer.render(pose, kCarmine, {}, image), std::invalid_argument);
   pose = origin_pose();
   pose.position.y = std::nan("");
   try {
      renderer.render(pose, kCarmine, {}, image);
      ADD_FAILURE() << "no exception";
   } catch (const std::invalid_argument &e) {
      EXPECT_NE(std::string(e.what()).find("camera_pose.position.y"), std::string::npos) << e.what();
   }
}

} // namespace
} // namespace gaze::camera_sim
