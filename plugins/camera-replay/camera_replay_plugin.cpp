// gaze.camera.replay: serves the frames of a recorded session (`gaze.session/1`, docs/replay.md)
// for the poses they were recorded at, so a recorded real-robot session runs through the same
// pipeline as the simulated camera. Everything is read and checked when the component is created;
// afterwards the session is immutable, so captures may run on several threads at once.
#include "plugins/camera-replay/replay_session.h"

#include <gaze/sdk/plugin.hpp>

#include <cmath>
#include <memory>
#include <string>

namespace {

using gaze::sdk::Config;
using gaze::sdk::Error;
namespace replay = gaze::camera_replay;

const char *const kFeatures[] = {GAZE_FEATURE_DETERMINISTIC, GAZE_FEATURE_REENTRANT, nullptr};

const gaze_param_descriptor_t kParams[] = {
   {"session", GAZE_PARAM_STRING, "\"\"", 0.0, 0.0, nullptr,
    "path of a gaze.session/1 folder or its session.json; \"\": no frames (every capture is GAZE_ERROR_NOT_FOUND) and "
    "the Carmine's intrinsics"},
   {"position_tolerance", GAZE_PARAM_NUMBER, "0.001", 0.0, 1.0, nullptr,
    "metres a requested camera position may lie from a recorded one"},
   {"angle_tolerance", GAZE_PARAM_NUMBER, "0.002", 0.0, M_PI, nullptr,
    "radians a requested camera orientation may turn from a recorded one (0.002: 1 mm at 0.5 m)"},
};

[[noreturn]] void refuse(const std::string &key, const std::string &what) {
   throw Error(GAZE_ERROR_CONFIG, "config key \"" + key + "\": " + what);
}

void check_keys(const Config &config) {
   for (const auto &item : config.items()) {
      bool known = false;
      for (const gaze_param_descriptor_t &p : kParams) known = known || item.key() == p.name;
      if (!known) refuse(item.key(), "unknown key (known keys: session, position_tolerance, angle_tolerance)");
   }
}

/// The number under `key`, or `fallback`, within [lo, hi]. The host has checked it; a factory
/// called directly has not.
double number_param(const Config &config, const char *key, double fallback, double lo, double hi) {
   if (!config.contains(key)) return fallback;
   const Config &v = config[key];
   if (!v.is_number()) refuse(key, "expected a number, got " + v.dump());
   const double d = v.get<double>();
   if (!(d >= lo && d <= hi)) refuse(key, v.dump() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
   return d;
}

replay::PoseTolerance tolerance_of(const Config &config) {
   check_keys(config);
   replay::PoseTolerance t;
   t.position = number_param(config, "position_tolerance", t.position, 0.0, 1.0);
   t.angle = number_param(config, "angle_tolerance", t.angle, 0.0, M_PI);
   return t;
}

std::unique_ptr<replay::ReplaySession> session_of(const Config &config) {
   if (!config.contains("session")) return std::make_unique<replay::ReplaySession>();
   const Config &v = config["session"];
   if (!v.is_string()) refuse("session", "expected a path, got " + v.dump());
   const std::string path = v.get<std::string>();
   if (path.empty()) return std::make_unique<replay::ReplaySession>();
   try {
      return std::make_unique<replay::ReplaySession>(path);
   } catch (const Error &e) {
      throw Error(e.status(), "config key \"session\": " + std::string(e.what()));
   }
}

std::string pose_problem(const gaze_pose_t &pose) {
   const gaze_vec3_t &p = pose.position;
   const gaze_quat_t &q = pose.orientation;
   if (!std::isfinite(p.x)) return "camera_pose.position.x is not finite";
   if (!std::isfinite(p.y)) return "camera_pose.position.y is not finite";
   if (!std::isfinite(p.z)) return "camera_pose.position.z is not finite";
   if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w)))
      return "camera_pose.orientation is not finite";
   const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
   if (!(std::fabs(norm - 1.0) <= 1e-3))
      return "camera_pose.orientation: |q| = " + std::to_string(norm) + " is not a unit quaternion (within 1e-3 of 1)";
   return {};
}

class ReplayCameraComponent final : public gaze::sdk::Camera {
public:
   static const gaze_component_descriptor_t descriptor;

   ReplayCameraComponent(const gaze_host_t *host, const Config &config)
       : Camera(host), tolerance_(tolerance_of(config)), session_(session_of(config)) {}

   void init() override {
      size_t clouds = 0;
      for (const replay::RecordedFrame &f : session_->frames()) clouds += f.is_cloud;
      const gaze_intrinsics_t &k = session_->intrinsics();
      log(GAZE_LOG_INFO, (session_->index_path().empty() ? std::string("no session") : session_->index_path()) + ": " +
                            std::to_string(session_->frames().size()) + " frames (" + std::to_string(clouds) + " clouds), " +
                            std::to_string(k.width) + " x " + std::to_string(k.height));
   }

   gaze_intrinsics_t intrinsics() const override { return session_->intrinsics(); }

   void capture(const gaze_pose_t &pose, uint64_t, const gaze_frame_sink_t &sink) override {
      const std::string problem = pose_problem(pose);
      if (!problem.empty()) throw Error(GAZE_ERROR_INVALID_ARGUMENT, "capture: " + problem);
      const replay::RecordedFrame &recorded = session_->frame_at(pose, tolerance_);
      gaze_status_t status;
      if (recorded.is_cloud) {
         if (!sink.push_cloud)
            throw Error(GAZE_ERROR_INVALID_ARGUMENT, "capture: the sink's push_cloud is NULL; this frame is a recorded cloud");
         gaze_cloud_t cloud{};
         cloud.count = recorded.points.size() / 3;
         cloud.stride = 3 * sizeof(float);
         cloud.positions = recorded.points.empty() ? nullptr : recorded.points.data();
         cloud.sensor_origin = recorded.pose.position;
         status = sink.push_cloud(&sink, &cloud);
      } else {
         if (!sink.push_depth)
            throw Error(GAZE_ERROR_INVALID_ARGUMENT, "capture: the sink's push_depth is NULL; this frame is a depth image");
         gaze_depth_frame_t frame{};
         frame.intrinsics = session_->intrinsics();
         frame.camera_pose = recorded.pose;  // where the depths were measured from, within tolerance of `pose`
         frame.depth = recorded.depth.data();
         frame.row_stride = static_cast<uint64_t>(frame.intrinsics.width) * sizeof(float);
         status = sink.push_depth(&sink, &frame);
      }
      if (status != GAZE_OK) throw Error(status, "capture: the sink refused the frame with status " + std::to_string(status));
   }

private:
   replay::PoseTolerance tolerance_;
   std::unique_ptr<const replay::ReplaySession> session_;
};

const gaze_component_descriptor_t ReplayCameraComponent::descriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_CAMERA,
   "gaze.camera.replay",
   "Recorded-session depth camera",
   "gaze",
   "1.0.0",
   "Serves the depth images or clouds of a recorded gaze.session/1 folder for the camera poses they were recorded at.",
   kFeatures,
   kParams,
   sizeof kParams / sizeof kParams[0],
};

} // namespace

GAZE_SDK_PLUGIN(ReplayCameraComponent)
