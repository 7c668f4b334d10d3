#include "core/objects/cloud_surface.h"

#include "core/common/error.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

namespace gaze {

namespace {

constexpr double kAgreeingCosine = 0.70710678118654752;  // 45°

/// Cell coordinates packed in one key: 21 bits each cover ±1 million cells, kilometres at the radii used.
uint64_t cell_key(long x, long y, long z) {
   constexpr uint64_t mask = (uint64_t{1} << 21) - 1;
   return ((static_cast<uint64_t>(x) & mask) << 42) | ((static_cast<uint64_t>(y) & mask) << 21) |
          (static_cast<uint64_t>(z) & mask);
}

} // namespace

std::vector<Eigen::Vector3d> settle_on_surface(const std::vector<Eigen::Vector3d> &points,
                                               const std::vector<Eigen::Vector3d> &normals, double radius,
                                               double inset) {
   if (points.size() != normals.size())
      fail(GAZE_ERROR_INVALID_ARGUMENT, "settle_on_surface: " + std::to_string(points.size()) + " points but " +
                                            std::to_string(normals.size()) + " normals");
   if (!std::isfinite(radius) || radius < 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "settle_on_surface: radius must be finite and >= 0, got " + std::to_string(radius));
   if (!std::isfinite(inset) || inset < 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "settle_on_surface: inset must be finite and >= 0, got " + std::to_string(inset));
   std::vector<Eigen::Vector3d> unit(points.size(), Eigen::Vector3d::Zero());
   for (size_t i = 0; i < points.size(); ++i) {
      if (!points[i].allFinite() || !normals[i].allFinite())
         fail(GAZE_ERROR_INVALID_ARGUMENT, "settle_on_surface: point " + std::to_string(i) + " or its normal is not finite");
      const double length = normals[i].norm();
      if (length > 0) unit[i] = normals[i] / length;
   }
   std::vector<Eigen::Vector3d> out(points);
   if (radius > 0) {
      // A neighbour lies within `radius` across the normal and along it (a cylinder, not a ball,
      // which would prefer neighbours on the point's own side of the noise), so within √2·radius:
      // the 27 hash cells of that width around a point hold them all.
      const double width = radius * std::sqrt(2.0);
      const auto cell_of = [width](double v) { return static_cast<long>(std::floor(v / width)); };
      std::unordered_multimap<uint64_t, size_t> cells;
      cells.reserve(points.size());
      for (size_t i = 0; i < points.size(); ++i)
         cells.emplace(cell_key(cell_of(points[i].x()), cell_of(points[i].y()), cell_of(points[i].z())), i);
      const double radius2 = radius * radius;
      for (size_t i = 0; i < points.size(); ++i) {
         if (unit[i].isZero()) continue;
         const long cx = cell_of(points[i].x()), cy = cell_of(points[i].y()), cz = cell_of(points[i].z());
         Eigen::Vector3d sum = Eigen::Vector3d::Zero();
         size_t count = 0;
         for (long dx = -1; dx <= 1; ++dx)
            for (long dy = -1; dy <= 1; ++dy)
               for (long dz = -1; dz <= 1; ++dz) {
                  const auto range = cells.equal_range(cell_key(cx + dx, cy + dy, cz + dz));
                  for (auto it = range.first; it != range.second; ++it) {
                     const size_t j = it->second;
                     const Eigen::Vector3d d = points[j] - points[i];
                     const double along = d.dot(unit[i]);
                     if (std::abs(along) > radius || d.squaredNorm() - along * along > radius2) continue;
                     if (unit[j].dot(unit[i]) < kAgreeingCosine) continue;
                     sum += points[j];
                     ++count;
                  }
               }
         // count ≥ 1: the point is its own neighbour.
         const Eigen::Vector3d mean = sum / static_cast<double>(count);
         out[i] -= unit[i] * unit[i].dot(points[i] - mean);
      }
   }
   for (size_t i = 0; i < out.size(); ++i) out[i] -= unit[i] * inset;
   return out;
}

} // namespace gaze
