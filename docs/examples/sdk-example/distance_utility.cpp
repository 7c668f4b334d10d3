// org.example.utility.distance: a third-party view utility in C++ with the gaze SDK. It prefers
// views whose camera is close to a target point (the score is minus the distance, in metres), a
// stand-in for "stay near the object". The SDK writes the C tables and the noexcept trampolines: an
// exception thrown here reaches the host as a status with its message, never as an unwinding.
#include <gaze/sdk/plugin.hpp>

#include <cmath>

namespace {

const char *const kFeatures[] = {GAZE_FEATURE_DETERMINISTIC, GAZE_FEATURE_REENTRANT, nullptr};

// The host validates every config against these (type, range) and fills in the defaults.
const gaze_param_descriptor_t kParams[] = {
   {"target_x", GAZE_PARAM_NUMBER, "0", -10.0, 10.0, nullptr, "target point x, metres (world frame)"},
   {"target_y", GAZE_PARAM_NUMBER, "0", -10.0, 10.0, nullptr, "target point y, metres"},
   {"target_z", GAZE_PARAM_NUMBER, "0", -10.0, 10.0, nullptr, "target point z, metres above the table"},
};

class DistanceUtility final : public gaze::sdk::Utility {
public:
   static const gaze_component_descriptor_t descriptor;

   DistanceUtility(const gaze_host_t *host, const gaze::sdk::Config &config)
       : Utility(host), target_{config.value("target_x", 0.0), config.value("target_y", 0.0),
                                config.value("target_z", 0.0)} {}

   // Reads only target_, fixed since construction: safe from several threads ("reentrant").
   void evaluate(const gaze_utility_query_t &query, double *scores) override {
      for (uint32_t i = 0; i < query.view_count; ++i) {
         const gaze_vec3_t &p = query.views[i].pose.position;
         scores[i] = -std::sqrt((p.x - target_.x) * (p.x - target_.x) + (p.y - target_.y) * (p.y - target_.y) +
                                (p.z - target_.z) * (p.z - target_.z));
         if (!std::isfinite(scores[i]))
            throw gaze::sdk::Error(GAZE_ERROR_INVALID_ARGUMENT, "view " + std::to_string(i) + " has no finite position");
      }
   }

private:
   gaze_vec3_t target_;
};

const gaze_component_descriptor_t DistanceUtility::descriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_UTILITY,
   "org.example.utility.distance",
   "Distance-to-target utility (example)",
   "Example Org",
   "1.0.0",
   "Prefers views whose camera is close to a target point; an example of an SDK plugin.",
   kFeatures,
   kParams,
   sizeof kParams / sizeof kParams[0],
};

} // namespace

GAZE_SDK_PLUGIN(DistanceUtility)
