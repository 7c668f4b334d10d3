#pragma once
/// @file object_cloud.h
/// @brief The object cloud Γ (SPEC.md Eq. 1: Γ_t = Γ_{t−1} ⊎ segmented(γ)): each view's table plane
/// removed, the object's cluster kept and merged with voxel-grid dedup, then normals and principal
/// curvatures (re)estimated over the whole cloud. PCL-free: PCL stays inside core/perception's .cpp.
///
/// Pipeline, defaults, determinism and the report: docs/perception.md.

#include "core/perception/perception_config.h"

#include <gaze/types.h>

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

namespace gaze {

/// @brief One point of Γ. The first 11 floats are laid out as gaze_cloud_t expects (position,
/// normal, curvatures), so as_cloud() can lend them out with stride sizeof(ObjectPoint).
struct ObjectPoint {
   float position[3];       ///< world frame, metres: a measured point (never moved once in Γ)
   float normal[3];         ///< unit, oriented toward the sensor origin of this point's view; NaN if undefined
   float curvature[5];      ///< k1, k2 (k1 ≥ k2), then the unit k1 direction; NaN if undefined.
                            ///< 1/m and convex-positive with the "quadric" method (a can's side: k1 = 1/r,
                            ///< k2 = 0); dimensionless with "pcl" (see CurvatureMethod)
   float surface_variation; ///< PCL's λ0 / (λ0 + λ1 + λ2) of the normal's neighbourhood; NaN if undefined
   uint32_t view;           ///< index of the view (segment_and_merge call) the point came from
};

/// @brief The plane segmentation step of one view.
struct PlaneReport {
   bool attempted = false;               ///< false when disabled or with fewer points than table.min_inliers
   bool found = false;                   ///< a plane was accepted as the table and removed
   uint64_t ransac_inliers = 0;          ///< inliers of RANSAC's best valid model (whether accepted or not)
   uint64_t inliers = 0;                 ///< points within distance_threshold of the accepted plane
   uint64_t removed = 0;                 ///< points dropped: inliers, plus those below with remove_below
   uint32_t iterations = 0;              ///< RANSAC trials run
   bool refined = false;                 ///< the least-squares refit was kept
   std::array<double, 4> coefficients{}; ///< a x + b y + c z + d = 0, unit normal pointing along table.axis
   double height = 0.0;                  ///< the plane's height along the axis at the workspace centre's foot
};

/// @brief What segment_and_merge did with one view.
enum class SegmentationOutcome {
   merged,           ///< new points joined Γ
   empty_view,       ///< no finite point in the view
   nothing_left,     ///< every point belonged to the table (or lay under it)
   no_cluster,       ///< no cluster within the size limits and max_centre_distance of the centre
   no_new_points,    ///< the object's cluster lay entirely in voxels Γ already held
};

/// @brief "merged", "empty_view", "nothing_left", "no_cluster", "no_new_points".
const char *segmentation_outcome_name(SegmentationOutcome outcome) noexcept;

/// @brief The report of one segment_and_merge call. Every degenerate view is a valid, reported
/// observation (docs/RELIABILITY.md): the outcome says what happened and `summary` says it in a sentence.
struct SegmentationReport {
   uint32_t view = 0;                    ///< this view's index (calls so far, from 0)
   uint32_t ransac_seed = 0;             ///< seed PCL's sampler got for this view
   uint64_t input_points = 0;            ///< points given (xyz.size() / 3)
   uint64_t non_finite_points = 0;       ///< NaN or infinite coordinates: dropped
   uint64_t out_of_range_points = 0;     ///< finite but further than kMaxCoordinate from the origin: dropped
   uint64_t view_points = 0;             ///< points left after thinning to one per voxel
   PlaneReport plane;
   uint64_t cluster_input_points = 0;    ///< points left for clustering (above the table)
   uint64_t clusters = 0;                ///< connected components at cluster.tolerance
   uint64_t clusters_too_small = 0;      ///< of which below cluster.min_size
   uint64_t clusters_too_large = 0;      ///< of which above cluster.max_size
   uint64_t clusters_too_far = 0;        ///< of which (size in range) further than max_centre_distance
   bool cluster_found = false;           ///< an object cluster was chosen
   uint64_t cluster_size = 0;            ///< its points
   gaze_vec3_t cluster_centroid{};       ///< its centroid
   double cluster_distance = 0.0;        ///< distance of its centroid to the workspace centre
   uint64_t added_points = 0;            ///< cluster points that joined Γ
   uint64_t duplicate_points = 0;        ///< cluster points dropped: their voxel was already in Γ
   uint64_t object_points = 0;           ///< |Γ| after this view
   uint64_t points_without_normal = 0;   ///< points of Γ whose normal is undefined (too few neighbours)
   uint64_t points_without_curvature = 0;///< points of Γ whose curvatures are undefined
   SegmentationOutcome outcome = SegmentationOutcome::empty_view;
   std::string summary;                  ///< one sentence for logs and results records
};

/// @brief The report as JSON (every field; outcome by name), for results records.
nlohmann::json segmentation_report_to_json(const SegmentationReport &report);

/// @brief An axis-aligned box, world frame.
struct ObjectBox {
   bool empty = true;       ///< true: no box (Γ is empty); min and max are then zero
   gaze_vec3_t min{}, max{};  ///< lowest and highest corner
};

/// @brief A voxel of the merge grid: floor(coordinate / voxel_size) per axis.
struct CloudVoxel {
   int32_t x, y, z;  ///< voxel indices along the world axes
   bool operator==(const CloudVoxel &o) const noexcept { return x == o.x && y == o.y && z == o.z; }
   bool operator<(const CloudVoxel &o) const noexcept {
      return x != o.x ? x < o.x : y != o.y ? y < o.y : z < o.z;
   }
};

/// @brief Hash of a CloudVoxel (for the dedup set; no ordering depends on it).
struct CloudVoxelHash {
   size_t operator()(const CloudVoxel &k) const noexcept {
      uint64_t h = static_cast<uint32_t>(k.x);
      h = h * 0x9E3779B97F4A7C15ull ^ static_cast<uint32_t>(k.y);
      h = h * 0x9E3779B97F4A7C15ull ^ static_cast<uint32_t>(k.z);
      return static_cast<size_t>(h ^ (h >> 29));
   }
};

/// @brief Points with a coordinate beyond this many metres are garbage, not sensor data: dropped and
/// counted (this also keeps voxel indices far inside their integer range).
inline constexpr double kMaxCoordinate = 1.0e4;

/// @brief Γ: the object's points gathered over the views, with normals, curvatures and the sensor
/// origin each point was seen from.
/// @note Not thread-safe: one writer; const members may be called concurrently without a writer.
class ObjectCloud {
public:
   /// @brief An empty Γ with these settings (checked: GAZE_ERROR_INVALID_ARGUMENT naming the field).
   explicit ObjectCloud(const PerceptionConfig &config = {});

