#include "core/perception/object_cloud.h"

#include "core/common/error.h"
#include "core/perception/pcl_steps.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <type_traits>

namespace gaze {

// as_cloud() lends the first 11 floats of each point as gaze_cloud_t's three arrays.
static_assert(std::is_standard_layout<ObjectPoint>::value, "ObjectPoint is lent to C");
static_assert(offsetof(ObjectPoint, normal) == 3 * sizeof(float), "normal follows position");
static_assert(offsetof(ObjectPoint, curvature) == 6 * sizeof(float), "curvatures follow the normal");

namespace {

using perception_detail::Point3f;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

bool finite(const gaze_vec3_t &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// SplitMix64 (Steele, Lea, Flood 2014): the finaliser spreads nearby seeds apart.
uint64_t splitmix64(uint64_t x) {
   x += 0x9E3779B97F4A7C15ull;
   x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
   x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
   return x ^ (x >> 31);
}

/// The RANSAC seed of view `view`: element `view` of the SplitMix64 stream started at `seed`.
uint32_t view_seed(uint64_t seed, uint32_t view) {
   return static_cast<uint32_t>(splitmix64(seed + 0x9E3779B97F4A7C15ull * view) >> 32);
}

CloudVoxel voxel_of(const Point3f &p, double voxel) {
   // |p| ≤ kMaxCoordinate and voxel ≥ 1e-4 keep the quotient within ±1e8, far inside int32.
   return {static_cast<int32_t>(std::floor(p[0] / voxel)), static_cast<int32_t>(std::floor(p[1] / voxel)),
           static_cast<int32_t>(std::floor(p[2] / voxel))};
}

/// A finite point of the view with its voxel and its squared distance to the voxel's centre.
struct Candidate {
   CloudVoxel key;
   double centre_distance2;
   Point3f p;
};

bool before(const Candidate &a, const Candidate &b) {
   if (!(a.key == b.key)) return a.key < b.key;
   if (a.centre_distance2 != b.centre_distance2) return a.centre_distance2 < b.centre_distance2;
   return a.p < b.p;  // equidistant points: lexicographic, so the choice never depends on input order
}

/// The candidate `before` puts first in each voxel, as indices ordered by voxel: one open-addressing
/// pass over all candidates, then a sort of the (far fewer) winners. Order-free: `before` is total.
std::vector<uint32_t> nearest_per_voxel(const std::vector<Candidate> &candidates) {
   size_t capacity = 16;
   while (capacity < 2 * candidates.size()) capacity *= 2;
   const size_t mask = capacity - 1;
   std::vector<uint32_t> slots(capacity, 0);  // candidate index + 1; 0: empty
   const CloudVoxelHash hash;
   for (uint32_t i = 0; i < candidates.size(); ++i) {
      size_t h = hash(candidates[i].key) & mask;
      while (slots[h] != 0 && !(candidates[slots[h] - 1].key == candidates[i].key)) h = (h + 1) & mask;
      if (slots[h] == 0 || before(candidates[i], candidates[slots[h] - 1])) slots[h] = i + 1;
   }
   std::vector<uint32_t> winners;
   for (const uint32_t slot : slots)
      if (slot != 0) winners.push_back(slot - 1);
   std::sort(winners.begin(), winners.end(),
             [&](uint32_t a, uint32_t b) { return candidates[a].key < candidates[b].key; });
   return winners;
}

gaze_vec3_t centroid_of(const std::vector<Point3f> &points, const std::vector<uint32_t> &members) {
   double sum[3] = {0.0, 0.0, 0.0};
   for (const uint32_t i : members)
      for (int a = 0; a < 3; ++a) sum[a] += points[i][a];
   const double m = static_cast<double>(members.size());
   return {sum[0] / m, sum[1] / m, sum[2] / m};
}

double distance_between(const gaze_vec3_t &a, const gaze_vec3_t &b) {
   const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
   return std::sqrt(dx * dx + dy * dy + dz * dz);
}

std::vector<std::vector<uint32_t>> all_indices(size_t n) {
   std::vector<std::vector<uint32_t>> one(1);
   one[0].resize(n);
   for (size_t i = 0; i < n; ++i) one[0][i] = static_cast<uint32_t>(i);
   return one;
}

std::string metres(double v) {
   std::ostringstream os;
   os.precision(3);
   os << v << " m";
   return os.str();
}

std::string summarise(const SegmentationReport &r, bool table_enabled) {
   std::ostringstream os;
   os << "view " << r.view << ": " << r.input_points << " points";
   if (r.non_finite_points) os << " (" << r.non_finite_points << " non-finite dropped)";
   if (r.out_of_range_points) os << " (" << r.out_of_range_points << " out of range dropped)";
   if (r.outcome == SegmentationOutcome::empty_view) {
      os << ": no finite point, an empty view";
      return os.str();
   }
   os << ", " << r.view_points << " after voxel thinning; ";
   if (r.plane.found)
      os << "table plane removed (" << r.plane.inliers << " inliers, height " << metres(r.plane.height) << ")";
   else if (!table_enabled)
      os << "table removal disabled";
   else if (!r.plane.attempted)
      os << "too few points to seek a table plane";
   else
      os << "no table plane found";
   if (r.outcome == SegmentationOutcome::nothing_left) {
      os << "; nothing left above the table";
      return os.str();
   }
   os << "; " << r.clusters << (r.clusters == 1 ? " cluster" : " clusters");
   if (!r.cluster_found) {
      os << ", none is the object (" << r.clusters_too_small << " too small, " << r.clusters_too_large << " too large, "
         << r.clusters_too_far << " too far from the centre)";
      return os.str();
   }
   os << ", object cluster of " << r.cluster_size << " points " << metres(r.cluster_distance) << " from the centre; "
      << r.added_points << " added, " << r.duplicate_points << " already in the cloud; the cloud has " << r.object_points
      << " points";
   return os.str();
}

nlohmann::json vec3_json(const gaze_vec3_t &v) { return nlohmann::json::array({v.x, v.y, v.z}); }

} // namespace

const char *segmentation_outcome_name(SegmentationOutcome outcome) noexcept {
   switch (outcome) {
   case SegmentationOutcome::merged: return "merged";
   case SegmentationOutcome::empty_view: return "empty_view";
   case SegmentationOutcome::nothing_left: return "nothing_left";
   case SegmentationOutcome::no_cluster: return "no_cluster";
   case SegmentationOutcome::no_new_points: return "no_new_points";
   }
   return "unknown";
}

nlohmann::json segmentation_report_to_json(const SegmentationReport &r) {
   const PlaneReport &p = r.plane;
   return {
       {"view", r.view},
       {"ransac_seed", r.ransac_seed},
       {"outcome", segmentation_outcome_name(r.outcome)},
       {"summary", r.summary},
       {"input_points", r.input_points},
       {"non_finite_points", r.non_finite_points},
       {"out_of_range_points", r.out_of_range_points},
       {"view_points", r.view_points},
       {"plane",
        {{"attempted", p.attempted},
         {"found", p.found},
         {"ransac_inliers", p.ransac_inliers},
         {"inliers", p.inliers},
         {"removed", p.removed},
         {"iterations", p.iterations},
         {"refined", p.refined},
         {"coefficients", p.coefficients},
         {"height", p.height}}},
       {"cluster_input_points", r.cluster_input_points},
       {"clusters", r.clusters},
       {"clusters_too_small", r.clusters_too_small},
       {"clusters_too_large", r.clusters_too_large},
       {"clusters_too_far", r.clusters_too_far},
       {"cluster_found", r.cluster_found},
       {"cluster_size", r.cluster_size},
       {"cluster_centroid", vec3_json(r.cluster_centroid)},
       {"cluster_distance", r.cluster_distance},
       {"added_points", r.added_points},
       {"duplicate_points", r.duplicate_points},
       {"object_points", r.object_points},
       {"points_without_normal", r.points_without_normal},
       {"points_without_curvature", r.points_without_curvature},
   };
}

ObjectCloud::ObjectCloud(const PerceptionConfig &config) : config_(config) { check_perception_config(config_); }

SegmentationReport ObjectCloud::segment_and_merge(const std::vector<float> &xyz, const gaze_vec3_t &sensor_origin) {
   return merge(xyz, sensor_origin, true);
}

SegmentationReport ObjectCloud::merge_object_points(const std::vector<float> &xyz, const gaze_vec3_t &sensor_origin) {
   return merge(xyz, sensor_origin, false);
}

SegmentationReport ObjectCloud::merge(const std::vector<float> &xyz, const gaze_vec3_t &sensor_origin, bool segment) {
   if (xyz.size() % 3 != 0) {
      std::ostringstream os;
      os << "xyz has " << xyz.size() << " floats, not a multiple of 3 (x y z per point)";
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }
   const size_t n = xyz.size() / 3;
   if (n > std::numeric_limits<uint32_t>::max()) {
      std::ostringstream os;
      os << "xyz has " << n << " points, more than the limit of " << std::numeric_limits<uint32_t>::max();
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }
   if (!finite(sensor_origin)) fail(GAZE_ERROR_INVALID_ARGUMENT, "sensor_origin is not finite");
   if (view_origins_.size() >= std::numeric_limits<uint32_t>::max())
      fail(GAZE_ERROR_INVALID_ARGUMENT, "too many views: the view index would overflow");

   const PerceptionConfig &c = config_;
   SegmentationReport r;
   r.view = static_cast<uint32_t>(view_origins_.size());
   r.ransac_seed = view_seed(c.seed, r.view);
   r.input_points = n;
   view_origins_.push_back(sensor_origin);
   const auto finish = [&](SegmentationOutcome outcome) {
      r.outcome = outcome;
      r.object_points = points_.size();
      r.points_without_normal = without_normal_;
      r.points_without_curvature = without_curvature_;
      r.summary = summarise(r, segment && c.table.enabled);
      return r;
   };

   // 1. Finite points only (PCL's own NaN checks vanish in release builds), thinned to the point
   // nearest each voxel's centre: the merge grid's resolution, and an order-free representative.
   const double voxel = c.voxel_size;
   std::vector<Candidate> candidates;
   candidates.reserve(n);
   for (size_t i = 0; i < n; ++i) {
      const Point3f p = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
      if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) {
         ++r.non_finite_points;
         continue;
      }
      if (std::fabs(p[0]) > kMaxCoordinate || std::fabs(p[1]) > kMaxCoordinate || std::fabs(p[2]) > kMaxCoordinate) {
         ++r.out_of_range_points;
         continue;
      }
      const CloudVoxel key = voxel_of(p, voxel);
      const double dx = p[0] - (key.x + 0.5) * voxel, dy = p[1] - (key.y + 0.5) * voxel, dz = p[2] - (key.z + 0.5) * voxel;
      candidates.push_back({key, dx * dx + dy * dy + dz * dz, p});
   }
   const std::vector<uint32_t> winners = nearest_per_voxel(candidates);
   std::vector<Point3f> view;
   std::vector<CloudVoxel> keys;
   view.reserve(winners.size());
   keys.reserve(winners.size());
   for (const uint32_t i : winners) {
      view.push_back(candidates[i].p);
      keys.push_back(candidates[i].key);
   }
   candidates = {};
   r.view_points = view.size();
   if (view.empty()) return finish(SegmentationOutcome::empty_view);

