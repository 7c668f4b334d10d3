#pragma once
/// @file shapes.h
/// @brief Simple closed meshes: an axis-aligned box and a latitude–longitude sphere.

#include "core/objects/triangle_mesh.h"

#include <array>
#include <cstdint>

namespace gaze::camera_sim {

/// @brief The box [lo, hi] as 8 vertices and 12 triangles, wound counter-clockwise seen from outside.
TriangleMesh box_mesh(const std::array<double, 3> &lo, const std::array<double, 3> &hi);

/// @brief A sphere of `radius` about the origin: `slices` ≥ 3 around z, `stacks` ≥ 2 from pole to
/// pole; 2·slices·(stacks − 1) triangles, vertices on the sphere, outward winding.
TriangleMesh uv_sphere_mesh(double radius, uint32_t slices, uint32_t stacks);

} // namespace gaze::camera_sim
