#pragma once
/// @file planner.h
/// @brief The whole query (Kopicki et al. 2016 §5): for each grasp model, the links' query densities
/// on Γ, generation (generate.h), then all models' grasps merged and ranked by score, as ABI records.

#include "plugins/grasp-oneshot/grasp_output.h"
#include "plugins/grasp-oneshot/lift_check.h"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace gaze::oneshot {

/// @brief Everything a plan uses.
struct PlannerOptions {
   DensityOptions density;
   GenerationOptions generation;
   ObjectiveOptions objective;
   OutputOptions output;
   double configuration_bandwidth = 0.15;  ///< σ of the configuration kernels, radians
   int configuration_kernels = 10;         ///< along γ ∈ [gamma_min, 1]
   double collision_point_radius = 0.002;  ///< Γ's points as FCL spheres of this radius, metres
   bool keep_above_support = true;         ///< the hand below Γ's lowest point (its support) is penetration
   double quality_weight = 0.0;            ///< w: rank by score per link + w ln(ε + 10⁻³); 0: by the score alone
   uint32_t max_grasps = 100;              ///< pushed at most (a query's max_grasps overrides)
   LiftCheckOptions lift_check;            ///< the best few tried in simulation on a stand-in of Γ (count 0: not)
};

/// @brief What a plan says about itself besides its grasps.
struct PlanReport {
   bool time_cut = false;                  ///< the deadline cut the search (the grasps then depend on the machine's speed)
   std::vector<std::string> lift_checks;   ///< one line per grasp the lift check tried, in the order tried
};

/// @brief The hand, the models and the collision shapes; plans on clouds. [instance-thread]
class Planner {
public:
   /// @throws Error GAZE_ERROR_CONFIG when a model does not fit the hand (check_model_for_hand).
   Planner(HandModel hand, std::vector<GraspModel> models, std::vector<std::string> model_sources, PlannerOptions options);
   ~Planner();

   /// @brief Grasps on `cloud`, best first, at most `max_grasps` (0: the options' count). An empty
   /// cloud, or one without a single density sample, gives none. `report`, when given, says whether
   /// the deadline cut the search and what the lift check saw.
   std::vector<GraspRecord> plan(const std::vector<FeaturePoint> &cloud, uint64_t seed, uint32_t max_grasps,
                                 std::chrono::steady_clock::time_point deadline, PlanReport *report = nullptr) const;

   const HandModel &hand() const noexcept { return hand_; }
   const std::vector<GraspModel> &models() const noexcept { return models_; }
   const PlannerOptions &options() const noexcept { return options_; }

private:
   HandModel hand_;
   std::vector<GraspModel> models_;
   PlannerOptions options_;
   std::unique_ptr<LinkShapes> shapes_;
   std::vector<std::unique_ptr<ConfigurationModel>> configurations_;
};

} // namespace gaze::oneshot
