// The only translation unit of gaze that includes PCL (compile time: docs/perception.md). Only
// headers whose templates PCL 1.13 instantiates for PointXYZ / Normal are used, so nothing of PCL's
// impl/*.hpp is compiled here.
#include "core/perception/pcl_steps.h"

#include "core/perception/quadric_curvature.h"

#include <pcl/features/normal_3d.h>
#include <pcl/features/principal_curvatures.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace gaze::perception_detail {

static_assert(std::is_same<pcl::index_t, int>::value, "quadric_curvature takes PCL's indices as int");

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

Cloud::Ptr to_cloud(const std::vector<Point3f> &points) {
   Cloud::Ptr cloud(new Cloud);
   cloud->resize(points.size());
   for (size_t i = 0; i < points.size(); ++i) (*cloud)[i] = pcl::PointXYZ(points[i][0], points[i][1], points[i][2]);
   cloud->width = static_cast<uint32_t>(points.size());
   cloud->height = 1;
   cloud->is_dense = true;  // true by construction: the caller passes finite points only
   return cloud;
}

/// PCL's perpendicular-plane model with its random generator seeded by us (PCL seeds every model
/// with 12345 or the clock and offers no setter; the generator is a protected member), and with
/// PCL's degenerate-sample test made silent: PCL logs an error for every collinear or too close
/// triple it draws, up to 1000 per trial, and on a line or a few close points every triple is one.
class SeededPerpendicularPlane : public pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ> {
public:
   SeededPerpendicularPlane(const PointCloudConstPtr &cloud, uint32_t seed)
       : pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>(cloud, false) {
      rng_alg_.seed(seed);
   }

protected:
   /// SampleConsensusModelPlane::isSampleGood, same test, without the message.
   bool isSampleGood(const pcl::Indices &samples) const override {
      if (samples.size() != sample_size_) return false;
      const Eigen::Vector3f p0 = (*input_)[samples[0]].getVector3fMap();
      const Eigen::Vector3f p1 = (*input_)[samples[1]].getVector3fMap();
      const Eigen::Vector3f p2 = (*input_)[samples[2]].getVector3fMap();
      return (p1 - p0).cross(p2 - p0).stableNorm() >= Eigen::NumTraits<float>::dummy_precision();
   }
};

/// Height along `axis` (unit) where the line through the centre's projection meets the plane; NaN
/// when the plane is (nearly) parallel to the axis.
double plane_height(const Eigen::Vector4d &plane, const Eigen::Vector3d &axis, const Eigen::Vector3d &centre) {
   const Eigen::Vector3d n = plane.head<3>();
   const double along = n.dot(axis);
   if (!(std::fabs(along) > 1e-6)) return std::numeric_limits<double>::quiet_NaN();
   const Eigen::Vector3d foot = centre - centre.dot(axis) * axis;
   return -(n.dot(foot) + plane[3]) / along;
}

/// Makes the largest-magnitude component positive (first on ties): eigenvectors have no sign.
void canonical_sign(float &x, float &y, float &z) {
   float *c[3] = {&x, &y, &z};
   int largest = 0;
   for (int i = 1; i < 3; ++i)
      if (std::fabs(*c[i]) > std::fabs(*c[largest])) largest = i;
   if (*c[largest] < 0.0f) x = -x, y = -y, z = -z;
}

} // namespace

