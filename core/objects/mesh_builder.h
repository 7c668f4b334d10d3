#pragma once
/// @file mesh_builder.h
/// @brief Closed, outward-wound triangle meshes of simple solids, from which the procedural objects
/// are assembled: solids of revolution, boxes and hexahedra, prisms, lofts through rings, tubes.
///
/// Every builder returns one closed component (each edge used twice, in opposite directions) with a
/// positive signed volume, and throws GAZE_ERROR_INVALID_ARGUMENT naming the builder when its input
/// cannot give one (too few points, a radius < 0, zero volume).

#include "core/objects/triangle_mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace gaze {

/// @brief `count` points of the superellipse |x/a|ⁿ + |y/b|ⁿ = 1 (n = `exponent`; 2 is an
/// ellipse, larger is boxier), counter-clockwise from (a, 0), at equal parameter steps.
std::vector<Eigen::Vector2d> superellipse_points(double a, double b, double exponent, int count);

/// @brief The solid swept by a profile turned about the z axis. `profile` holds (r, z) points; the
/// first and last have r = 0 (the poles), the others r > 0. `segments` ≥ 3 around.
TriangleMesh lathe_mesh(const std::vector<Eigen::Vector2d> &profile, int segments);

/// @brief A cylinder about the z axis from z0 to z1 (a lathe of a rectangle).
TriangleMesh cylinder_mesh(double radius, double z0, double z1, int segments);

/// @brief A box centred on the origin, axis-aligned.
TriangleMesh box_mesh(const Eigen::Vector3d &half_extents);

/// @brief A hexahedron with a box's topology: corner i sits where a box has its corner with
/// x = bit 0, y = bit 1, z = bit 2 of i set (0 low, 1 high). Quads are split along one diagonal.
TriangleMesh hexahedron_mesh(const std::array<Eigen::Vector3d, 8> &corners);

/// @brief A simple polygon `loop` in the xy plane of `frame`, extruded along the frame's z from 0 to
/// `depth` (> 0). `cap` triangulates the polygon (indices into `loop`, either winding).
TriangleMesh prism_mesh(const std::vector<Eigen::Vector2d> &loop, const std::vector<std::array<uint32_t, 3>> &cap,
                        const Eigen::Isometry3d &frame, double depth);

/// @brief prism_mesh() of a convex polygon, capped by a fan from its first point.
TriangleMesh convex_prism_mesh(const std::vector<Eigen::Vector2d> &loop, const Eigen::Isometry3d &frame, double depth);

/// @brief prism_mesh() of the band between two polylines with the same number of points, paired in
/// order (a wall's outer and inner side): the loop runs along `outer` and back along `inner`.
TriangleMesh strip_prism_mesh(const std::vector<Eigen::Vector2d> &outer, const std::vector<Eigen::Vector2d> &inner,
                              const Eigen::Isometry3d &frame, double depth);

/// @brief The surface through `rings` (≥ 2, each with the same number ≥ 3 of points, each convex
/// or star-shaped about its centroid), with both end rings capped by fans from their centroids.
TriangleMesh loft_mesh(const std::vector<std::vector<Eigen::Vector3d>> &rings);

/// @brief A tube along `path` (≥ 2 points in a plane with normal `plane_normal`) whose section is an
/// ellipse with half-axes `half_in_plane` (in the path's plane, across the path) and `half_normal`
/// (along the plane normal), `segments` points around; both ends capped.
TriangleMesh tube_mesh(const std::vector<Eigen::Vector3d> &path, const Eigen::Vector3d &plane_normal, double half_in_plane,
                       double half_normal, int segments);

} // namespace gaze