   // 2. The table: RANSAC plane about the table axis; drop its inliers (and, optionally, what lies below).
   std::vector<uint32_t> above;  // indices into `view`
   above.reserve(view.size());
   if (segment && c.table.enabled) {
      const perception_detail::PlaneFit fit = perception_detail::fit_table_plane(view, c.table, c.workspace_centre, r.ransac_seed);
      PlaneReport &p = r.plane;
      p.attempted = fit.attempted;
      p.ransac_inliers = fit.ransac_inliers;
      p.iterations = fit.iterations;
      if (fit.found) {
         p.found = true;
         p.refined = fit.refined;
         p.coefficients = fit.coefficients;
         p.height = fit.height;
      }
   }
   const double threshold = c.table.distance_threshold;
   for (uint32_t i = 0; i < view.size(); ++i) {
      if (r.plane.found) {
         const std::array<double, 4> &k = r.plane.coefficients;
         const double h = k[0] * view[i][0] + k[1] * view[i][1] + k[2] * view[i][2] + k[3];
         const bool inlier = std::fabs(h) <= threshold;
         r.plane.inliers += inlier;
         if (inlier || (c.table.remove_below && h < 0.0)) {
            ++r.plane.removed;
            continue;
         }
      }
      above.push_back(i);
   }
   if (r.plane.found) last_plane_ = r.plane;
   r.cluster_input_points = above.size();
   if (above.empty()) return finish(SegmentationOutcome::nothing_left);

