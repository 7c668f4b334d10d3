#include "core/views/camera_frame.h"

#include "core/common/error.h"

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>

namespace gaze {

namespace {

bool finite(const gaze_vec3_t &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string text(const gaze_vec3_t &v) {
   std::ostringstream os;
   os.precision(17);
   os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
   return os.str();
}

} // namespace

gaze_quat_t canonical_quaternion(const gaze_quat_t &q) {
   if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w)))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "quaternion is not finite");
   const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
   if (!(norm > 0.0)) fail(GAZE_ERROR_INVALID_ARGUMENT, "quaternion is zero");
   // The first non-zero of w, x, y, z decides the sign.
   double lead = q.w;
   if (lead == 0.0) lead = q.x != 0.0 ? q.x : (q.y != 0.0 ? q.y : q.z);
   const double s = (lead < 0.0 ? -1.0 : 1.0) / norm;
   return {q.x * s, q.y * s, q.z * s, q.w * s};
}

Eigen::Matrix3d rotation_matrix(const gaze_quat_t &q) {
   const gaze_quat_t u = canonical_quaternion(q);
   // Eigen's constructor takes w first; its storage is x, y, z, w like gaze_quat_t.
   return Eigen::Quaterniond(u.w, u.x, u.y, u.z).toRotationMatrix();
}

gaze_quat_t quaternion_from_rotation(const Eigen::Matrix3d &rotation) {
   if (!rotation.allFinite()) fail(GAZE_ERROR_INVALID_ARGUMENT, "rotation matrix is not finite");
   const double orthogonality = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
   if (orthogonality > 1e-6) {
      std::ostringstream os;
      os << "rotation matrix is not orthonormal (|RᵀR − I| = " << orthogonality << ")";
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }
   if (rotation.determinant() < 0.0) fail(GAZE_ERROR_INVALID_ARGUMENT, "rotation matrix is a reflection (determinant −1)");
   // Eigen converts by Shepperd's method (largest diagonal pivot), accurate for every rotation.
   const Eigen::Quaterniond q(rotation);
   return canonical_quaternion({q.x(), q.y(), q.z(), q.w()});
}

Eigen::Vector3d optical_axis(const gaze_pose_t &pose) { return rotation_matrix(pose.orientation).col(2); }

gaze_pose_t look_at(const gaze_vec3_t &eye, const gaze_vec3_t &target, const gaze_vec3_t &up_hint) {
   if (!finite(eye)) fail(GAZE_ERROR_INVALID_ARGUMENT, "look_at: eye " + text(eye) + " is not finite");
   if (!finite(target)) fail(GAZE_ERROR_INVALID_ARGUMENT, "look_at: target " + text(target) + " is not finite");
   if (!finite(up_hint)) fail(GAZE_ERROR_INVALID_ARGUMENT, "look_at: up_hint " + text(up_hint) + " is not finite");
   const Eigen::Vector3d forward = to_eigen(target) - to_eigen(eye);
   const double distance = forward.norm();
   if (!(distance > 0.0))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "look_at: eye and target coincide at " + text(eye));
   const Eigen::Vector3d up_vector = to_eigen(up_hint);
   if (!(up_vector.norm() > 0.0)) fail(GAZE_ERROR_INVALID_ARGUMENT, "look_at: up_hint is zero");

   const Eigen::Vector3d z = forward / distance;
   Eigen::Vector3d up = up_vector.normalized();
   // y ≈ −up and x = y × z give x = z × up; |z × up| = sin of the angle between them.
   Eigen::Vector3d x = z.cross(up);
   if (x.norm() < 1e-6) {
      int axis = 0;
      z.cwiseAbs().minCoeff(&axis);  // the first of the least aligned world axes
      up = Eigen::Vector3d::Unit(axis);
      x = z.cross(up);
   }
   x.normalize();
   const Eigen::Vector3d y = z.cross(x);
   Eigen::Matrix3d rotation;
   rotation.col(0) = x;
   rotation.col(1) = y;
   rotation.col(2) = z;
   return {eye, quaternion_from_rotation(rotation)};
}

} // namespace gaze
