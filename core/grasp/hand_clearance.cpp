#include "core/grasp/hand_clearance.h"

#include "core/common/error.h"
#include "core/common/pose_check.h"
#include "core/hand/posed_primitive.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace gaze {

double signed_distance(const PosedPrimitive &p, const Eigen::Vector3d &x) noexcept {
   if (p.shape != GAZE_PRIMITIVE_BOX) return std::sqrt(p.core_distance_squared(x.x(), x.y(), x.z())) - p.size[0];
   // Box: q = |local| − h per axis; outside the box the length of max(q, 0), inside the largest q.
   double outside_squared = 0.0, inside = -std::numeric_limits<double>::infinity();
   for (int i = 0; i < 3; ++i) {
      const double q = std::fabs(p.box_coordinate(i, x.x(), x.y(), x.z())) - p.size[i];
      if (q > 0) outside_squared += q * q;
      inside = std::max(inside, q);
   }
   return outside_squared > 0 ? std::sqrt(outside_squared) : inside;
}

PosedPrimitive posed_primitive(const gaze_primitive_t &primitive, const std::string &what) {
   check_pose(primitive.pose, what + ".pose");
   const double *s = primitive.size;
   const auto finite_at_least = [&](int i, double low, bool strict) {
      if (!std::isfinite(s[i]) || (strict ? !(s[i] > low) : !(s[i] >= low)))
         fail(GAZE_ERROR_INVALID_ARGUMENT, what + ".size[" + std::to_string(i) + "] = " + std::to_string(s[i]) +
                                                 (strict ? " must be finite and > 0" : " must be finite and ≥ 0"));
   };
   switch (primitive.shape) {
   case GAZE_PRIMITIVE_SPHERE: finite_at_least(0, 0, true); break;
   case GAZE_PRIMITIVE_CAPSULE: finite_at_least(0, 0, true); finite_at_least(1, 0, false); break;
   case GAZE_PRIMITIVE_BOX: for (int i = 0; i < 3; ++i) finite_at_least(i, 0, false); break;
   default: fail(GAZE_ERROR_INVALID_ARGUMENT, what + ".shape = " + std::to_string(primitive.shape) + " is no primitive shape");
   }
   const gaze_quat_t &q = primitive.pose.orientation;
   Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
   pose.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
   pose.translation() = Eigen::Vector3d(primitive.pose.position.x, primitive.pose.position.y, primitive.pose.position.z);
   return PosedPrimitive::make(primitive.shape, primitive.link, pose, s);
}

HandClearance hand_clearance(const std::vector<gaze_primitive_t> &primitives, const float *xyz, size_t count) {
   if (count > 0 && !xyz) fail(GAZE_ERROR_INVALID_ARGUMENT, "cloud: NULL positions with " + std::to_string(count) + " points");
   std::vector<PosedPrimitive> posed;
   posed.reserve(primitives.size());
   for (size_t i = 0; i < primitives.size(); ++i)
      posed.push_back(posed_primitive(primitives[i], "primitives[" + std::to_string(i) + "]"));
   for (size_t i = 0; i < count; ++i)
      if (!(std::isfinite(xyz[3 * i]) && std::isfinite(xyz[3 * i + 1]) && std::isfinite(xyz[3 * i + 2])))
         fail(GAZE_ERROR_INVALID_ARGUMENT, "cloud point " + std::to_string(i) + " is not finite");

   HandClearance result;
   for (size_t i = 0; i < count; ++i) {
      const Eigen::Vector3d x(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
      bool inside = false;
      for (size_t k = 0; k < posed.size(); ++k) {
         const PosedPrimitive &p = posed[k];
         // |x − centre| − extent bounds the distance from below: skip primitives that cannot
         // improve the minimum and cannot contain the point.
         const double lower_bound = (x - Eigen::Vector3d(p.centre[0], p.centre[1], p.centre[2])).norm() - p.extent();
         if (lower_bound >= result.clearance && lower_bound >= 0) continue;
         const double d = signed_distance(p, x);
         if (d < 0) inside = true;
         if (d < result.clearance) {
            result.clearance = d;
            result.point = static_cast<int64_t>(i);
            result.primitive = static_cast<int64_t>(k);
         }
      }
      if (inside) ++result.penetrating_points;
   }
   return result;
}

} // namespace gaze
