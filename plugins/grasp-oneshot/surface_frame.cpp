#include "plugins/grasp-oneshot/surface_frame.h"

#include <algorithm>
#include <cmath>

namespace gaze::oneshot {

SurfaceFrame surface_frame(const Eigen::Vector3d &normal, const Eigen::Vector3d &direction) noexcept {
   SurfaceFrame out;
   const Eigen::Vector3d z = normal.normalized();
   Eigen::Vector3d x = Eigen::Vector3d::Zero();
   if (direction.allFinite()) {
      x = direction - direction.dot(z) * z;
      out.from_curvature = x.norm() > kDegenerateDirection * std::max(1.0, direction.norm());
   }
   if (!out.from_curvature) {
      int least = 0;
      for (int a = 1; a < 3; ++a)
         if (std::fabs(z[a]) < std::fabs(z[least])) least = a;
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(least);
      x = axis - axis.dot(z) * z;
   }
   x.normalize();
   if (out.from_curvature) {
      // The sign: the tangent axis nearer the vertical points up (surface_frame.h).
      const double y_up = z.cross(x).z();
      if ((std::fabs(y_up) >= std::fabs(x.z()) ? y_up : x.z()) < 0) x = -x;
   }
   out.rotation.col(0) = x;
   out.rotation.col(1) = z.cross(x);
   out.rotation.col(2) = z;
   return out;
}

bool gravity_signed(const Eigen::Matrix3d &rotation) noexcept {
   return std::max(std::fabs(rotation(2, 0)), std::fabs(rotation(2, 1))) >= kGravitySigned;
}

Eigen::Isometry3d surface_pose(const Eigen::Vector3d &point, const SurfaceFrame &frame) noexcept {
   Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
   pose.linear() = frame.rotation;
   pose.translation() = point;
   return pose;
}

} // namespace gaze::oneshot
