// One simulated Carmine 1.09 frame (gaze.camera.sim's library, plugins/camera-sim): 640 × 480,
// profile nguyen2012 (the default), of a table (1.0 × 0.8 m box) with a 10 000-triangle object on
// it (a UV sphere of radius 6 cm, 100 × 51), seen from 0.73 m at about 38° elevation. Ours: the full
// frame, i.e. first-surface packets (rtcIntersect8), IR-projector shadow rays (rtcOccluded8) and the
// noise model, rows in parallel with oneTBB on 2 threads. Baseline: the same primary rays cast one
// at a time with rtcIntersect1 on one thread, ideal profile (no shadow rays, no noise). Target:
// ours ≤ 20 ms on 2 cores. Ours runs 31 times, the baseline 7 (GAZE_BENCH_QUICK=1: 9 and 3);
// medians are reported, with the split between rendering and noise.
#include "bench_timer.h"

#include "core/common/carmine.h"
#include "plugins/camera-sim/noise_model.h"
#include "plugins/camera-sim/shapes.h"
#include "plugins/camera-sim/sim_camera.h"
#include "tests/plugins/camera-sim/camera_sim_test_support.h"

#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main() {
   using namespace gaze::camera_sim;
   const bool quick = std::getenv("GAZE_BENCH_QUICK") != nullptr;
   const gaze_intrinsics_t k = gaze::carmine_intrinsics();

   SceneDescription scene;  // the default table
   SceneMesh object;
   object.mesh = uv_sphere_mesh(0.06, 100, 51);
   object.pose = {{0.0, 0.0, 0.06}, {0, 0, 0, 1}};
   scene.meshes.push_back(object);
   const gaze_pose_t pose = test::look_at({0.45, -0.35, 0.5}, {0.0, 0.0, 0.05});

   SimulatedCamera camera(scene, NoiseParams{}, k);
   std::printf("scene: table + object, %zu triangles; 640 x 480 rays\n", camera.renderer().triangle_count());

   double ours = 0, render_ms = 0, noise_ms = 0;
   size_t valid = 0, shadowed = 0, hits = 0;
   {
      tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
      camera.capture(pose, 0);  // warm-up: threads, pages
      uint64_t seed = 1;
      ours = gaze::bench::median_ms(quick ? 9 : 31, 1, [&] { camera.capture(pose, seed++); });
      RenderedImage clean;
      std::vector<float> depth;
      const RenderOptions options = render_options_for(camera.noise());
      render_ms = gaze::bench::median_ms(quick ? 9 : 31, 1, [&] { camera.renderer().render(pose, k, options, clean); });
      noise_ms = gaze::bench::median_ms(quick ? 9 : 31, 1, [&] { camera.noise_model().apply(clean, 5, depth); });
      for (size_t i = 0; i < depth.size(); ++i) {
         valid += depth[i] > 0;
         hits += clean.depth[i] > 0;
         shadowed += (clean.flags[i] & kSurfaceShadowed) != 0;
      }
   }
   std::vector<float> single;
   double baseline = 0;
   {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      baseline = gaze::bench::median_ms(quick ? 3 : 7, 1, [&] { camera.renderer().render_single_rays(pose, k, single); });
   }
   std::printf("ours (nguyen2012, 2 threads): %.2f ms per frame = render %.2f ms (%zu primary + %zu shadow rays) + noise "
               "%.2f ms; %zu valid pixels (%.1f %%), %zu shadowed\n",
               ours, render_ms, single.size(), hits, noise_ms, valid, 100.0 * valid / single.size(), shadowed);
   std::printf("baseline (rtcIntersect1, 1 thread, ideal): %.2f ms per frame (%.1f Mrays/s)\n", baseline,
               single.size() / baseline / 1e3);
   gaze::bench::print_bench("camera_frame_640x480", ours, baseline);
   return 0;
}
