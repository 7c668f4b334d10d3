// gaze.utility.random: the paper's random baseline as a utility. Each view gets a score uniform in
// [0, 1), a pure function of (config seed, query seed, view index), so picking the best unvisited
// view is a uniform random choice from Ξ − V that is reproducible from the seed.
#include <gaze/sdk/plugin.hpp>

#include <cstdint>

namespace {

/// SplitMix64: a full-period 64-bit mixer; good enough to decorrelate neighbouring indices.
uint64_t mix(uint64_t x) {
   x += 0x9e3779b97f4a7c15ULL;
   x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
   x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
   return x ^ (x >> 31);
}

const char *const kFeatures[] = {GAZE_FEATURE_DETERMINISTIC, GAZE_FEATURE_REENTRANT, nullptr};

const gaze_param_descriptor_t kParams[] = {
   {"seed", GAZE_PARAM_INTEGER, "0", 0.0, 9007199254740991.0, nullptr,
    "mixed with each query's seed: instances with other seeds draw independent scores"},
};

class RandomUtility final : public gaze::sdk::Utility {
public:
   static const gaze_component_descriptor_t descriptor;

   RandomUtility(const gaze_host_t *host, const gaze::sdk::Config &config)
       : Utility(host), seed_(config.value("seed", uint64_t{0})) {}

   void evaluate(const gaze_utility_query_t &query, double *scores) override {
      const uint64_t stream = mix(mix(seed_) ^ query.seed);
      for (uint32_t i = 0; i < query.view_count; ++i) {
         // The top 53 bits give every double in [0, 1) on a grid of 2^-53.
         scores[i] = static_cast<double>(mix(stream + i) >> 11) * 0x1.0p-53;
      }
   }

private:
   uint64_t seed_;
};

const gaze_component_descriptor_t RandomUtility::descriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_UTILITY,
   "gaze.utility.random",
   "Random view utility",
   "gaze",
   "1.0.0",
   "Uniform random scores in [0, 1) from the seed: the random baseline of the paper.",
   kFeatures,
   kParams,
   sizeof kParams / sizeof kParams[0],
};

} // namespace

GAZE_SDK_PLUGIN(RandomUtility)
