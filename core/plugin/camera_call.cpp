#include "core/plugin/camera_call.h"

#include "core/common/error.h"
#include "core/common/message.h"
#include "core/common/pose_check.h"
#include "core/plugin/plugin_call.h"

#include <cmath>
#include <exception>
#include <string>

namespace gaze {

namespace {

/// What the sink saw; the checks run after the plugin returns, so a malformed frame is named once.
struct Collected {
   int pushes = 0;
   std::string problem;
   CapturedFrame frame;
};

/// Sink functions are called from the plugin's C frames: nothing may escape them.
template <class Body>
gaze_status_t contained(Collected *c, Body &&body) noexcept {
   try {
      return body();
   } catch (const std::exception &e) {
      c->problem = std::string("the host could not take the frame: ") + e.what();
   } catch (...) {
      c->problem = "the host could not take the frame";
   }
   return GAZE_ERROR_OUT_OF_MEMORY;
}

gaze_status_t copy_depth(Collected *c, const gaze_depth_frame_t *f) {
   if (++c->pushes > 1 || !f) return GAZE_OK;
   const gaze_intrinsics_t &k = f->intrinsics;
   try {
      check_intrinsics(k, "the frame's intrinsics");
   } catch (const Error &e) {
      c->problem = e.what();
      return GAZE_OK;
   }
   if (!f->depth || f->row_stride < static_cast<uint64_t>(k.width) * sizeof(float) || f->row_stride % sizeof(float) != 0) {
      c->problem = "the depth frame has a NULL depth or a row_stride that is not a whole row of floats";
      return GAZE_OK;
   }
   CapturedFrame &out = c->frame;
   out.intrinsics = k;
   out.camera_pose = f->camera_pose;
   out.depth.resize(static_cast<size_t>(k.width) * k.height);
   const size_t stride = f->row_stride / sizeof(float);
   for (uint32_t r = 0; r < k.height; ++r)
      for (uint32_t col = 0; col < k.width; ++col) {
         const float z = f->depth[r * stride + col];
         if (z < 0.0f && c->problem.empty())
            c->problem = "pixel (" + std::to_string(col) + ", " + std::to_string(r) + ") has a negative depth";
         out.depth[static_cast<size_t>(r) * k.width + col] = z;
      }
   return GAZE_OK;
}

gaze_status_t copy_cloud(Collected *c, const gaze_cloud_t *cloud) {
   if (++c->pushes > 1 || !cloud) return GAZE_OK;
   if (cloud->count > 0 && !cloud->positions) {
      c->problem = "the cloud has positions NULL with a count";
      return GAZE_OK;
   }
   const gaze_vec3_t &o = cloud->sensor_origin;
   if (!(std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z))) c->problem = "the cloud's sensor origin is not finite";
   CapturedFrame &out = c->frame;
   out.is_cloud = true;
   out.sensor_origin = o;
   const size_t stride = cloud->stride ? cloud->stride / sizeof(float) : 3;
   out.positions.reserve(cloud->count * 3);
   for (uint64_t i = 0; i < cloud->count; ++i)
      for (int a = 0; a < 3; ++a) out.positions.push_back(cloud->positions[i * stride + a]);
   return GAZE_OK;
}

gaze_status_t take_depth(const gaze_frame_sink_t *sink, const gaze_depth_frame_t *f) {
   auto *c = static_cast<Collected *>(sink->context);
   return contained(c, [&] { return copy_depth(c, f); });
}

gaze_status_t take_cloud(const gaze_frame_sink_t *sink, const gaze_cloud_t *cloud) {
   auto *c = static_cast<Collected *>(sink->context);
   return contained(c, [&] { return copy_cloud(c, cloud); });
}

const gaze_camera_t &table_of(const ComponentInstance &camera) {
   if (camera.descriptor().kind != GAZE_KIND_CAMERA) fail(GAZE_ERROR_INVALID_ARGUMENT, camera.id() + " is not a camera");
   return *static_cast<const gaze_camera_t *>(camera.kind_interface());
}

} // namespace

gaze_intrinsics_t camera_intrinsics(const ComponentInstance &camera) {
   const gaze_camera_t &table = table_of(camera);
   gaze_intrinsics_t k{};
   MessageBuffer message;
   const gaze_status_t status = call_plugin(camera.id(), "get_intrinsics", [&] {
      return table.get_intrinsics(&camera.component(), &k, message.get());
   });
   if (status != GAZE_OK) fail(known_error(status), camera.id() + ": get_intrinsics failed: " + message.text_or(status_name(status)));
   try {
      check_intrinsics(k, camera.id() + ": get_intrinsics");
   } catch (const Error &e) {
      fail(GAZE_ERROR_PLUGIN_FAULT, e.what());
   }
   return k;
}

CapturedFrame capture_frame(const ComponentInstance &camera, const gaze_pose_t &camera_pose, uint64_t seed) {
   const gaze_camera_t &table = table_of(camera);
   check_pose(camera_pose, "camera_pose");
   Collected collected;
   const gaze_frame_sink_t sink{&collected, take_depth, take_cloud};
   MessageBuffer message;
   gaze_status_t status;
   {
      auto guard = camera.call_guard();
      status = call_plugin(camera.id(), "capture", [&] {
         return table.capture(&camera.component(), &camera_pose, seed, &sink, message.get());
      });
   }
   if (!collected.problem.empty() && status != GAZE_OK) fail(GAZE_ERROR_OUT_OF_MEMORY, camera.id() + ": capture: " + collected.problem);
   if (status != GAZE_OK) fail(known_error(status), camera.id() + ": capture failed: " + message.text_or(status_name(status)));
   if (collected.pushes != 1)
      fail(GAZE_ERROR_PLUGIN_FAULT, camera.id() + ": capture pushed " + std::to_string(collected.pushes) +
                                        " frames; a capture pushes exactly one");
   if (!collected.problem.empty()) fail(GAZE_ERROR_PLUGIN_FAULT, camera.id() + ": capture: " + collected.problem);
   return std::move(collected.frame);
}

} // namespace gaze
