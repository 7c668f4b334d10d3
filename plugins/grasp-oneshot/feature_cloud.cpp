#include "plugins/grasp-oneshot/feature_cloud.h"

#include <cmath>

namespace gaze::oneshot {

std::vector<FeaturePoint> feature_cloud(const float *positions, size_t position_stride, const float *normals,
                                        size_t normal_stride, const float *curvatures, size_t curvature_stride,
                                        size_t count) {
   std::vector<FeaturePoint> out;
   if (!positions || !normals) return out;
   out.reserve(count);
   for (size_t i = 0; i < count; ++i) {
      const float *p = positions + i * position_stride;
      const float *n = normals + i * normal_stride;
      FeaturePoint f;
      f.position = Eigen::Vector3d(p[0], p[1], p[2]);
      f.normal = Eigen::Vector3d(n[0], n[1], n[2]);
      if (!f.position.allFinite() || !f.normal.allFinite() || f.normal.norm() < 1e-6) continue;
      f.normal.normalize();
      Eigen::Vector3d direction(std::nan(""), 0, 0);
      if (curvatures) {
         const float *c = curvatures + i * curvature_stride;
         if (std::isfinite(c[0]) && std::isfinite(c[1])) {
            f.k1 = std::max(c[0], c[1]);
            f.k2 = std::min(c[0], c[1]);
            direction = Eigen::Vector3d(c[2], c[3], c[4]);
         }
      }
      const SurfaceFrame frame = surface_frame(f.normal, direction);
      f.frame = surface_pose(f.position, frame);
      f.from_curvature = frame.from_curvature;
      out.push_back(f);
   }
   return out;
}

std::vector<float> packed_positions(const std::vector<FeaturePoint> &cloud) {
   std::vector<float> xyz;
   xyz.reserve(3 * cloud.size());
   for (const FeaturePoint &p : cloud)
      for (int a = 0; a < 3; ++a) xyz.push_back(static_cast<float>(p.position[a]));
   return xyz;
}

} // namespace gaze::oneshot
