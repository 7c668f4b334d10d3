// gaze.grasp.oneshot: Kopicki et al.'s one-shot learning and generation of dexterous grasps
// (IJRR 2016), re-implemented (docs/grasping.md). Learned models come from files; plan() builds the
// query densities on Γ, generates, and pushes the ranked grasps.
#include "core/common/error.h"
#include "plugins/grasp-oneshot/oneshot_options.h"

#include <gaze/sdk/cloud.hpp>
#include <gaze/sdk/plugin.hpp>
#include <gaze/sdk/shipped.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

namespace {

using gaze::sdk::Config;
using gaze::sdk::Error;

const char *const kFeatures[] = {GAZE_FEATURE_DETERMINISTIC, nullptr};

/// An address inside this plugin, for gaze::sdk::shipped_path.
void anchor() {}

std::filesystem::path shipped(const char *what, const char *source_tree) {
   return gaze::sdk::shipped_path(reinterpret_cast<const void *>(&anchor), what, source_tree);
}

gaze::HandModel hand_of(const Config &config) {
   std::string path = config.contains("hand") && config["hand"].is_string() ? config["hand"].get<std::string>() : "";
   if (path.empty()) path = (shipped("hands", GAZE_ONESHOT_HANDS_DIR) / "dlr_hit2_like.json").string();
   try {
      return gaze::HandModel::load(path);
   } catch (const std::exception &e) {
      throw Error(GAZE_ERROR_CONFIG, std::string("config key \"hand\": ") + e.what());
   }
}

std::vector<std::string> model_files(const Config &config) {
   std::vector<std::string> files;
   if (config.contains("models")) {
      const Config &m = config["models"];
      if (!m.is_array()) throw Error(GAZE_ERROR_CONFIG, "config key \"models\": not an array of file names");
      for (size_t i = 0; i < m.size(); ++i) {
         if (!m[i].is_string()) throw Error(GAZE_ERROR_CONFIG, "config key \"models[" + std::to_string(i) + "]\": not a string");
         files.push_back(m[i].get<std::string>());
      }
   }
   if (!files.empty()) return files;
   const std::filesystem::path dir = shipped("grasp-models", GAZE_ONESHOT_MODELS_DIR);
   std::error_code ec;
   for (const auto &entry : std::filesystem::directory_iterator(dir, ec))
      if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path().string());
   std::sort(files.begin(), files.end());
   if (files.empty()) throw Error(GAZE_ERROR_CONFIG, "config key \"models\": empty, and no shipped model in " + dir.string());
   return files;
}

gaze::oneshot::Planner planner_of(const Config &config) {
   try {
      const gaze::oneshot::PlannerOptions options = gaze::oneshot::planner_options(config);
      std::vector<std::string> files = model_files(config);
      std::vector<gaze::oneshot::GraspModel> models;
      for (const std::string &f : files) models.push_back(gaze::oneshot::load_grasp_model(f));
      return gaze::oneshot::Planner(hand_of(config), std::move(models), std::move(files), options);
   } catch (const gaze::Error &e) {
      throw Error(e.status(), e.what());
   }
}

double time_limit_of(const Config &config) {
   return config.contains("time_limit") && config["time_limit"].is_number() ? config["time_limit"].get<double>() : 30.0;
}

class OneShotGraspSynthesizer final : public gaze::sdk::GraspSynthesizer {
public:
   static const gaze_component_descriptor_t descriptor;

   OneShotGraspSynthesizer(const gaze_host_t *host, const Config &config)
       : GraspSynthesizer(host), planner_(planner_of(config)), time_limit_(time_limit_of(config)) {}

   void plan(const gaze_grasp_query_t &query, const gaze_grasp_sink_t &sink) override {
      const auto start = std::chrono::steady_clock::now();
      const gaze::sdk::CloudCopy cloud = gaze::sdk::query_cloud(*this, query);
      if (cloud.empty()) return;
      if (!cloud.has_normals())
         throw Error(GAZE_ERROR_INVALID_ARGUMENT, "plan: Γ has no normals (the method needs normals and curvatures)");
      const std::vector<gaze::oneshot::FeaturePoint> features = gaze::oneshot::feature_cloud(
          cloud.positions.data(), 3, cloud.normals.data(), 3, cloud.has_curvatures() ? cloud.curvatures.data() : nullptr,
          5, cloud.size());
      const double limit = query.time_limit > 0 ? query.time_limit : time_limit_;
      const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(limit));
      std::vector<gaze::GraspRecord> grasps;
      gaze::oneshot::PlanReport report;
      try {
         grasps = planner_.plan(features, query.seed, query.max_grasps, deadline, &report);
      } catch (const gaze::Error &e) {
         throw Error(e.status(), std::string("plan: ") + e.what());
      }
      for (const gaze::GraspRecord &g : grasps) {
         const gaze_grasp_t view = g.view();
         const gaze_status_t status = sink.push(&sink, &view);
         if (status != GAZE_OK) throw Error(status, "plan: the host refused a grasp");
      }
      log(GAZE_LOG_DEBUG, "gaze.grasp.oneshot: " + std::to_string(grasps.size()) + " grasps on " +
                              std::to_string(features.size()) + " points");
      for (const std::string &line : report.lift_checks) log(GAZE_LOG_INFO, "gaze.grasp.oneshot: " + line);
      if (report.time_cut)
         log(GAZE_LOG_WARNING, "the time limit (" + std::to_string(limit) +
                                   " s) cut the search; these grasps depend on the machine's speed, not on the seed alone");
   }

private:
   gaze::oneshot::Planner planner_;
   double time_limit_;
};

size_t param_count() {
   size_t n = 0;
   gaze::oneshot::oneshot_params(&n);
   return n;
}

const gaze_component_descriptor_t OneShotGraspSynthesizer::descriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_GRASP_SYNTHESIZER,
   "gaze.grasp.oneshot",
   "One-shot learned dexterous grasps (Kopicki et al. 2016)",
   "gaze",
   "1.0.0",
   "Learns grasp types from one demonstration each (contact models per hand link, a configuration model) and "
   "generates ranked grasps on a new object cloud by query densities, simulated annealing of the product of "
   "experts with a collision cost, NLopt polish and clustering.",
   kFeatures,
   [] {
      size_t n = 0;
      return gaze::oneshot::oneshot_params(&n);
   }(),
   static_cast<uint32_t>(param_count()),
};

} // namespace

GAZE_SDK_PLUGIN(OneShotGraspSynthesizer)
