#include "core/plugin/grasp_call.h"

#include "core/common/error.h"
#include "core/common/grasp_check.h"
#include "core/common/message.h"
#include "core/plugin/plugin_call.h"

#include <cmath>
#include <exception>
#include <string>

namespace gaze {

namespace {

/// Weights of one grasp sum to 1 (types.h); float rounding of a producer's normalisation is tolerated.
constexpr double kWeightSumTolerance = 1e-6;

struct Collected {
   uint32_t max_grasps = 0;
   std::vector<OwnedGrasp> grasps;
   std::string problem;
   gaze_status_t problem_status = GAZE_ERROR_PLUGIN_FAULT;  ///< out of memory when the host failed
};

std::string grasp_problem(const Collected &c, const gaze_grasp_t *g) {
   const std::string what = "grasp " + std::to_string(c.grasps.size());
   if (!g) return what + " is NULL";
   try {
      check_grasp(*g, what);
   } catch (const Error &e) {
      return e.what();
   }
   if (!g->grasp_type) return what + ": grasp_type is NULL";
   if (std::isnan(g->log_likelihood)) return what + ": log_likelihood is NaN";
   if (!c.grasps.empty() && g->log_likelihood > c.grasps.back().view().log_likelihood)
      return what + ": log_likelihood " + std::to_string(g->log_likelihood) + " is higher than the grasp before it (" +
             std::to_string(c.grasps.back().view().log_likelihood) + "); grasps are pushed best first";
   if (g->contact_count > 0) {
      double sum = 0.0;
      for (uint32_t i = 0; i < g->contact_count; ++i) sum += g->contacts[i].weight;
      if (std::fabs(sum - 1.0) > kWeightSumTolerance)
         return what + ": contact weights sum to " + std::to_string(sum) + ", expected 1";
   }
   if (c.max_grasps > 0 && c.grasps.size() >= c.max_grasps)
      return what + ": more grasps than max_grasps (" + std::to_string(c.max_grasps) + ")";
   return "";
}

/// Called from the plugin's C frames: nothing may escape. A bad grasp stops the synthesizer.
gaze_status_t take_grasp(const gaze_grasp_sink_t *sink, const gaze_grasp_t *grasp) noexcept {
   auto *c = static_cast<Collected *>(sink->context);
   if (!c->problem.empty()) return GAZE_ERROR_INVALID_ARGUMENT;
   try {
      c->problem = grasp_problem(*c, grasp);
      if (!c->problem.empty()) return GAZE_ERROR_INVALID_ARGUMENT;
      c->grasps.emplace_back(*grasp);
      return GAZE_OK;
   } catch (const std::exception &e) {
      c->problem = std::string("the host could not take the grasp: ") + e.what();
   } catch (...) {
      c->problem = "the host could not take the grasp";
   }
   c->problem_status = GAZE_ERROR_OUT_OF_MEMORY;
   return GAZE_ERROR_OUT_OF_MEMORY;
}

void check_query(const gaze_grasp_query_t &q) {
   if (!std::isfinite(q.time_limit)) fail(GAZE_ERROR_INVALID_ARGUMENT, "query.time_limit is not finite");
   if (!q.cloud) return;
   const gaze_cloud_t &cloud = *q.cloud;
   if (cloud.count > 0 && !cloud.positions) fail(GAZE_ERROR_INVALID_ARGUMENT, "query.cloud.positions is NULL with a count");
   const uint64_t stride = cloud.stride ? cloud.stride : 3 * sizeof(float);
   if (stride < 3 * sizeof(float) || stride % sizeof(float) != 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "query.cloud.stride " + std::to_string(cloud.stride) + " is not a whole number of floats ≥ 3");
   const uint64_t step = stride / sizeof(float);
   for (uint64_t i = 0; i < cloud.count; ++i)
      for (int a = 0; a < 3; ++a)
         if (!std::isfinite(cloud.positions[i * step + a]))
            fail(GAZE_ERROR_INVALID_ARGUMENT, "query.cloud point " + std::to_string(i) + " is not finite");
}

} // namespace

std::vector<OwnedGrasp> plan_grasps(const ComponentInstance &synthesizer, const gaze_grasp_query_t &query) {
   if (synthesizer.descriptor().kind != GAZE_KIND_GRASP_SYNTHESIZER)
      fail(GAZE_ERROR_INVALID_ARGUMENT, synthesizer.id() + " is not a grasp synthesizer");
   const auto &table = *static_cast<const gaze_grasp_synthesizer_t *>(synthesizer.kind_interface());
   check_query(query);
   Collected collected;
   collected.max_grasps = query.max_grasps;
   const gaze_grasp_sink_t sink{&collected, take_grasp};
   MessageBuffer message;
   gaze_status_t status;
   {
      auto guard = synthesizer.call_guard();
      status = call_plugin(synthesizer.id(), "plan", [&] { return table.plan(&synthesizer.component(), &query, &sink, message.get()); });
   }
   if (!collected.problem.empty())
      fail(collected.problem_status, synthesizer.id() + ": plan pushed a malformed grasp: " + collected.problem);
   if (status != GAZE_OK) fail(known_error(status), synthesizer.id() + ": plan failed: " + message.text_or(status_name(status)));
   return std::move(collected.grasps);
}

} // namespace gaze
