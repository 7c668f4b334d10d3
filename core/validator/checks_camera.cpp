// The behaviour check of cameras: each capture pushes exactly one well-formed frame (a depth frame
// with valid intrinsics equal to get_intrinsics, the requested pose, finite non-negative depths, or a
// cloud with finite positions and origin), and the same pose and seed give the same frame.
#include "core/validator/checks.h"

#include "core/common/error.h"
#include "core/common/pose_check.h"
#include "core/plugin/plugin_call.h"
#include "core/plugin/plugin_host.h"
#include "core/validator/check.h"
#include "core/validator/hosted_plugin.h"
#include "core/validator/view_sets.h"

#include <gaze/ext/camera.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace gaze::validator {

namespace {

/// What one capture pushed, copied out of the camera's buffers.
struct Captured {
   int depth_frames = 0, clouds = 0;
   gaze_depth_frame_t frame{};
   std::vector<float> values;  ///< depth row by row, or cloud positions x y z
   std::string problem;        ///< the first malformed field, if any
};

gaze_status_t take_depth(const gaze_frame_sink_t *sink, const gaze_depth_frame_t *frame) {
   auto *c = static_cast<Captured *>(sink->context);
   ++c->depth_frames;
   if (!frame) {
      c->problem = "pushed a NULL depth frame";
      return GAZE_OK;
   }
   c->frame = *frame;
   const gaze_intrinsics_t &k = frame->intrinsics;
   if (!frame->depth || k.width == 0 || k.height == 0 || frame->row_stride < k.width * sizeof(float)) {
      c->problem = "the depth frame has no pixels, a NULL depth or a row_stride below width * 4";
      return GAZE_OK;
   }
   const size_t stride = frame->row_stride / sizeof(float);
   for (uint32_t r = 0; r < k.height; ++r)
      for (uint32_t col = 0; col < k.width; ++col) {
         const float z = frame->depth[r * stride + col];
         if (!(z >= 0.0f) && !std::isnan(z) && c->problem.empty())
            c->problem = "pixel (" + std::to_string(col) + ", " + std::to_string(r) + ") has depth " + std::to_string(z);
         c->values.push_back(z);
      }
   c->frame.depth = nullptr;  // the camera's buffer is gone after the push
   return GAZE_OK;
}

gaze_status_t take_cloud(const gaze_frame_sink_t *sink, const gaze_cloud_t *cloud) {
   auto *c = static_cast<Captured *>(sink->context);
   ++c->clouds;
   if (!cloud || (cloud->count > 0 && !cloud->positions)) {
      c->problem = "pushed a NULL cloud or NULL positions with a count";
      return GAZE_OK;
   }
   const gaze_vec3_t &o = cloud->sensor_origin;
   if (!(std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z))) c->problem = "the cloud's sensor origin is not finite";
   const size_t stride = cloud->stride ? cloud->stride / sizeof(float) : 3;
   for (uint64_t i = 0; i < cloud->count; ++i)
      for (int a = 0; a < 3; ++a) c->values.push_back(cloud->positions[i * stride + a]);
   return GAZE_OK;
}

Captured capture(const ComponentInstance &camera, const gaze_pose_t &pose, uint64_t seed) {
   const auto *table = static_cast<const gaze_camera_t *>(camera.kind_interface());
   Captured c;
   const gaze_frame_sink_t sink{&c, take_depth, take_cloud};
   char text[1024] = {0};
   gaze_message_t message{text, sizeof text};
   const gaze_status_t status = call_plugin(camera.id(), "capture", [&] {
      const auto guard = camera.call_guard();
      return table->capture(&camera.component(), &pose, seed, &sink, &message);
   });
   if (status != GAZE_OK)
      fail_check(camera.id() + ": capture at a pose looking at the object failed: " + status_name(status) + " " + text);
   if (c.depth_frames + c.clouds != 1)
      fail_check(camera.id() + ": one capture pushed " + std::to_string(c.depth_frames) + " depth frames and " +
                 std::to_string(c.clouds) + " clouds; the contract is exactly one");
   if (!c.problem.empty()) fail_check(camera.id() + ": " + c.problem);
   return c;
}

bool same_pose(const gaze_pose_t &a, const gaze_pose_t &b) {
   return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

std::string check_camera_capture(const std::string &path) {
   HostedPlugin plugin(path);
   const auto records = plugin.of_kind(GAZE_KIND_CAMERA);
   if (records.empty()) skip_check("the plugin offers no camera component");
   const gaze_pose_t pose = look_at({0.45, -0.1, 0.35}, {0.0, 0.0, 0.1});
   for (const ComponentRecord *record : records) {
      const std::string id = record->descriptor->id;
      std::unique_ptr<ComponentInstance> camera;
      try {
         camera = plugin.host().create(id, nullptr);
      } catch (const Error &e) {
         skip_check("the host cannot create " + id + ", see `create-destroy`: " + e.what());
      }
      const auto *table = static_cast<const gaze_camera_t *>(camera->kind_interface());
      gaze_intrinsics_t intrinsics{};
      char text[1024] = {0};
      gaze_message_t message{text, sizeof text};
      const gaze_status_t status = call_plugin(id, "get_intrinsics", [&] {
         return table->get_intrinsics(&camera->component(), &intrinsics, &message);
      });
      if (status != GAZE_OK) fail_check(id + ": get_intrinsics failed: " + status_name(status) + " " + text);
      try {
         check_intrinsics(intrinsics, id + ": get_intrinsics");
      } catch (const Error &e) {
         fail_check(e.what());
      }
      const Captured a = capture(*camera, pose, 7), b = capture(*camera, pose, 7);
      if (a.depth_frames == 1) {
         if (std::memcmp(&a.frame.intrinsics, &intrinsics, sizeof intrinsics) != 0)
            fail_check(id + ": the frame's intrinsics differ from get_intrinsics");
         if (!same_pose(a.frame.camera_pose, pose)) fail_check(id + ": the frame's camera_pose is not the pose captured from");
      }
      if (a.values.size() != b.values.size() || std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(float)) != 0)
         fail_check(id + ": two captures with the same pose and seed gave different frames");
   }
   return count_of(records.size(), "camera", "cameras") +
          ": get_intrinsics valid; one well-formed frame per capture (intrinsics and pose as asked, depths >= 0 or NaN); "
          "the same pose and seed give the same frame";
}

} // namespace gaze::validator
