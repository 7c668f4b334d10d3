#include "plugins/grasp-oneshot/planner.h"

#include "core/common/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gaze::oneshot {

Planner::Planner(HandModel hand, std::vector<GraspModel> models, std::vector<std::string> model_sources,
                 PlannerOptions options)
    : hand_(std::move(hand)), models_(std::move(models)), options_(options) {
   if (models_.empty()) fail(GAZE_ERROR_CONFIG, "no grasp model");
   check_generation_options(options_.generation);
   if (options_.objective.waypoints < 10) fail(GAZE_ERROR_CONFIG, "waypoints must be ≥ 10");
   if (!(options_.collision_point_radius > 0)) fail(GAZE_ERROR_CONFIG, "collision_point_radius must be > 0");
   for (size_t m = 0; m < models_.size(); ++m)
      check_model_for_hand(models_[m], hand_, m < model_sources.size() ? model_sources[m] : "model " + std::to_string(m));
   shapes_ = std::make_unique<LinkShapes>(hand_);
   for (const GraspModel &m : models_)
      configurations_.push_back(std::make_unique<ConfigurationModel>(m, hand_, options_.configuration_bandwidth,
                                                                     options_.generation.gamma_min,
                                                                     options_.configuration_kernels));
}

Planner::~Planner() = default;

std::vector<GraspRecord> Planner::plan(const std::vector<FeaturePoint> &cloud, uint64_t seed, uint32_t max_grasps,
                                       std::chrono::steady_clock::time_point deadline, PlanReport *report) const {
   std::vector<GraspRecord> out;
   if (report) *report = PlanReport{};
   if (cloud.empty()) return out;
   const uint32_t limit = max_grasps > 0 ? max_grasps : options_.max_grasps;
   const OutputCloud output_cloud = make_output_cloud(cloud);
   const CloudCollision collision(hand_, output_cloud.positions, options_.collision_point_radius,
                                  options_.keep_above_support);
   struct Ranked {
      size_t model;
      GeneratedGrasp grasp;
   };
   std::vector<Ranked> ranked;
   std::vector<std::vector<QueryDensity>> densities(models_.size());
   std::vector<std::unique_ptr<GraspObjective>> objectives;
   // The profile's counts are the whole search's, shared among the models (so a second grasp type
   // does not double the planning time).
   GenerationOptions per_model = options_.generation;
   const auto share = [&](uint32_t count) { return std::max<uint32_t>(1, count / static_cast<uint32_t>(models_.size())); };
   per_model.seeds = share(per_model.seeds);
   per_model.selected = share(per_model.selected);
   per_model.polish_count = share(per_model.polish_count);
   for (size_t m = 0; m < models_.size(); ++m) {
      // Each model draws from its own stream, so adding a model leaves the others' grasps unchanged.
      std::mt19937_64 rng(seed * 1000003ull + m);
      for (const ContactModel &c : models_[m].contacts)
         densities[m].push_back(QueryDensity::build(c, cloud, options_.density, rng, models_[m].gravity_signed_frames));
      objectives.push_back(std::make_unique<GraspObjective>(hand_, models_[m], *configurations_[m], densities[m],
                                                            collision, options_.objective));
      // An equal share of the time left for each model still to run: the first type must not spend
      // a cut run's whole budget.
      const auto now = std::chrono::steady_clock::now();
      const auto model_deadline = deadline <= now ? deadline : now + (deadline - now) / static_cast<int>(models_.size() - m);
      bool model_cut = false;
      for (GeneratedGrasp &g : generate_grasps(*objectives.back(), per_model, rng(), model_deadline, &model_cut))
         ranked.push_back({m, std::move(g)});
      if (report && model_cut) report->time_cut = true;
   }
   // Ranked by the score per modelled link: a type with fewer links has fewer log-density terms, and
   // its summed score would outrank the others whatever the fit.
   const auto per_link = [&](const Ranked &r) {
      return r.grasp.terms.score / static_cast<double>(std::max<size_t>(1, models_[r.model].contacts.size()));
   };
   std::stable_sort(ranked.begin(), ranked.end(), [&](const Ranked &a, const Ranked &b) { return per_link(a) > per_link(b); });
   out.reserve(std::min<size_t>(ranked.size(), limit));
   for (size_t i = 0; i < ranked.size() && out.size() < limit; ++i) {
      OutputOptions output = options_.output;
      output.compute_quality = output.compute_quality && out.size() < output.quality_count;
      GraspRecord record = make_grasp_record(ranked[i].grasp, *objectives[ranked[i].model], *shapes_, output_cloud, output);
      // A hand no Γ point is near touches nothing: no grasp (the distinct selection reaches such
      // low modes on a small cloud).
      if (record.contacts.empty()) continue;
      record.log_likelihood = per_link(ranked[i]);
      out.push_back(std::move(record));
   }
   if (options_.quality_weight > 0) {
      // ε as one more expert of the product: a grasp whose ε was not computed (beyond
      // quality_count) counts as ε = 0. log_likelihood carries the combined score, so the grasps
      // stay best first by it, as the ABI wants.
      for (GraspRecord &r : out)
         r.log_likelihood += options_.quality_weight * std::log((std::isfinite(r.quality) ? r.quality : 0.0) + 1e-3);
      std::stable_sort(out.begin(), out.end(),
                       [](const GraspRecord &a, const GraspRecord &b) { return a.log_likelihood > b.log_likelihood; });
   }
   if (options_.lift_check.count > 0 && !out.empty()) {
      // The first of the best few that lifts Γ's stand-in goes first: the verdict as one more
      // expert, of weight `weight`, for the one grasp it was asked of.
      const LiftCheckResult check =
         check_lifts(hand_, output_cloud.positions, output_cloud.normals, out, options_.lift_check, deadline);
      if (report) {
         if (check.cut) report->time_cut = true;
         for (size_t i = 0; i < out.size(); ++i) {
            if (!check.verdicts[i].tried) continue;
            // One line a test; the stand-in as built keeps the plain "on Γ's stand-in" of a check
            // with one test.
            for (const LiftCheckTrial &t : check.verdicts[i].trials) {
               const std::string which = t.stand_in == "as built" ? "" : " " + t.stand_in;
               char head[192], slip[96];
               std::snprintf(head, sizeof head, "lift check: grasp %zu by score (%s, score %.3f) on Γ's stand-in%s: ", i,
                             out[i].grasp_type.c_str(), out[i].log_likelihood, which.c_str());
               std::snprintf(slip, sizeof slip, " (slip %.1f mm, %.1f deg)", t.slip_translation * 1e3,
                             t.slip_rotation * 180.0 / M_PI);
               report->lift_checks.push_back(head + t.reason + slip);
            }
         }
      }
      if (check.first_lifted >= 0) {
         out[static_cast<size_t>(check.first_lifted)].log_likelihood += options_.lift_check.weight;
         std::stable_sort(out.begin(), out.end(),
                          [](const GraspRecord &a, const GraspRecord &b) { return a.log_likelihood > b.log_likelihood; });
      }
   }
   return out;
}

} // namespace gaze::oneshot
