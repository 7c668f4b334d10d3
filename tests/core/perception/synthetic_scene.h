#pragma once
/// @file synthetic_scene.h
/// @brief A ray-cast depth view of a table (z = 0) with a can (Ø66 × 122 mm, axis at the origin) and a
/// small ball distractor, for the perception tests. Reproducible: its own RNG and Box–Muller.

#include <gaze/types.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace gaze::test {

/// @brief What the scene holds; every length in metres.
struct Scene {
   bool table = true;
   double table_half_size = 0.4;     ///< the table top is the square |x|, |y| ≤ this
   bool can = true;
   double can_radius = 0.033, can_height = 0.122;
   bool ball = true;
   std::array<double, 3> ball_centre = {0.15, -0.12, 0.02};
   double ball_radius = 0.02;
   double noise = 0.0005;            ///< σ of the depth error along each ray
   uint32_t width = 320, height = 240;  ///< half a Carmine frame
   double fx = 291.5, fy = 289.5;
   uint32_t seed = 7;
};

/// @brief A camera position at `distance` from `target`, at `azimuth_deg` about +z and `elevation_deg`.
inline gaze_vec3_t eye_at(double azimuth_deg, double elevation_deg, double distance,
                          const gaze_vec3_t &target = {0.0, 0.0, 0.06}) {
   const double a = azimuth_deg * M_PI / 180.0, e = elevation_deg * M_PI / 180.0;
   return {target.x + distance * std::cos(e) * std::cos(a), target.y + distance * std::cos(e) * std::sin(a),
           target.z + distance * std::sin(e)};
}

/// @brief The view's points (x y z triples, world frame) seen from `eye` looking at `target`; rays
/// that miss everything give no point.
inline std::vector<float> render(const Scene &s, const gaze_vec3_t &eye, const gaze_vec3_t &target = {0.0, 0.0, 0.06}) {
   using V = std::array<double, 3>;
   const auto sub = [](V a, V b) { return V{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
   const auto dot = [](V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
   const auto cross = [](V a, V b) { return V{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; };
   const auto unit = [&](V a) {
      const double n = std::sqrt(dot(a, a));
      return V{a[0] / n, a[1] / n, a[2] / n};
   };
   const V o = {eye.x, eye.y, eye.z};
   const V z = unit(sub({target.x, target.y, target.z}, o));
   const V x = unit(cross(z, {0.0, 0.0, 1.0}));
   const V y = cross(z, x);

   std::mt19937 rng(s.seed);
   const auto uniform = [&] { return (static_cast<double>(rng()) + 0.5) / 4294967296.0; };
   const auto gaussian = [&] { return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform()); };

   std::vector<float> out;
   const double cx = (s.width - 1) / 2.0, cy = (s.height - 1) / 2.0;
   const double inf = std::numeric_limits<double>::infinity();
   for (uint32_t row = 0; row < s.height; ++row)
      for (uint32_t col = 0; col < s.width; ++col) {
         const double px = (col - cx) / s.fx, py = (row - cy) / s.fy;
         const V d = unit({z[0] + px * x[0] + py * y[0], z[1] + px * x[1] + py * y[1], z[2] + px * x[2] + py * y[2]});
         double best = inf;
         if (s.table && d[2] < 0.0) {
            const double t = -o[2] / d[2];
            const double hx = o[0] + t * d[0], hy = o[1] + t * d[1];
            if (std::fabs(hx) <= s.table_half_size && std::fabs(hy) <= s.table_half_size) best = std::min(best, t);
         }
         if (s.can) {
            const double a = d[0] * d[0] + d[1] * d[1], b = 2.0 * (o[0] * d[0] + o[1] * d[1]),
                         c = o[0] * o[0] + o[1] * o[1] - s.can_radius * s.can_radius;
            const double disc = b * b - 4.0 * a * c;
            if (a > 0.0 && disc >= 0.0) {
               const double t = (-b - std::sqrt(disc)) / (2.0 * a);
               const double hz = o[2] + t * d[2];
               if (t > 0.0 && hz >= 0.0 && hz <= s.can_height) best = std::min(best, t);
            }
            if (d[2] != 0.0) {
               const double t = (s.can_height - o[2]) / d[2];
               const double hx = o[0] + t * d[0], hy = o[1] + t * d[1];
               if (t > 0.0 && hx * hx + hy * hy <= s.can_radius * s.can_radius) best = std::min(best, t);
            }
         }
         if (s.ball) {
            const V oc = sub(o, {s.ball_centre[0], s.ball_centre[1], s.ball_centre[2]});
            const double b = dot(oc, d), c = dot(oc, oc) - s.ball_radius * s.ball_radius, disc = b * b - c;
            if (disc >= 0.0) {
               const double t = -b - std::sqrt(disc);
               if (t > 0.0) best = std::min(best, t);
            }
         }
         if (best == inf) continue;
         const double t = best + s.noise * gaussian();
         for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(o[i] + t * d[i]));
      }
   return out;
}

} // namespace gaze::test
