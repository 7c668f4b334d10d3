#include "core/common/grasp_check.h"

#include "core/common/error.h"
#include "core/common/pose_check.h"

#include <cmath>

namespace gaze {

namespace {

bool finite(const gaze_vec3_t &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
double norm(const gaze_vec3_t &v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
/// Normals are unit vectors (SPEC.md); the same tolerance as quaternions.
constexpr double kUnitTolerance = kQuaternionNormTolerance;

} // namespace

void check_grasp(const gaze_grasp_t &g, const std::string &what) {
   const gaze_trajectory_t &t = g.trajectory;
   if (t.waypoint_count == 0) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": trajectory is empty (a grasp needs ≥ 1 waypoint)");
   if (!t.waypoints) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": trajectory.waypoints is NULL with a count");
   for (uint32_t i = 0; i < t.waypoint_count; ++i) {
      const gaze_waypoint_t &w = t.waypoints[i];
      const std::string at = what + ": waypoint " + std::to_string(i);
      check_pose(w.wrist, at + " wrist");
      if (w.joint_count > 0 && !w.joints) fail(GAZE_ERROR_INVALID_ARGUMENT, at + ": joints is NULL with a count");
      for (uint32_t j = 0; j < w.joint_count; ++j)
         if (!std::isfinite(w.joints[j])) fail(GAZE_ERROR_INVALID_ARGUMENT, at + ": joint " + std::to_string(j) + " is not finite");
      if (w.primitive_count > 0 && !w.primitives)
         fail(GAZE_ERROR_INVALID_ARGUMENT, at + ": primitives is NULL with a count");
      for (uint32_t p = 0; p < w.primitive_count; ++p) {
         const gaze_primitive_t &prim = w.primitives[p];
         check_pose(prim.pose, at + " primitive " + std::to_string(p));
         if (prim.shape < GAZE_PRIMITIVE_SPHERE || prim.shape > GAZE_PRIMITIVE_BOX)
            fail(GAZE_ERROR_INVALID_ARGUMENT, at + " primitive " + std::to_string(p) + ": unknown shape " + std::to_string(prim.shape));
         for (double s : prim.size)
            if (!std::isfinite(s) || s < 0)
               fail(GAZE_ERROR_INVALID_ARGUMENT, at + " primitive " + std::to_string(p) + ": size is negative or not finite");
      }
   }
   if (t.squeeze_joint_count > 0 && !t.squeeze_joints)
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": squeeze_joints is NULL with a count");
   for (uint32_t j = 0; j < t.squeeze_joint_count; ++j)
      if (!std::isfinite(t.squeeze_joints[j]))
         fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": squeeze joint " + std::to_string(j) + " is not finite");
   if (g.contact_count > 0 && !g.contacts) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": contacts is NULL with a count");
   for (uint32_t i = 0; i < g.contact_count; ++i) {
      const gaze_contact_t &c = g.contacts[i];
      const std::string at = what + ": contact " + std::to_string(i);
      if (!std::isfinite(c.weight) || c.weight < 0)
         fail(GAZE_ERROR_INVALID_ARGUMENT, at + ": weight " + std::to_string(c.weight) + " must be finite and ≥ 0");
      if (!finite(c.position)) fail(GAZE_ERROR_INVALID_ARGUMENT, at + ": position is not finite");
      if (!finite(c.normal) || std::fabs(norm(c.normal) - 1.0) > kUnitTolerance)
         fail(GAZE_ERROR_INVALID_ARGUMENT, at + ": normal has length " + std::to_string(norm(c.normal)) + ", expected a unit vector");
   }
   if (g.link_normal_count > 0 && !g.link_normals)
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": link_normals is NULL with a count");
   for (uint32_t i = 0; i < g.link_normal_count; ++i)
      if (!finite(g.link_normals[i]) || std::fabs(norm(g.link_normals[i]) - 1.0) > kUnitTolerance)
         fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": link normal " + std::to_string(i) + " has length " +
                                               std::to_string(norm(g.link_normals[i])) + ", expected a unit vector");
}

} // namespace gaze