   /// @brief One view γ: Γ ⊎= segmented(γ), then normals and curvatures of all of Γ re-estimated.
   ///
   /// `xyz` holds x y z triples in the world frame (NaN and infinite points allowed: dropped and
   /// counted); `sensor_origin` is where the view's rays started. Steps: drop non-finite points →
   /// thin to one point per voxel (the one nearest the voxel centre) → table plane by RANSAC, remove
   /// its inliers (and what lies below) → Euclidean clusters → keep the cluster whose centroid is
   /// nearest the workspace centre → drop its points in voxels Γ already holds, append the rest →
   /// normals (oriented toward each point's own view origin) and principal curvatures.
   /// Every view counts as one (view indices advance even for an empty view), and its origin is kept.
   /// The result is a pure function of (config, the views so far, in order): no clock, no global
   /// random state; and, as the thinning keeps one representative per voxel chosen by position,
   /// independent of the order of the points within a view.
   /// @throws Error GAZE_ERROR_INVALID_ARGUMENT when xyz.size() is not a multiple of 3, has more than
   /// 2³² points, or the origin is not finite. Nothing else throws: degenerate views are reported.
   SegmentationReport segment_and_merge(const std::vector<float> &xyz, const gaze_vec3_t &sensor_origin);

   /// @brief Γ ⊎= γ for points that already are the object's (a saved Γ, a segmented cloud from
   /// elsewhere): segment_and_merge() without the table and cluster steps (thinning, dedup, normals
   /// and curvatures as there). Throws as segment_and_merge().
   SegmentationReport merge_object_points(const std::vector<float> &xyz, const gaze_vec3_t &sensor_origin);
   /// @brief The settings in use.
   const PerceptionConfig &config() const noexcept { return config_; }
   /// @brief |Γ|.
   size_t size() const noexcept { return points_.size(); }
   /// @brief True while no view has added a point.
   bool empty() const noexcept { return points_.empty(); }
   /// @brief Γ's points: view by view in merge order, within a view by voxel (x, then y, then z index).
   const std::vector<ObjectPoint> &points() const noexcept { return points_; }
   /// @brief Point `i` of Γ (unchecked index).
   const ObjectPoint &operator[](size_t i) const noexcept { return points_[i]; }
   /// @brief The sensor origin point `i` was seen from (unchecked index).
   const gaze_vec3_t &sensor_origin(size_t i) const noexcept { return view_origins_[points_[i].view]; }
   /// @brief Views given so far (segment_and_merge calls).
   uint32_t view_count() const noexcept { return static_cast<uint32_t>(view_origins_.size()); }
   /// @brief The sensor origin of each view, by view index.
   const std::vector<gaze_vec3_t> &view_origins() const noexcept { return view_origins_; }
   /// @brief Points of Γ with a defined normal / with defined curvatures.
   size_t points_with_normal() const noexcept { return points_.size() - without_normal_; }
   size_t points_with_curvature() const noexcept { return points_.size() - without_curvature_; }

   /// @brief Γ's bounding box grown by config().box_padding on every side: the region Λ_object of
   /// Eq. 14. Empty when Γ is.
   ObjectBox bounding_box() const noexcept;
   /// @brief The box without padding.
   ObjectBox tight_bounding_box() const noexcept;
   /// @brief The table plane of the last view that found one (plane.found false before any).
   const PlaneReport &last_table_plane() const noexcept { return last_plane_; }

   /// @brief Γ as a borrowed gaze_cloud_t (positions, normals, curvatures share the stride
   /// sizeof(ObjectPoint)); valid until the next segment_and_merge or clear. `sensor_origin` is the
   /// last view's (per-point origins: sensor_origin(i)). Normals and curvatures of some points may be
   /// NaN (points_with_normal()): a consumer that needs them skips those points.
   gaze_cloud_t as_cloud() const noexcept;

   /// @brief Back to an empty Γ with no views.
   void clear() noexcept;

private:
   SegmentationReport merge(const std::vector<float> &xyz, const gaze_vec3_t &sensor_origin, bool segment);

   PerceptionConfig config_;
   std::vector<ObjectPoint> points_;
   std::vector<gaze_vec3_t> view_origins_;
   std::unordered_set<CloudVoxel, CloudVoxelHash> occupied_;  ///< voxels Γ occupies: the dedup
   size_t without_normal_ = 0, without_curvature_ = 0;
   PlaneReport last_plane_;
};

} // namespace gaze
