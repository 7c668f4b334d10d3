#pragma once
/// @file pcl_steps.h
/// @brief The perception steps done with PCL, behind a PCL-free interface: table plane (RANSAC),
/// Euclidean clusters, normals and principal curvatures. Internal to core/perception; pcl_steps.cpp
/// is the only translation unit of gaze that includes PCL.
///
/// Every function takes finite points only (the caller filters: PCL's NaN checks are asserts that
/// vanish in release builds, docs/RELIABILITY.md) and guards itself against too few points.

#include "core/perception/perception_config.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gaze::perception_detail {

using Point3f = std::array<float, 3>;

/// @brief The best plane RANSAC found and whether it is accepted as the table.
struct PlaneFit {
   bool attempted = false;              ///< false: too few points to try (fewer than min_inliers)
   bool found = false;                  ///< a plane within the axis and height limits with ≥ min_inliers
   uint64_t ransac_inliers = 0;         ///< inliers of the best RANSAC model (0 when none was valid)
   uint32_t iterations = 0;             ///< RANSAC trials run
   bool refined = false;                ///< the least-squares refit was kept
   std::array<double, 4> coefficients{};///< a x + b y + c z + d = 0, (a, b, c) unit with positive dot on the axis
   double height = 0.0;                 ///< the plane's height along the axis at the workspace centre
};

/// @brief The table plane among `points`: RANSAC (PCL SACMODEL_PERPENDICULAR_PLANE about
/// `table.axis`, angle tolerance, and the height limits as a model constraint) with PCL's random
/// generator seeded with `seed`, so the result is a pure function of (points, table, centre, seed).
/// Not attempted below table.min_inliers points.
PlaneFit fit_table_plane(const std::vector<Point3f> &points, const TableSegmentationConfig &table,
                         const gaze_vec3_t &workspace_centre, uint32_t seed);

/// @brief Every connected component of `points` under the distance `tolerance` (PCL
/// EuclideanClusterExtraction, no size limits: the caller applies and reports them). Each cluster's
/// indices are ascending and clusters are in order of their lowest index. Empty input → no clusters.
std::vector<std::vector<uint32_t>> euclidean_clusters(const std::vector<Point3f> &points, double tolerance);

/// @brief Normals and curvatures of a cloud.
struct SurfaceEstimate {
   std::vector<Point3f> normals;                    ///< unit, toward the point's viewpoint; NaN when undefined
   std::vector<float> surface_variation;            ///< PCL's λ0 / (λ0 + λ1 + λ2); NaN when undefined
   std::vector<std::array<float, 5>> curvatures;    ///< k1, k2, k1 direction; NaN when undefined
   uint64_t without_normal = 0;                     ///< points whose normal is NaN
   uint64_t without_curvature = 0;                  ///< points whose curvatures are NaN
};

/// @brief PCL NormalEstimation (radius or k neighbours) over `points`, each normal then flipped
/// toward `viewpoints[i]` (pcl::flipNormalTowardsViewpoint), then principal curvatures by
/// `surface.curvature_method`. Fewer than 3 points: everything NaN.
SurfaceEstimate estimate_surface(const std::vector<Point3f> &points, const std::vector<Point3f> &viewpoints,
                                 const SurfaceEstimationConfig &surface);

} // namespace gaze::perception_detail
