#include "core/common/pose_check.h"

#include "core/common/error.h"

#include <cmath>
#include <sstream>

namespace gaze {

namespace {
bool finite(const gaze_vec3_t &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
} // namespace

void check_pose(const gaze_pose_t &pose, const std::string &what) {
   const gaze_quat_t &q = pose.orientation;
   if (!finite(pose.position)) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": position is not finite");
   if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w)))
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": orientation quaternion is not finite");
   const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
   if (std::fabs(norm - 1.0) > kQuaternionNormTolerance) {
      std::ostringstream os;
      os << what << ": orientation quaternion has norm " << norm
         << ", expected unit length (x, y, z, w order)";
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }
}

void check_intrinsics(const gaze_intrinsics_t &k, const std::string &what) {
   std::ostringstream os;
   if (k.width == 0 || k.height == 0) os << "image size " << k.width << "x" << k.height << " is empty";
   else if (!(std::isfinite(k.fx) && k.fx > 0) || !(std::isfinite(k.fy) && k.fy > 0))
      os << "focal lengths fx=" << k.fx << ", fy=" << k.fy << " must be positive";
   else if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) os << "principal point is not finite";
   else if (!(std::isfinite(k.min_range) && k.min_range >= 0) || !(std::isfinite(k.max_range)))
      os << "range limits min=" << k.min_range << ", max=" << k.max_range << " are not finite and non-negative";
   else if (!(k.min_range < k.max_range))
      os << "near range " << k.min_range << " must be less than far range " << k.max_range;
   else return;
   fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": " + os.str());
}

} // namespace gaze