PlaneFit fit_table_plane(const std::vector<Point3f> &points, const TableSegmentationConfig &table,
                         const gaze_vec3_t &workspace_centre, uint32_t seed) {
   PlaneFit fit;
   // Guard: RANSAC needs 3 points, and a plane with fewer than min_inliers would be refused anyway.
   if (points.size() < std::max<size_t>(3, table.min_inliers)) return fit;
   fit.attempted = true;

   const Eigen::Vector3d axis = Eigen::Vector3d(table.axis.x, table.axis.y, table.axis.z).normalized();
   const Eigen::Vector3d centre(workspace_centre.x, workspace_centre.y, workspace_centre.z);
   const double height_min = table.height_min, height_max = table.height_max;

   const Cloud::Ptr cloud = to_cloud(points);
   const auto model = std::make_shared<SeededPerpendicularPlane>(cloud, seed);
   model->setAxis(axis.cast<float>());
   model->setEpsAngle(table.angle_tolerance_deg * M_PI / 180.0);
   model->setModelConstraints([axis, centre, height_min, height_max](const Eigen::VectorXf &c) {
      const double h = plane_height(c.cast<double>().head<4>(), axis, centre);
      return std::isfinite(h) && h >= height_min && h <= height_max;
   });

   // Adaptive RANSAC (Fischler and Bolles 1981, with the trial bound of Hartley and Zisserman,
   // sec. 4.7.1): draw minimal samples from the seeded model, keep the plane with the most inliers,
   // and stop once an outlier-free sample has been drawn with the configured probability. Our own
   // loop rather than pcl::RandomSampleConsensus, so that "no plane" is a silent result and the
   // trial count is ours to report. A degenerate sample counts as a trial.
   const double threshold = table.distance_threshold;
   const double point_count = static_cast<double>(points.size());
   const double log_failure = std::log(1.0 - table.probability);
   const int max_trials = static_cast<int>(std::min<uint32_t>(table.max_iterations, 1u << 30));
   double trials_needed = std::numeric_limits<double>::infinity();
   int trial = 0;  // the sampler may move it past the limit when it finds no usable sample
   int iterations = 0;
   size_t best_count = 0;
   pcl::Indices sample;
   Eigen::VectorXf candidate(4), best(4);
   while (trial < max_trials && static_cast<double>(trial) < trials_needed) {
      model->getSamples(trial, sample);
      ++trial;
      iterations = std::min(trial, max_trials);
      if (sample.empty()) break;  // no non-degenerate sample could be drawn: no plane here
      if (!model->computeModelCoefficients(sample, candidate)) continue;
      const size_t count = model->countWithinDistance(candidate, threshold);  // 0 for a model the constraints refuse
      if (count <= best_count) continue;
      best_count = count;
      best = candidate;
      const double clean_sample = std::pow(static_cast<double>(count) / point_count, 3.0);
      trials_needed = clean_sample >= 1.0 ? 0.0 : log_failure / std::log1p(-std::max(clean_sample, 1e-12));
   }
   fit.iterations = static_cast<uint32_t>(iterations);
   fit.ransac_inliers = best_count;
   if (best_count == 0) return fit;

   Eigen::VectorXf chosen = best;
   if (table.refine) {
      pcl::Indices inliers;
      model->selectWithinDistance(best, threshold, inliers);
      if (inliers.size() > 3) {
         Eigen::VectorXf refined;
         // Falls back to the given model when the refit breaks the axis or height constraint.
         model->optimizeModelCoefficients(inliers, best, refined);
         fit.refined = refined != best;
         chosen = refined;
      }
   }
   Eigen::Vector4d plane = chosen.cast<double>().head<4>();
   plane /= plane.head<3>().norm();
   if (plane.head<3>().dot(axis) < 0.0) plane = -plane;
   fit.coefficients = {plane[0], plane[1], plane[2], plane[3]};
   fit.height = plane_height(plane, axis, centre);

   uint64_t inliers = 0;
   for (const Point3f &p : points) {
      const double distance = plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3];
      inliers += std::fabs(distance) <= threshold;
   }
   fit.found = inliers >= table.min_inliers;
   return fit;
}

std::vector<std::vector<uint32_t>> euclidean_clusters(const std::vector<Point3f> &points, double tolerance) {
   std::vector<std::vector<uint32_t>> out;
   if (points.empty()) return out;  // guard: PCL's kd-tree refuses an empty cloud
   const Cloud::Ptr cloud = to_cloud(points);
   const pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>(false));
   pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
   extraction.setClusterTolerance(tolerance);
   extraction.setMinClusterSize(1);  // size limits are applied, and reported, by the caller
   extraction.setMaxClusterSize(std::numeric_limits<pcl::uindex_t>::max());
   extraction.setSearchMethod(tree);
   extraction.setInputCloud(cloud);
   std::vector<pcl::PointIndices> clusters;
   extraction.extract(clusters);
   out.reserve(clusters.size());
   for (const pcl::PointIndices &cluster : clusters) {
      std::vector<uint32_t> indices(cluster.indices.begin(), cluster.indices.end());
      std::sort(indices.begin(), indices.end());
      out.push_back(std::move(indices));
   }
   // PCL orders by size with an unstable sort; order by lowest index instead (clusters are disjoint).
   std::sort(out.begin(), out.end(), [](const auto &a, const auto &b) { return a.front() < b.front(); });
   return out;
}