   // 3. The object: the cluster within the size limits whose centroid is nearest the workspace centre
   // (ties: the larger, then the one with the lowest voxel). Points that are already the object's
   // (merge_object_points) form one cluster.
   std::vector<Point3f> remaining;
   remaining.reserve(above.size());
   for (const uint32_t i : above) remaining.push_back(view[i]);
   const std::vector<std::vector<uint32_t>> clusters =
       segment ? perception_detail::euclidean_clusters(remaining, c.cluster.tolerance) : all_indices(remaining.size());
   r.clusters = clusters.size();
   const std::vector<uint32_t> *chosen = segment ? nullptr : &clusters.front();
   for (size_t k = 0; segment && k < clusters.size(); ++k) {
      const std::vector<uint32_t> &cluster = clusters[k];
      if (cluster.size() < c.cluster.min_size) {
         ++r.clusters_too_small;
         continue;
      }
      if (cluster.size() > c.cluster.max_size) {
         ++r.clusters_too_large;
         continue;
      }
      const gaze_vec3_t centroid = centroid_of(remaining, cluster);
      const double distance = distance_between(centroid, c.workspace_centre);
      if (distance > c.cluster.max_centre_distance) {
         ++r.clusters_too_far;
         continue;
      }
      if (chosen == nullptr || distance < r.cluster_distance ||
          (distance == r.cluster_distance && cluster.size() > chosen->size())) {
         chosen = &cluster;
         r.cluster_distance = distance;
         r.cluster_centroid = centroid;
      }
   }
   if (!segment && !chosen->empty()) {
      r.cluster_centroid = centroid_of(remaining, *chosen);
      r.cluster_distance = distance_between(r.cluster_centroid, c.workspace_centre);
   }
   if (chosen == nullptr) return finish(SegmentationOutcome::no_cluster);
   r.cluster_found = true;
   r.cluster_size = chosen->size();

