#pragma once
/// @file grasp_output.h
/// @brief A generated grasp in the ABI's form (gaze_grasp_t, capi/include/gaze/types.h), with the
/// storage it points into: τ (the re-targeted approach, ≥ 10 waypoints, and a squeeze target), the
/// contacts of the involved links, their normals F_τ, ε and the clearance (core/grasp).

#include "plugins/grasp-oneshot/feature_cloud.h"
#include "plugins/grasp-oneshot/generate.h"
#include "plugins/grasp-oneshot/link_shapes.h"
#include "plugins/grasp-oneshot/point_grid.h"

#include <gaze/types.h>

#include <string>
#include <vector>

namespace gaze::oneshot {

/// @brief How contacts and the extras are made.
struct OutputOptions {
   double contact_distance = 0.01;  ///< Γ points this near an involved link's surface are its contacts
   double contact_lambda = 20000.0; ///< contact weight ∝ exp(−λ d²), 1/m²
   uint32_t contacts_per_link = 6;  ///< the nearest points of each link
   double squeeze_gamma = 0.25;     ///< the squeeze target closes this much further along the path
   bool compute_quality = true;     ///< Ferrari–Canny ε of the contacts (else NaN)
   uint32_t quality_count = 10;     ///< ε for the best this many grasps only (Qhull ≈ 15 ms a grasp); NaN after
   double friction = 0.5;
};

/// @brief Γ as the output needs it: features, packed positions, a grid, the centroid and λ of ε.
struct OutputCloud {
   const std::vector<FeaturePoint> *points = nullptr;
   std::vector<float> xyz;
   std::vector<Eigen::Vector3d> positions;
   PointGrid grid;
   Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
   double torque_scale = 1.0;
};

/// @brief Builds the OutputCloud of `points` (which must outlive it).
OutputCloud make_output_cloud(const std::vector<FeaturePoint> &points);

/// @brief One grasp and the arrays its view points into. Not copyable once viewed (pointers).
struct GraspRecord {
   std::string grasp_type;
   std::vector<std::vector<double>> joints;
   std::vector<gaze_waypoint_t> waypoints;
   std::vector<double> squeeze;
   std::vector<gaze_contact_t> contacts;
   std::vector<gaze_vec3_t> link_normals;
   double log_likelihood = 0.0, quality = 0.0, clearance = 0.0;

   /// @brief The ABI view (valid while the record lives and is not modified).
   gaze_grasp_t view() const;
};

/// @brief The record of `grasp` under `objective`'s model on `cloud`.
GraspRecord make_grasp_record(const GeneratedGrasp &grasp, const GraspObjective &objective, const LinkShapes &shapes,
                              const OutputCloud &cloud, const OutputOptions &options);

} // namespace gaze::oneshot
