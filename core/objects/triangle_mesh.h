#pragma once
/// @file triangle_mesh.h
/// @brief An indexed triangle mesh: what objects are made of for rendering, ground truth and physics.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gaze {

/// @brief Triangles over shared vertices, metres, in the frame of whatever the mesh describes.
/// Triangles wind counter-clockwise seen from outside (their normal, by the right-hand rule, points out).
struct TriangleMesh {
   std::vector<float> vertices;      ///< x y z per vertex
   std::vector<uint32_t> triangles;  ///< three vertex indices per triangle
   size_t vertex_count() const noexcept { return vertices.size() / 3; }
   size_t triangle_count() const noexcept { return triangles.size() / 3; }
};

} // namespace gaze
