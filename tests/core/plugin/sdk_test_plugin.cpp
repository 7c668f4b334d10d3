// A plugin written with the SDK whose utility misbehaves on request, so tests can see what the
// trampolines make of each failure. Never installed.
#include <gaze/sdk/cloud.hpp>
#include <gaze/sdk/plugin.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

const char *const kModes[] = {"ok", "throw-runtime", "throw-gaze-error", "nan", nullptr};
const char *const kNoFeatures[] = {nullptr};

const gaze_param_descriptor_t kParams[] = {
   {"mode", GAZE_PARAM_STRING, "\"ok\"", 0, 0, kModes, "what evaluate does"},
   {"fail_create", GAZE_PARAM_BOOLEAN, "false", 0, 0, nullptr, "the constructor throws a config error"},
   {"fail_init", GAZE_PARAM_BOOLEAN, "false", 0, 0, nullptr, "init throws"},
   {"scale", GAZE_PARAM_NUMBER, "0.5", 0.0, 10.0, nullptr, "score = scale * view index"},
};

class Misbehaving final : public gaze::sdk::Utility {
public:
   static const gaze_component_descriptor_t descriptor;

   Misbehaving(const gaze_host_t *host, const gaze::sdk::Config &config)
       : Utility(host), mode_(config.at("mode").get<std::string>()), fail_init_(config.at("fail_init").get<bool>()),
         scale_(config.at("scale").get<double>()) {
      if (config.at("fail_create").get<bool>())
         throw gaze::sdk::Error(GAZE_ERROR_CONFIG, "fail_create was set, so the constructor refuses");
   }

   void init() override {
      if (fail_init_) throw std::runtime_error("init refused because fail_init was set");
      log(GAZE_LOG_INFO, "initialised in mode " + mode_);
   }

   void evaluate(const gaze_utility_query_t &query, double *scores) override {
      if (mode_ == "throw-runtime") throw std::runtime_error("evaluate threw std::runtime_error on purpose");
      if (mode_ == "throw-gaze-error") throw gaze::sdk::Error(GAZE_ERROR_NOT_AVAILABLE, "evaluate needs a world");
      for (uint32_t i = 0; i < query.view_count; ++i) scores[i] = scale_ * i;
      if (mode_ == "nan" && query.view_count > 2) scores[2] = std::numeric_limits<double>::quiet_NaN();
   }

private:
   std::string mode_;
   bool fail_init_;
   double scale_;
};

const gaze_component_descriptor_t Misbehaving::descriptor = {
   GAZE_ABI_VERSION_INIT, GAZE_KIND_UTILITY, "gaze.test.sdk-utility", "SDK test utility", "gaze tests", "0.0.1",
   "Scores view i with scale * i, or fails as its mode says.", kNoFeatures, kParams, sizeof kParams / sizeof kParams[0]};

class FixedCamera final : public gaze::sdk::Camera {
public:
   static const gaze_component_descriptor_t descriptor;
   FixedCamera(const gaze_host_t *host, const gaze::sdk::Config &) : Camera(host) {}
   gaze_intrinsics_t intrinsics() const override { return {4, 3, 2.0, 2.0, 1.5, 1.0, 0.1, 2.0}; }
   void capture(const gaze_pose_t &pose, uint64_t, const gaze_frame_sink_t &sink) override {
      const float depth[12] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
      const gaze_depth_frame_t frame = {intrinsics(), pose, depth, 4 * sizeof(float)};
      if (sink.push_depth(&sink, &frame) != GAZE_OK) throw gaze::sdk::Error(GAZE_ERROR_FAILED, "sink refused the frame");
   }
};

const gaze_component_descriptor_t FixedCamera::descriptor = {
   GAZE_ABI_VERSION_INIT, GAZE_KIND_CAMERA, "gaze.test.sdk-camera", "SDK test camera", "gaze tests", "0.0.1",
   "A 4x3 depth camera that sees a wall at 1 m.", kNoFeatures, nullptr, 0};

const char *const kGraspModes[] = {"ok", "none", "unranked", "nan-normal", "weights", "ignore-max", "cloud-size", nullptr};
const gaze_param_descriptor_t kGraspParams[] = {
   {"mode", GAZE_PARAM_STRING, "\"ok\"", 0, 0, kGraspModes, "what plan pushes"},
};

/// Pushes three two-contact grasps ranked -1, -2, -3 (or breaks a rule as its mode says).
class ScriptedSynthesizer final : public gaze::sdk::GraspSynthesizer {
public:
   static const gaze_component_descriptor_t descriptor;
   ScriptedSynthesizer(const gaze_host_t *host, const gaze::sdk::Config &config)
       : GraspSynthesizer(host), mode_(config.at("mode").get<std::string>()) {}