   // 4. Merge with voxel-grid dedup: a voxel Γ already holds keeps its point (first view wins), so
   // points of Γ never move and the merge cannot double-count a surface seen twice.
   for (const uint32_t j : *chosen) {
      const uint32_t i = above[j];
      if (!occupied_.insert(keys[i]).second) {
         ++r.duplicate_points;
         continue;
      }
      ObjectPoint point;
      for (int a = 0; a < 3; ++a) point.position[a] = view[i][a];
      std::fill(std::begin(point.normal), std::end(point.normal), kNaN);
      std::fill(std::begin(point.curvature), std::end(point.curvature), kNaN);
      point.surface_variation = kNaN;
      point.view = r.view;
      points_.push_back(point);
      ++r.added_points;
   }
   if (r.added_points == 0) return finish(SegmentationOutcome::no_new_points);

   // 5. Normals and curvatures of all of Γ: new neighbours change old points' estimates too.
   std::vector<Point3f> positions(points_.size()), viewpoints(points_.size());
   for (size_t i = 0; i < points_.size(); ++i) {
      const ObjectPoint &p = points_[i];
      const gaze_vec3_t &o = view_origins_[p.view];
      positions[i] = {p.position[0], p.position[1], p.position[2]};
      viewpoints[i] = {static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.z)};
   }
   const perception_detail::SurfaceEstimate surface = perception_detail::estimate_surface(positions, viewpoints, c.surface);
   for (size_t i = 0; i < points_.size(); ++i) {
      ObjectPoint &p = points_[i];
      std::copy(surface.normals[i].begin(), surface.normals[i].end(), p.normal);
      std::copy(surface.curvatures[i].begin(), surface.curvatures[i].end(), p.curvature);
      p.surface_variation = surface.surface_variation[i];
   }
   without_normal_ = surface.without_normal;
   without_curvature_ = surface.without_curvature;
   return finish(SegmentationOutcome::merged);
}

ObjectBox ObjectCloud::tight_bounding_box() const noexcept {
   ObjectBox box;
   if (points_.empty()) return box;
   double lo[3], hi[3];
   for (int a = 0; a < 3; ++a) lo[a] = hi[a] = points_.front().position[a];
   for (const ObjectPoint &p : points_)
      for (int a = 0; a < 3; ++a) {
         lo[a] = std::min<double>(lo[a], p.position[a]);
         hi[a] = std::max<double>(hi[a], p.position[a]);
      }
   box.empty = false;
   box.min = {lo[0], lo[1], lo[2]};
   box.max = {hi[0], hi[1], hi[2]};
   return box;
}

ObjectBox ObjectCloud::bounding_box() const noexcept {
   ObjectBox box = tight_bounding_box();
   if (box.empty) return box;
   const double pad = config_.box_padding;
   box.min = {box.min.x - pad, box.min.y - pad, box.min.z - pad};
   box.max = {box.max.x + pad, box.max.y + pad, box.max.z + pad};
   return box;
}

gaze_cloud_t ObjectCloud::as_cloud() const noexcept {
   gaze_cloud_t cloud{};
   cloud.count = points_.size();
   cloud.stride = sizeof(ObjectPoint);
   if (!points_.empty()) {
      cloud.positions = points_.front().position;
      cloud.normals = points_.front().normal;
      cloud.curvatures = points_.front().curvature;
   }
   if (!view_origins_.empty()) cloud.sensor_origin = view_origins_.back();
   return cloud;
}

void ObjectCloud::clear() noexcept {
   points_.clear();
   view_origins_.clear();
   occupied_.clear();
   without_normal_ = without_curvature_ = 0;
   last_plane_ = PlaneReport{};
}

} // namespace gaze
