#pragma once
/// @file perception_config.h
/// @brief Settings of the perception step Γ_t = Γ_{t−1} ⊎ segmented(γ) (SPEC.md Eq. 1): table plane
/// removal, object cluster choice, voxel-grid merge, normals and principal curvatures.
///
/// Lengths are metres, angles degrees (the `_deg` suffix says so), sizes count points after the
/// view has been thinned to one point per merge voxel. Defaults and the reasons for them:
/// docs/perception.md.

#include <gaze/types.h>

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>

namespace gaze {

/// @brief Finding the table: a RANSAC plane whose normal lies within a tolerance of an axis.
struct TableSegmentationConfig {
   bool enabled = true;                  ///< false: no plane is sought, every point goes to clustering
   double distance_threshold = 0.005;    ///< plane inlier band half-width: 4× the Carmine's axial σ at 0.5 m
   uint32_t max_iterations = 1000;       ///< RANSAC trials at most
   double probability = 0.99;            ///< RANSAC stops early once an outlier-free sample is this likely
   gaze_vec3_t axis = {0.0, 0.0, 1.0};   ///< the table's normal direction: world up
   double angle_tolerance_deg = 10.0;    ///< largest angle between the plane normal and `axis`
   uint32_t min_inliers = 500;           ///< fewer inliers: "no plane" (500 voxels of 2.5 mm ≈ 31 cm²)
   double height_min = -0.02;            ///< the plane's height at the workspace centre's (x, y), along
   double height_max = 0.02;             ///< `axis`, must lie in [height_min, height_max]: the table top
                                         ///< is z = 0, so an object's flat top is never taken for the table
   bool refine = true;                   ///< least-squares refit of the plane to its RANSAC inliers
   bool remove_below = true;             ///< also drop points under the table (noise, reflections)
};

/// @brief Choosing the object: Euclidean clusters of what is left, the one nearest the workspace centre.
struct ClusterSegmentationConfig {
   double tolerance = 0.01;              ///< points closer than this are one cluster (4 voxels)
   uint32_t min_size = 50;               ///< smaller clusters are noise (50 voxels ≈ 3 cm²)
   uint32_t max_size = 1000000;          ///< larger clusters are scenery, not an object
   double max_centre_distance = 0.3;     ///< a cluster whose centroid is further from the workspace
                                         ///< centre is not the object
};

/// @brief How principal curvatures are computed.
enum class CurvatureMethod {
   quadric,  ///< metric curvatures (1/m) of a quadric height field fitted in each point's tangent frame
   pcl,      ///< PCL's PrincipalCurvaturesEstimation: eigenvalues of the projected-normal covariance,
             ///< dimensionless (≈ r²/(4R²) on a cylinder of radius R): Kopicki et al.'s features
};

/// @brief "quadric" or "pcl".
const char *curvature_method_name(CurvatureMethod method) noexcept;

/// @brief Normals and curvatures of Γ.
struct SurfaceEstimationConfig {
   double normal_radius = 0.012;         ///< neighbourhood of the normal's plane fit (≈ 70 voxels of 2.5 mm)
   uint32_t normal_neighbours = 0;       ///< > 0: use this many nearest neighbours instead of the radius
   double curvature_radius = 0.015;      ///< neighbourhood of the curvature fit (≈ 110 voxels)
   CurvatureMethod curvature_method = CurvatureMethod::quadric;
};

/// @brief Everything the perception step reads.
struct PerceptionConfig {
   gaze_vec3_t workspace_centre = {0.0, 0.0, 0.1};  ///< where the object stands (as the view set's centre)
   double voxel_size = 0.0025;           ///< merge (dedup) voxel: the map's resolution Λ (SPEC.md)
   double box_padding = 0.03;            ///< Λ_object = Γ's bounding box grown by this on every side:
                                         ///< about the depth of an object's unseen back half
   uint64_t seed = 0;                    ///< RANSAC seed; view t uses a seed derived from (seed, t)
   TableSegmentationConfig table;
   ClusterSegmentationConfig cluster;
   SurfaceEstimationConfig surface;
};

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `what`.<field> unless every setting is in range:
/// finite centre; voxel_size in [1e-4, 0.1]; box_padding in [0, 1];
/// table: distance_threshold in (0, 0.1], max_iterations in [1, 1e6], probability in (0, 1), axis
/// finite and non-zero, angle_tolerance_deg in (0, 60], min_inliers ≥ 3, finite height_min < height_max;
/// cluster: tolerance in [voxel_size, 0.5], 1 ≤ min_size ≤ max_size, max_centre_distance > 0 finite;
/// surface: normal_radius and curvature_radius in (voxel_size, 0.5], normal_neighbours 0 or in [3, 1000].
void check_perception_config(const PerceptionConfig &config, const std::string &what = "perception");

/// @brief A config from a JSON object whose keys are those of PerceptionConfig ("table", "cluster",
/// "surface" nested objects; vectors as [x, y, z]; curvature_method a string); absent keys keep their
/// defaults. Unknown keys, wrong types and values out of range throw GAZE_ERROR_CONFIG naming the key
/// path, e.g. "perception.table.distance_threshold = -1: …" or "perception.cluster: unknown key \"size\"".
PerceptionConfig perception_config_from_json(const nlohmann::json &config);

/// @brief Every setting as JSON (the effective config a results record stores); reads back equal.
nlohmann::json perception_config_to_json(const PerceptionConfig &config);

} // namespace gaze
