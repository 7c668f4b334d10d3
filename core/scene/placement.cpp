#include "core/scene/placement.h"

#include <cmath>

namespace gaze {

namespace {

/// splitmix64 (Steele, Lea, Flood 2014): the sequence docs/scene.md spells out.
class SplitMix64 {
public:
   explicit SplitMix64(uint64_t state) : state_(state) {}
   uint64_t next() noexcept {
      uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      return z ^ (z >> 31);
   }
   /// In [0, 1): the top 53 bits over 2^53.
   double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

private:
   uint64_t state_;
};

constexpr double kPi = 3.14159265358979323846;

} // namespace

PlacementDraw placement_draw(const ObjectPlacement &p) noexcept {
   SplitMix64 rng(p.seed);
   const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
   PlacementDraw draw;
   draw.yaw = p.yaw_min + u1 * (p.yaw_max - p.yaw_min);
   const double rho = p.offset * std::sqrt(u2), phi = 2.0 * kPi * u3;
   draw.dx = rho * std::cos(phi);
   draw.dy = rho * std::sin(phi);
   return draw;
}

gaze_pose_t placed_pose(const gaze_pose_t &pose, const ObjectPlacement &placement) noexcept {
   const PlacementDraw d = placement_draw(placement);
   const double s = std::sin(0.5 * d.yaw), c = std::cos(0.5 * d.yaw);
   const gaze_quat_t &q = pose.orientation;
   gaze_pose_t out = pose;
   out.position.x += d.dx;
   out.position.y += d.dy;
   // (0, 0, s, c) ⊗ (x, y, z, w), Hamilton product.
   out.orientation = {c * q.x - s * q.y, c * q.y + s * q.x, c * q.z + s * q.w, c * q.w - s * q.z};
   return out;
}

} // namespace gaze
