#pragma once
/// @file mesh_geometry.h
/// @brief Measures and checks of a TriangleMesh: bounds, validity, degenerate triangles, edge
/// topology (closed, consistently wound), volume and mass properties, convexity; and the small edits
/// the object code needs (transform, append, flip).
///
/// Closed means: every undirected edge is used by exactly two triangles, once in each direction. A
/// mesh made of several closed parts (a handle touching a wall) is closed in this sense. Mass
/// properties integrate over the closed surface by the divergence theorem (signed tetrahedra), so
/// where closed parts overlap the overlap counts twice.

#include "core/objects/triangle_mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <limits>
#include <string>

namespace gaze {

/// @brief An axis-aligned box; empty (min > max) until a point is added.
struct Aabb {
   Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
   Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

   /// @brief True when no point was added.
   bool empty() const noexcept { return !(min.x() <= max.x()); }
   /// @brief max − min (zero for an empty box).
   Eigen::Vector3d size() const { return empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(max - min); }
   /// @brief (min + max) / 2.
   Eigen::Vector3d centre() const { return (min + max) / 2; }
   /// @brief Grows the box to hold `p`.
   void extend(const Eigen::Vector3d &p) {
      min = min.cwiseMin(p);
      max = max.cwiseMax(p);
   }
   /// @brief Grows the box to hold `other`.
   void extend(const Aabb &other) {
      if (!other.empty()) {
         extend(other.min);
         extend(other.max);
      }
   }
   /// @brief True when `other` lies inside this box grown by `margin` on every side.
   bool contains(const Aabb &other, double margin) const {
      return ((other.min.array() >= min.array() - margin) && (other.max.array() <= max.array() + margin)).all();
   }
};

/// @brief Vertex `i` of `mesh` in double precision. Unchecked.
inline Eigen::Vector3d vertex(const TriangleMesh &mesh, size_t i) {
   return {mesh.vertices[3 * i], mesh.vertices[3 * i + 1], mesh.vertices[3 * i + 2]};
}

/// @brief The bounds of all vertices (referenced or not).
Aabb mesh_bounds(const TriangleMesh &mesh);

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `what` unless the arrays hold whole triples,
/// every coordinate is finite and every index is below vertex_count().
void check_mesh(const TriangleMesh &mesh, const std::string &what);

/// @brief True when triangle `t` repeats a vertex index or has (numerically) zero area: twice its area
/// is at most 1e-10 × its longest edge squared. Unchecked.
bool is_degenerate_triangle(const TriangleMesh &mesh, size_t t);

/// @brief Removes degenerate triangles (is_degenerate_triangle()) and returns how many were removed.
/// Vertices are kept. Unchecked.
size_t drop_degenerate_triangles(TriangleMesh &mesh);

/// @brief How the triangles share their edges.
struct EdgeReport {
   size_t edges = 0;               ///< undirected edges
   size_t boundary_edges = 0;      ///< used by one triangle (a hole)
   size_t non_manifold_edges = 0;  ///< used by three or more triangles
   size_t misoriented_edges = 0;   ///< used by two triangles in the same direction (inconsistent winding)
   /// @brief Every edge used by exactly two triangles, in opposite directions.
   bool closed() const noexcept { return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0; }
};

/// @brief Counts edges by use (see EdgeReport). Unchecked.
EdgeReport edge_report(const TriangleMesh &mesh);

/// @brief The volume enclosed by a closed mesh, positive when the triangles wind outward. Unchecked.
double signed_volume(const TriangleMesh &mesh);

/// @brief Volume, mass, centre of mass and inertia of a solid.
struct MassProperties {
   double volume = 0.0;                                     ///< m³
   double mass = 0.0;                                       ///< kg
   Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  ///< in the mesh's frame
   Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       ///< kg·m² about the centre of mass, mesh axes
};

/// @brief Mass properties of the solid bounded by a closed, outward-wound mesh of uniform `density`
/// (kg/m³). Throws GAZE_ERROR_INVALID_ARGUMENT when the enclosed volume is not positive.
MassProperties mesh_mass_properties(const TriangleMesh &mesh, double density);

/// @brief Mass properties of a solid box of `half_extents` at `pose`, of `density`.
MassProperties box_mass_properties(const Eigen::Vector3d &half_extents, const Eigen::Isometry3d &pose, double density);

/// @brief The mass properties of two bodies taken together (masses add; inertias shift to the joint
/// centre of mass). Volumes add.
MassProperties combine(const MassProperties &a, const MassProperties &b);

/// @brief True when the mesh is closed, connected and convex at every edge: the far vertex of each
/// edge's second triangle lies on or behind the first triangle's plane, within `tolerance` metres.
/// Unchecked.
bool is_convex(const TriangleMesh &mesh, double tolerance = 1e-7);

/// @brief Moves every vertex by `pose`.
void transform_mesh(TriangleMesh &mesh, const Eigen::Isometry3d &pose);

/// @brief Appends `part`'s vertices and triangles (indices shifted) to `into`.
void append_mesh(TriangleMesh &into, const TriangleMesh &part);

/// @brief Reverses the winding of every triangle.
void flip_winding(TriangleMesh &mesh);

} // namespace gaze
