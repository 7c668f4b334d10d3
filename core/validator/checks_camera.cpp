// The behaviour check of cameras: each capture pushes exactly one well-formed frame (the host's own
// checks of core/plugin/camera_call.h: valid intrinsics, no negative depth, a finite cloud origin),
// with get_intrinsics' intrinsics and the requested pose, and the same pose and seed give the same
// frame. A camera that serves recordings (gaze.camera.replay) has frames only at the poses it
// recorded, and none without a config: GAZE_ERROR_NOT_FOUND with a message, given the same way
// twice, is a well-formed answer; when every camera answers so, the check is skipped with the reason.
#include "core/validator/checks.h"

#include "core/common/error.h"
#include "core/plugin/camera_call.h"
#include "core/plugin/plugin_host.h"
#include "core/validator/check.h"
#include "core/validator/hosted_plugin.h"
#include "core/validator/view_sets.h"

#include <cstring>
#include <string>
#include <vector>

namespace gaze::validator {

namespace {

/// The host's checked capture (core/plugin/camera_call.h); its refusals end the check as failed.
CapturedFrame capture(const ComponentInstance &camera, const gaze_pose_t &pose, uint64_t seed) {
   try {
      return capture_frame(camera, pose, seed);
   } catch (const Error &e) {
      fail_check(std::string(e.what()) + " [" + status_name(e.status()) + "]");
   }
}

/// The message of a capture that reports "no frame at this pose" (GAZE_ERROR_NOT_FOUND), or "" when
/// the capture gives a frame. Any other refusal ends the check as failed.
std::string no_frame_reason(const ComponentInstance &camera, const gaze_pose_t &pose, uint64_t seed) {
   try {
      capture_frame(camera, pose, seed);
      return {};
   } catch (const Error &e) {
      if (e.status() != GAZE_ERROR_NOT_FOUND) fail_check(std::string(e.what()) + " [" + status_name(e.status()) + "]");
      return e.what();
   }
}

bool same_pose(const gaze_pose_t &a, const gaze_pose_t &b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_values(const std::vector<float> &a, const std::vector<float> &b) {
   return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

} // namespace

std::string check_camera_capture(const std::string &path) {
   HostedPlugin plugin(path);
   const auto records = plugin.of_kind(GAZE_KIND_CAMERA);
   if (records.empty()) skip_check("the plugin offers no camera component");
   const gaze_pose_t pose = look_at({0.45, -0.1, 0.35}, {0.0, 0.0, 0.1});
   std::vector<std::string> without_frame;
   for (const ComponentRecord *record : records) {
      const std::string id = record->descriptor->id;
      std::unique_ptr<ComponentInstance> camera;
      try {
         camera = plugin.host().create(id, nullptr);
      } catch (const Error &e) {
         skip_check("the host cannot create " + id + ", see `create-destroy`: " + e.what());
      }
      gaze_intrinsics_t intrinsics{};
      try {
         intrinsics = camera_intrinsics(*camera);
      } catch (const Error &e) {
         fail_check(std::string(e.what()) + " [" + status_name(e.status()) + "]");
      }
      const std::string reason = no_frame_reason(*camera, pose, 7);
      if (!reason.empty()) {
         if (no_frame_reason(*camera, pose, 7).empty())
            fail_check(id + ": the first capture gave GAZE_ERROR_NOT_FOUND, the second at the same pose and seed a frame");
         without_frame.push_back(reason);
         continue;
      }
      const CapturedFrame a = capture(*camera, pose, 7), b = capture(*camera, pose, 7);
      if (!a.is_cloud) {
         if (std::memcmp(&a.intrinsics, &intrinsics, sizeof intrinsics) != 0)
            fail_check(id + ": the frame's intrinsics differ from get_intrinsics");
         if (!same_pose(a.camera_pose, pose)) fail_check(id + ": the frame's camera_pose is not the pose captured from");
      }
      if (a.is_cloud != b.is_cloud || !same_values(a.depth, b.depth) || !same_values(a.positions, b.positions))
         fail_check(id + ": two captures with the same pose and seed gave different frames");
   }
   if (without_frame.size() == records.size())
      skip_check("no camera has a frame at the validator's pose (GAZE_ERROR_NOT_FOUND, as a replay camera without a "
                 "recording there answers): " + without_frame.front());
   return count_of(records.size() - without_frame.size(), "camera", "cameras") +
          (without_frame.empty() ? "" : " (" + std::to_string(without_frame.size()) + " without a frame at the pose)") +
          ": get_intrinsics valid; one well-formed frame per capture (intrinsics and pose as asked, depths >= 0 or NaN); "
          "the same pose and seed give the same frame";
}

} // namespace gaze::validator