   void plan(const gaze_grasp_query_t &query, const gaze_grasp_sink_t &sink) override {
      if (mode_ == "none") return;
      if (mode_ == "cloud-size") return push_cloud_size(query, sink);
      const uint32_t count = mode_ == "ignore-max" ? 5 : (query.max_grasps ? std::min<uint32_t>(query.max_grasps, 3) : 3);
      for (uint32_t i = 0; i < count; ++i) {
         const double joints[2] = {0.1 * i, 0.2};
         gaze_waypoint_t waypoint{{{0.0, 0.0, 0.1 * i}, {0, 0, 0, 1}}, joints, 2, 0, nullptr};
         gaze_contact_t contacts[2] = {{0.5, {0.01, 0, 0}, {1, 0, 0}, 3, 0}, {0.5, {-0.01, 0, 0}, {-1, 0, 0}, 7, 0}};
         if (mode_ == "weights") contacts[1].weight = 0.7;
         if (mode_ == "nan-normal" && i == 1) contacts[0].normal.x = std::numeric_limits<double>::quiet_NaN();
         const gaze_vec3_t link_normals[2] = {{1, 0, 0}, {-1, 0, 0}};
         gaze_grasp_t grasp{};
         grasp.grasp_type = "pinch";
         grasp.trajectory.waypoints = &waypoint;
         grasp.trajectory.waypoint_count = 1;
         grasp.log_likelihood = mode_ == "unranked" && i == 2 ? 5.0 : -1.0 - i;
         grasp.quality = 0.1;
         grasp.clearance = std::numeric_limits<double>::quiet_NaN();
         grasp.contacts = contacts;
         grasp.contact_count = 2;
         grasp.link_normals = link_normals;
         grasp.link_normal_count = 2;
         const gaze_status_t status = sink.push(&sink, &grasp);
         if (status != GAZE_OK) throw gaze::sdk::Error(status, "the host refused grasp " + std::to_string(i));
      }
   }

private:
   /// One grasp whose log-likelihood is minus the size of Γ as gaze::sdk::query_cloud sees it.
   void push_cloud_size(const gaze_grasp_query_t &query, const gaze_grasp_sink_t &sink) {
      const gaze::sdk::CloudCopy cloud = gaze::sdk::query_cloud(*this, query);
      gaze_waypoint_t waypoint{{{0, 0, 0}, {0, 0, 0, 1}}, nullptr, 0, 0, nullptr};
      gaze_grasp_t grasp{};
      grasp.grasp_type = cloud.has_normals() ? "with-normals" : "without-normals";
      grasp.trajectory.waypoints = &waypoint;
      grasp.trajectory.waypoint_count = 1;
      grasp.log_likelihood = -static_cast<double>(cloud.size());
      sink.push(&sink, &grasp);
   }

   std::string mode_;
};

const gaze_component_descriptor_t ScriptedSynthesizer::descriptor = {
   GAZE_ABI_VERSION_INIT, GAZE_KIND_GRASP_SYNTHESIZER, "gaze.test.sdk-grasp", "SDK test grasp synthesizer",
   "gaze tests", "0.0.1", "Pushes three fixed pinch grasps, or breaks a rule as its mode says.", kNoFeatures,
   kGraspParams, sizeof kGraspParams / sizeof kGraspParams[0]};

const char *const kRobotModes[] = {"ok", "bad-result", "unterminated", "clean-drop", nullptr};
const gaze_param_descriptor_t kRobotParams[] = {
   {"mode", GAZE_PARAM_STRING, "\"ok\"", 0, 0, kRobotModes, "what execute_grasp answers"},
};

/// Reaches everything above z = 0; "lifts" a grasp by the wrist height of its last waypoint.
class ScriptedRobot final : public gaze::sdk::Robot {
public:
   static const gaze_component_descriptor_t descriptor;
   ScriptedRobot(const gaze_host_t *host, const gaze::sdk::Config &config)
       : Robot(host), mode_(config.at("mode").get<std::string>()) {}
   bool is_reachable(const gaze_pose_t &camera_pose) const override { return camera_pose.position.z > 0.0; }
   gaze_grasp_outcome_t execute_grasp(const gaze_grasp_t &grasp, uint64_t seed) override {
      gaze_grasp_outcome_t outcome{};
      outcome.result = GAZE_GRASP_LIFTED;
      outcome.clean = 1;
      outcome.lifted_height = grasp.trajectory.waypoints[grasp.trajectory.waypoint_count - 1].wrist.position.z;
      std::snprintf(outcome.reason, sizeof outcome.reason, "lifted with seed %llu", static_cast<unsigned long long>(seed));
      if (mode_ == "bad-result") outcome.result = 9;
      if (mode_ == "unterminated") std::memset(outcome.reason, 'x', sizeof outcome.reason);
      if (mode_ == "clean-drop") outcome.result = GAZE_GRASP_DROPPED;
      return outcome;
   }

private:
   std::string mode_;
};

const gaze_component_descriptor_t ScriptedRobot::descriptor = {
   GAZE_ABI_VERSION_INIT, GAZE_KIND_ROBOT, "gaze.test.sdk-robot", "SDK test robot", "gaze tests", "0.0.1",
   "Lifts every grasp by its wrist height, or answers malformed outcomes as its mode says.", kNoFeatures,
   kRobotParams, sizeof kRobotParams / sizeof kRobotParams[0]};

} // namespace

GAZE_SDK_PLUGIN(Misbehaving, FixedCamera, ScriptedSynthesizer, ScriptedRobot)
