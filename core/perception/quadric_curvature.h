#pragma once
/// @file quadric_curvature.h
/// @brief Metric principal curvatures of a point-sampled surface: a quadric height field fitted to a
/// point's neighbourhood in its tangent frame. Internal to core/perception (PCL-free).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gaze::perception_detail {

/// @brief Principal curvatures at a point, 1/m, and the direction of the larger one.
struct PrincipalCurvature {
   float k1 = 0.0f;                   ///< larger principal curvature
   float k2 = 0.0f;                   ///< smaller principal curvature, k1 ≥ k2
   std::array<float, 3> direction{};  ///< unit tangent along which the curvature is k1
};

/// @brief Fewest neighbours (the point included) the fit accepts: 6 unknowns and some redundancy.
inline constexpr size_t kMinQuadricNeighbours = 10;

/// @brief Fits h = a x² + b x y + c y² + d x + e y + f, least squares, to `neighbours` (indices into
/// `points`) expressed in the tangent frame (u, v, n) of `points[centre]` with unit normal `normal`,
/// then reads k1 ≥ k2 off the fitted surface's shape operator at (0, 0).
///
/// Sign: positive where the surface bends away from `normal` (convex seen from the side the normal
/// points to): on a cylinder of radius R with outward normals, k1 = 1/R along the circumference and
/// k2 = 0 along the axis; on a sphere k1 = k2 = 1/R. The direction's sign is fixed (its largest
/// component, by magnitude, is positive; the first such on ties) so results are reproducible.
/// Coordinates are scaled by `radius` (the neighbourhood radius) to keep the fit well conditioned.
/// @return false, leaving `out` untouched, with fewer than kMinQuadricNeighbours neighbours or when
/// they do not span the surface (e.g. all on a line).
bool quadric_curvature(const std::vector<std::array<float, 3>> &points, uint32_t centre, const std::array<float, 3> &normal,
                       const int *neighbours, size_t count, double radius, PrincipalCurvature &out);

} // namespace gaze::perception_detail
