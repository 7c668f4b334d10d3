#pragma once
/// @file mjcf_text.h
/// @brief Numbers and placements as MJCF attribute text: 17 significant digits (a double reads back
/// exactly), quaternions in MJCF's w x y z order with w ≥ 0.

#include <Eigen/Geometry>

#include <cstdio>
#include <string>

namespace gaze::sim::mjcf {

inline std::string number(double v) {
   char text[40];
   std::snprintf(text, sizeof text, "%.17g", v);
   return text;
}

inline std::string vec3(const Eigen::Vector3d &v) { return number(v.x()) + " " + number(v.y()) + " " + number(v.z()); }

/// @brief "w x y z" of a rotation.
inline std::string quat(const Eigen::Matrix3d &rotation) {
   Eigen::Quaterniond q(rotation);
   q.normalize();
   if (q.w() < 0) q.coeffs() *= -1.0;
   return number(q.w()) + " " + number(q.x()) + " " + number(q.y()) + " " + number(q.z());
}

/// @brief `pos="…" quat="…"` of a frame.
inline std::string placement(const Eigen::Isometry3d &t) {
   return "pos=\"" + vec3(t.translation()) + "\" quat=\"" + quat(t.linear()) + "\"";
}

} // namespace gaze::sim::mjcf
