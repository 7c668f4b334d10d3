#include "core/objects/mesh_geometry.h"

#include "core/common/error.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

namespace gaze {

namespace {

uint64_t edge_key(uint32_t a, uint32_t b) {
   return a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a;
}

/// One use of an undirected edge by a triangle: forward when it runs from the smaller index.
struct EdgeUse {
   uint64_t key;
   bool forward;
   uint32_t triangle;
   bool operator<(const EdgeUse &o) const { return key != o.key ? key < o.key : triangle < o.triangle; }
};

std::vector<EdgeUse> edge_uses(const TriangleMesh &mesh) {
   std::vector<EdgeUse> uses;
   uses.reserve(mesh.triangles.size());
   for (size_t t = 0; t < mesh.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) {
         const uint32_t a = mesh.triangles[3 * t + k], b = mesh.triangles[3 * t + (k + 1) % 3];
         uses.push_back({edge_key(a, b), a < b, static_cast<uint32_t>(t)});
      }
   std::sort(uses.begin(), uses.end());
   return uses;
}

Eigen::Matrix3d inertia_from_second_moment(const Eigen::Matrix3d &second_moment) {
   // Inertia from the second moment C = ∫ x xᵀ dm: I = tr(C) 1 − C.
   return second_moment.trace() * Eigen::Matrix3d::Identity() - second_moment;
}

struct UnionFind {
   std::vector<uint32_t> parent;
   explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
   uint32_t find(uint32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
   }
   void join(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

} // namespace

Aabb mesh_bounds(const TriangleMesh &mesh) {
   Aabb box;
   for (size_t i = 0; i < mesh.vertex_count(); ++i) box.extend(vertex(mesh, i));
   return box;
}

void check_mesh(const TriangleMesh &mesh, const std::string &what) {
   if (mesh.vertices.size() % 3 != 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": vertices hold " + std::to_string(mesh.vertices.size()) +
                                             " floats, not a multiple of 3 (x y z per vertex)");
   if (mesh.triangles.size() % 3 != 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": triangles hold " + std::to_string(mesh.triangles.size()) +
                                             " indices, not a multiple of 3");
   for (size_t i = 0; i < mesh.vertices.size(); ++i)
      if (!std::isfinite(mesh.vertices[i]))
         fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
   const size_t n = mesh.vertex_count();
   for (size_t i = 0; i < mesh.triangles.size(); ++i)
      if (mesh.triangles[i] >= n)
         fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": triangle " + std::to_string(i / 3) + " uses vertex " +
                                                std::to_string(mesh.triangles[i]) + ", outside [0, " + std::to_string(n) + ")");
}

bool is_degenerate_triangle(const TriangleMesh &mesh, size_t t) {
   const uint32_t a = mesh.triangles[3 * t], b = mesh.triangles[3 * t + 1], c = mesh.triangles[3 * t + 2];
   if (a == b || b == c || a == c) return true;
   const Eigen::Vector3d pa = vertex(mesh, a), pb = vertex(mesh, b), pc = vertex(mesh, c);
   const double longest = std::max({(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
   return !((pb - pa).cross(pc - pa).norm() > 1e-10 * longest);
}

size_t drop_degenerate_triangles(TriangleMesh &mesh) {
   size_t kept = 0;
   const size_t count = mesh.triangle_count();
   for (size_t t = 0; t < count; ++t) {
      if (is_degenerate_triangle(mesh, t)) continue;
      for (int k = 0; k < 3; ++k) mesh.triangles[3 * kept + k] = mesh.triangles[3 * t + k];
      ++kept;
   }
   mesh.triangles.resize(3 * kept);
   return count - kept;
}

EdgeReport edge_report(const TriangleMesh &mesh) {
   EdgeReport report;
   const std::vector<EdgeUse> uses = edge_uses(mesh);
   for (size_t i = 0; i < uses.size();) {
      size_t j = i, forward = 0;
      while (j < uses.size() && uses[j].key == uses[i].key) forward += uses[j++].forward ? 1 : 0;
      const size_t n = j - i;
      ++report.edges;
      if (n == 1) ++report.boundary_edges;
      else if (n > 2) ++report.non_manifold_edges;
      else if (forward != 1) ++report.misoriented_edges;
      i = j;
   }
   return report;
}

double signed_volume(const TriangleMesh &mesh) {
   if (mesh.triangles.empty()) return 0.0;
   const Eigen::Vector3d ref = mesh_bounds(mesh).centre();
   double six_v = 0.0;
   for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const Eigen::Vector3d a = vertex(mesh, mesh.triangles[3 * t]) - ref, b = vertex(mesh, mesh.triangles[3 * t + 1]) - ref,
                            c = vertex(mesh, mesh.triangles[3 * t + 2]) - ref;
      six_v += a.dot(b.cross(c));
   }
   return six_v / 6.0;
}

MassProperties mesh_mass_properties(const TriangleMesh &mesh, double density) {
   // Signed tetrahedra from a reference point (the bounds' centre, for precision): for the tetrahedron
   // (0, a, b, c) with d = a · (b × c) = 6 V, ∫ x dV = d/24 (a + b + c) and
   // ∫ x xᵀ dV = d/120 (a aᵀ + b bᵀ + c cᵀ + s sᵀ), s = a + b + c.
   const Eigen::Vector3d ref = mesh.triangles.empty() ? Eigen::Vector3d::Zero() : mesh_bounds(mesh).centre();
   double six_v = 0.0;
   Eigen::Vector3d first = Eigen::Vector3d::Zero();
   Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
   for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const Eigen::Vector3d a = vertex(mesh, mesh.triangles[3 * t]) - ref, b = vertex(mesh, mesh.triangles[3 * t + 1]) - ref,
                            c = vertex(mesh, mesh.triangles[3 * t + 2]) - ref;
      const double d = a.dot(b.cross(c));
      const Eigen::Vector3d s = a + b + c;
      six_v += d;
      first += d / 24.0 * s;
      second += d / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
   }
   const double volume = six_v / 6.0;
   if (!(volume > 0.0) || !std::isfinite(volume))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "mass properties: the mesh encloses no positive volume (" + std::to_string(volume) +
                                            " m³): it is open or wound inward");
   if (!(density > 0.0) || !std::isfinite(density))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "mass properties: density must be finite and > 0, got " + std::to_string(density));
   const Eigen::Vector3d offset = first / volume;  // centre of mass − ref
   const Eigen::Matrix3d central = second - volume * offset * offset.transpose();
   MassProperties mp;
   mp.volume = volume;
   mp.mass = density * volume;
   mp.centre_of_mass = ref + offset;
   Eigen::Matrix3d inertia = density * inertia_from_second_moment(central);
   mp.inertia = (inertia + inertia.transpose()) / 2;
   return mp;
}

MassProperties box_mass_properties(const Eigen::Vector3d &half_extents, const Eigen::Isometry3d &pose, double density) {
   MassProperties mp;
   const Eigen::Vector3d e = 2 * half_extents;
   mp.volume = e.x() * e.y() * e.z();
   mp.mass = density * mp.volume;
   mp.centre_of_mass = pose.translation();
   const Eigen::Vector3d diagonal(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(), e.x() * e.x() + e.y() * e.y());
   const Eigen::Matrix3d local = (mp.mass / 12.0) * diagonal.asDiagonal().toDenseMatrix();
   const Eigen::Matrix3d r = pose.linear();
   mp.inertia = r * local * r.transpose();
   return mp;
}

MassProperties combine(const MassProperties &a, const MassProperties &b) {
   MassProperties c;
   c.volume = a.volume + b.volume;
   c.mass = a.mass + b.mass;
   if (!(c.mass > 0.0)) return c;
   c.centre_of_mass = (a.mass * a.centre_of_mass + b.mass * b.centre_of_mass) / c.mass;
   const auto shifted = [&](const MassProperties &p) {
      const Eigen::Vector3d d = p.centre_of_mass - c.centre_of_mass;
      return Eigen::Matrix3d(p.inertia + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
   };
   c.inertia = shifted(a) + shifted(b);
   return c;
}

bool is_convex(const TriangleMesh &mesh, double tolerance) {
   if (mesh.triangles.empty() || !edge_report(mesh).closed()) return false;
   // One connected piece.
   UnionFind sets(mesh.vertex_count());
   for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      sets.join(mesh.triangles[3 * t], mesh.triangles[3 * t + 1]);
      sets.join(mesh.triangles[3 * t], mesh.triangles[3 * t + 2]);
   }
   const uint32_t root = sets.find(mesh.triangles[0]);
   for (uint32_t index : mesh.triangles)
      if (sets.find(index) != root) return false;
   // Every edge convex: the two triangles of an edge are found next to each other in the sorted uses.
   const std::vector<EdgeUse> uses = edge_uses(mesh);
   const auto far_vertex = [&](uint32_t t, uint64_t key) {
      for (int k = 0; k < 3; ++k) {
         const uint32_t v = mesh.triangles[3 * t + k];
         if (v != uint32_t(key >> 32) && v != uint32_t(key & 0xffffffffu)) return v;
      }
      return mesh.triangles[3 * t];
   };
   const auto unit_normal = [&](uint32_t t) {
      const Eigen::Vector3d a = vertex(mesh, mesh.triangles[3 * t]), b = vertex(mesh, mesh.triangles[3 * t + 1]),
                            c = vertex(mesh, mesh.triangles[3 * t + 2]);
      const Eigen::Vector3d n = (b - a).cross(c - a);
      const double length = n.norm();
      return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
   };
   for (size_t i = 0; i + 1 < uses.size(); i += 2) {
      const EdgeUse &u = uses[i], &w = uses[i + 1];
      const Eigen::Vector3d a = vertex(mesh, uint32_t(u.key >> 32));
      if (unit_normal(u.triangle).dot(vertex(mesh, far_vertex(w.triangle, w.key)) - a) > tolerance) return false;
      if (unit_normal(w.triangle).dot(vertex(mesh, far_vertex(u.triangle, u.key)) - a) > tolerance) return false;
   }
   return true;
}

void transform_mesh(TriangleMesh &mesh, const Eigen::Isometry3d &pose) {
   for (size_t i = 0; i < mesh.vertex_count(); ++i) {
      const Eigen::Vector3d p = pose * vertex(mesh, i);
      for (int k = 0; k < 3; ++k) mesh.vertices[3 * i + k] = static_cast<float>(p[k]);
   }
}

void append_mesh(TriangleMesh &into, const TriangleMesh &part) {
   const uint32_t base = static_cast<uint32_t>(into.vertex_count());
   into.vertices.insert(into.vertices.end(), part.vertices.begin(), part.vertices.end());
   into.triangles.reserve(into.triangles.size() + part.triangles.size());
   for (uint32_t index : part.triangles) into.triangles.push_back(base + index);
}

void flip_winding(TriangleMesh &mesh) {
   for (size_t t = 0; t < mesh.triangle_count(); ++t) std::swap(mesh.triangles[3 * t + 1], mesh.triangles[3 * t + 2]);
}

} // namespace gaze
