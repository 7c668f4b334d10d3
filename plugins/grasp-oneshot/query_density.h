#pragma once
/// @file query_density.h
/// @brief The query density of one link on a new cloud Γ (Kopicki et al. 2016 §5.1): link poses
/// made by sampling Γ's points, matching each point's curvatures to the link's contact kernels, and
/// composing the point's surface frame, a rotation about its normal, and the kernel's link pose.
/// The density is a kernel sum over these pose samples:
///
///   Q(s) = Σ_m w_m · exp(−|t − t_m|² / 2σ_t²) · exp(κ (|⟨q, q_m⟩| − 1)),  κ = 4 / σ_r²
///
/// (the rotation factor is ≈ exp(−θ² / 2σ_r²) for an angle θ between q and q_m), with Σ w_m = 1 and
/// samples beyond 3σ_t ignored (a spatial hash of cell 3σ_t).

#include "plugins/grasp-oneshot/feature_cloud.h"
#include "plugins/grasp-oneshot/grasp_model.h"
#include "core/grasp/point_grid.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <vector>

namespace gaze::oneshot {

/// @brief One link pose sample of a query density.
struct PoseSample {
   Eigen::Vector3d position = Eigen::Vector3d::Zero();
   Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
   double weight = 0.0;
};

/// @brief Bandwidths and sizes of the query densities.
struct DensityOptions {
   uint32_t samples = 1000;            ///< pose samples per link
   double feature_bandwidth = 10.0;    ///< σ of the curvature match, 1/m
   double position_bandwidth = 0.005;  ///< σ_t, metres
   double rotation_bandwidth = 0.35;   ///< σ_r, radians
   /// Curvature directions with k1 − k2 below this (1/m) are noise: the sample turns about the
   /// normal by a uniform angle instead of 0 or π (the sensor model's rotation).
   double isotropic_curvature = 5.0;
};

/// @brief The samples and their spatial hash. [thread-safe] once built.
class QueryDensity {
public:
   /// @brief From explicit samples (weights normalised here; they must be ≥ 0 with a positive sum).
   QueryDensity(std::vector<PoseSample> samples, const DensityOptions &options);

   /// @brief Samples `options.samples` poses for `model` on `cloud`. A point whose curvatures match
   /// no kernel (all match weights underflow) is redrawn, up to 4 × samples draws; fewer samples
   /// (possibly none) are kept then. Deterministic for the state of `rng`. With `gravity_signed_kernels`
   /// (the model was learned on gravity-signed frames, surface_frame.h) a point whose frame gravity
   /// signs takes the kernel as it is; otherwise a directional point turns it by 0 or π.
   static QueryDensity build(const ContactModel &model, const std::vector<FeaturePoint> &cloud,
                             const DensityOptions &options, std::mt19937_64 &rng, bool gravity_signed_kernels = false);

   /// @brief Q(s) at the link pose.
   double value(const Eigen::Isometry3d &link_pose) const;
   /// @brief A sample drawn with probability ∝ its weight. Requires !empty().
   const PoseSample &draw(std::mt19937_64 &rng) const;

   const std::vector<PoseSample> &samples() const noexcept { return samples_; }
   bool empty() const noexcept { return samples_.empty(); }

private:
   std::vector<PoseSample> samples_;
   std::vector<double> cumulative_;
   DensityOptions options_;
   PointGrid grid_;
   std::vector<PoseSample> ordered_;  ///< samples_ in the grid's order: a run is one contiguous sweep
};

} // namespace gaze::oneshot
