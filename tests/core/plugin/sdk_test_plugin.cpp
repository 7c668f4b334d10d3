// A plugin written with the SDK whose utility misbehaves on request, so tests can see what the
// trampolines make of each failure. Never installed.
#include <gaze/sdk/plugin.hpp>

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

} // namespace

GAZE_SDK_PLUGIN(Misbehaving, FixedCamera)