SurfaceEstimate estimate_surface(const std::vector<Point3f> &points, const std::vector<Point3f> &viewpoints,
                                 const SurfaceEstimationConfig &surface) {
   const size_t n = points.size();
   SurfaceEstimate out;
   out.normals.assign(n, {kNaN, kNaN, kNaN});
   out.surface_variation.assign(n, kNaN);
   out.curvatures.assign(n, {kNaN, kNaN, kNaN, kNaN, kNaN});
   out.without_normal = out.without_curvature = n;
   if (n < 3) return out;  // guard: no neighbourhood can hold a plane

   const Cloud::Ptr cloud = to_cloud(points);
   const pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>(true));
   tree->setInputCloud(cloud);

   // Per point, in parallel, what pcl::NormalEstimation::computeFeature does serially: neighbours by k or
   // radius, the covariance plane (computeMeanAndCovarianceMatrix + solvePlaneParameters), NaN when
   // that fails; then the normal faces the sensor of the view the point came from. The same per-point
   // arithmetic in the same order, so the results do not depend on the thread count.
   pcl::PointCloud<pcl::Normal> normals;
   normals.resize(n);
   tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 256), [&](const tbb::blocked_range<size_t> &range) {
      pcl::Indices neighbours;
      std::vector<float> distances;
      EIGEN_ALIGN16 Eigen::Matrix3f covariance;
      Eigen::Vector4f centroid;
      for (size_t i = range.begin(); i != range.end(); ++i) {
         pcl::Normal &m = normals[i];
         const auto index = static_cast<pcl::index_t>(i);
         const int found = surface.normal_neighbours > 0
                               ? tree->nearestKSearch(index, static_cast<int>(surface.normal_neighbours), neighbours, distances)
                               : tree->radiusSearch(index, surface.normal_radius, neighbours, distances);
         if (found <= 0 || neighbours.size() < 3 || pcl::computeMeanAndCovarianceMatrix(*cloud, neighbours, covariance, centroid) == 0) {
            m.normal_x = m.normal_y = m.normal_z = m.curvature = kNaN;
            continue;
         }
         pcl::solvePlaneParameters(covariance, m.normal_x, m.normal_y, m.normal_z, m.curvature);
         if (std::isfinite(m.normal_x) && std::isfinite(m.normal_y) && std::isfinite(m.normal_z))
            pcl::flipNormalTowardsViewpoint((*cloud)[i], viewpoints[i][0], viewpoints[i][1], viewpoints[i][2], m.normal_x,
                                            m.normal_y, m.normal_z);
      }
   });

   out.without_normal = 0;
   std::vector<uint32_t> with_normal;
   with_normal.reserve(n);
   for (size_t i = 0; i < n; ++i) {
      const pcl::Normal &m = normals[i];
      if (!(std::isfinite(m.normal_x) && std::isfinite(m.normal_y) && std::isfinite(m.normal_z))) {
         ++out.without_normal;
         continue;
      }
      out.normals[i] = {m.normal_x, m.normal_y, m.normal_z};
      out.surface_variation[i] = m.curvature;
      with_normal.push_back(static_cast<uint32_t>(i));
   }

   out.without_curvature = n;
   if (surface.curvature_method == CurvatureMethod::quadric) {
      std::vector<uint8_t> has_curvature(with_normal.size(), 0);
      tbb::parallel_for(tbb::blocked_range<size_t>(0, with_normal.size(), 128), [&](const tbb::blocked_range<size_t> &range) {
         pcl::Indices neighbours;
         std::vector<float> distances;
         for (size_t j = range.begin(); j != range.end(); ++j) {
            const uint32_t i = with_normal[j];
            if (tree->radiusSearch(static_cast<pcl::index_t>(i), surface.curvature_radius, neighbours, distances) <= 0) continue;
            PrincipalCurvature k;
            if (!quadric_curvature(points, i, out.normals[i], neighbours.data(), neighbours.size(), surface.curvature_radius, k))
               continue;
            out.curvatures[i] = {k.k1, k.k2, k.direction[0], k.direction[1], k.direction[2]};
            has_curvature[j] = 1;
         }
      });
      for (const uint8_t c : has_curvature) out.without_curvature -= c;
   } else if (with_normal.size() >= 3) {
      // PCL's estimator reads the normals of every neighbour: give it only points that have one.
      std::vector<Point3f> subset_points;
      pcl::PointCloud<pcl::Normal>::Ptr subset_normals(new pcl::PointCloud<pcl::Normal>);
      subset_points.reserve(with_normal.size());
      for (const uint32_t i : with_normal) {
         subset_points.push_back(points[i]);
         pcl::Normal m = normals[i];
         subset_normals->push_back(m);
      }
      const Cloud::Ptr subset = to_cloud(subset_points);
      const pcl::search::KdTree<pcl::PointXYZ>::Ptr subset_tree(new pcl::search::KdTree<pcl::PointXYZ>(true));
      pcl::PointCloud<pcl::PrincipalCurvatures> curvatures;
      pcl::PrincipalCurvaturesEstimation<pcl::PointXYZ, pcl::Normal, pcl::PrincipalCurvatures> pce;
      pce.setInputCloud(subset);
      pce.setInputNormals(subset_normals);
      pce.setSearchMethod(subset_tree);
      pce.setRadiusSearch(surface.curvature_radius);
      pce.compute(curvatures);
      for (size_t j = 0; j < with_normal.size(); ++j) {
         pcl::PrincipalCurvatures c = curvatures[j];
         if (!(std::isfinite(c.pc1) && std::isfinite(c.pc2) && std::isfinite(c.principal_curvature_x) &&
               std::isfinite(c.principal_curvature_y) && std::isfinite(c.principal_curvature_z)))
            continue;
         canonical_sign(c.principal_curvature_x, c.principal_curvature_y, c.principal_curvature_z);
         out.curvatures[with_normal[j]] = {c.pc1, c.pc2, c.principal_curvature_x, c.principal_curvature_y,
                                           c.principal_curvature_z};
         --out.without_curvature;
      }
   }
   return out;
}

} // namespace gaze::perception_detail
