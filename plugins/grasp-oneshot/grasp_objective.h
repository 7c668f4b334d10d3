#pragma once
/// @file grasp_objective.h
/// @brief The product of experts of a grasp (Kopicki et al. 2016 §5.2) for one grasp model on Γ:
///
///   score = Σ_links log(Q_link(link pose) + e^floor) + log C(q) − w_c · (P_grasp + mean P_approach)
///
/// with Q the links' query densities, C the configuration model, P the total penetration depth of
/// the hand's primitives into Γ's points (cloud_collision.h) at the grasp and at the approach
/// waypoints of the re-targeted reach trajectory τ.

#include "plugins/grasp-oneshot/cloud_collision.h"
#include "plugins/grasp-oneshot/configuration_model.h"
#include "plugins/grasp-oneshot/query_density.h"

#include <Eigen/Geometry>

#include <vector>

namespace gaze::oneshot {

/// @brief A grasp as the optimiser sees it: the wrist and the closure γ along the approach path.
struct GraspPose {
   Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
   double gamma = 1.0;
};

/// @brief The terms of a grasp's score.
struct GraspTerms {
   double log_density = 0.0;        ///< Σ over the model's links
   double log_configuration = 0.0;
   double penetration = 0.0;        ///< metres, at the grasp
   double approach_penetration = 0.0;  ///< metres, mean over the approach waypoints before the grasp
   bool collision_checked = false;
   double score = 0.0;
};

/// @brief Weights of the objective.
struct ObjectiveOptions {
   double collision_weight = 20000.0;  ///< per metre of total penetration depth
   double log_floor = -20.0;          ///< a link far from every pose sample adds this
   int waypoints = 12;                ///< of τ (≥ 10): pre-grasp … grasp
};

/// @brief A reach trajectory: wrists and joint vectors, pre-grasp first.
struct ReachPath {
   std::vector<Eigen::Isometry3d> wrists;
   std::vector<std::vector<double>> joints;
};

/// @brief Evaluates grasps of one model. References must outlive it. [thread-safe]
class GraspObjective {
public:
   GraspObjective(const HandModel &hand, const GraspModel &model, const ConfigurationModel &configuration,
                  const std::vector<QueryDensity> &densities, const CloudCollision &collision,
                  const ObjectiveOptions &options);

   /// @brief Densities and configuration only (the cheap experts); terms->score excludes collision.
   double likelihood(const GraspPose &grasp, GraspTerms *terms = nullptr) const;
   /// @brief likelihood() minus the collision cost; terms->collision_checked set.
   double score(const GraspPose &grasp, GraspTerms *terms = nullptr) const;
   /// @brief τ re-targeted to the grasp: the demonstrated wrist path relative to the grasp's wrist,
   /// and the joints along the path up to closure γ.
   ReachPath reach_path(const GraspPose &grasp) const;

   const HandModel &hand() const noexcept { return hand_; }
   const GraspModel &model() const noexcept { return model_; }
   const ConfigurationModel &configuration() const noexcept { return configuration_; }
   const std::vector<QueryDensity> &densities() const noexcept { return densities_; }
   const ObjectiveOptions &options() const noexcept { return options_; }

private:
   const HandModel &hand_;
   const GraspModel &model_;
   const ConfigurationModel &configuration_;
   const std::vector<QueryDensity> &densities_;
   const CloudCollision &collision_;
   ObjectiveOptions options_;
   double floor_;
};

} // namespace gaze::oneshot
