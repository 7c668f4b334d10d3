#include "core/objects/object_from_mesh.h"

#include "core/common/error.h"
#include "core/objects/mesh_geometry.h"
#include "core/objects/voxel_boxes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace gaze {

namespace {

constexpr int kFinestCells = 32;  // along the longest side

/// Removes vertices no triangle uses (they would move the footprint), renumbering the triangles.
void drop_unused_vertices(TriangleMesh &mesh) {
   std::vector<uint32_t> remap(mesh.vertex_count(), UINT32_MAX);
   std::vector<float> kept;
   for (uint32_t &index : mesh.triangles) {
      if (remap[index] == UINT32_MAX) {
         remap[index] = static_cast<uint32_t>(kept.size() / 3);
         for (int k = 0; k < 3; ++k) kept.push_back(mesh.vertices[3 * index + k]);
      }
      index = remap[index];
   }
   mesh.vertices = std::move(kept);
}

/// Separating-axis test of a triangle (corners relative to the box centre) against the box of
/// half extents `h`: the box's 3 axes, the triangle's normal, the 9 edge cross products. Touching
/// counts as overlap; callers shrink `h` to make it not count.
bool triangle_overlaps_box(const Eigen::Vector3d &v0, const Eigen::Vector3d &v1, const Eigen::Vector3d &v2,
                           const Eigen::Vector3d &h) {
   for (int k = 0; k < 3; ++k)
      if (std::min({v0[k], v1[k], v2[k]}) > h[k] || std::max({v0[k], v1[k], v2[k]}) < -h[k]) return false;
   const Eigen::Vector3d n = (v1 - v0).cross(v2 - v0);
   if (std::abs(n.dot(v0)) > h.dot(n.cwiseAbs())) return false;
   const Eigen::Vector3d edges[3] = {v1 - v0, v2 - v1, v0 - v2};
   for (int i = 0; i < 3; ++i)
      for (const Eigen::Vector3d &f : edges) {
         const Eigen::Vector3d a = Eigen::Vector3d::Unit(i).cross(f);
         const double p0 = a.dot(v0), p1 = a.dot(v1), p2 = a.dot(v2), r = h.dot(a.cwiseAbs());
         if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
      }
   return true;
}

/// A voxel grid over the mesh's bounds; a voxel is solid when the surface passes through its
/// interior or its centre lies inside the mesh.
class Voxeliser {
public:
   Voxeliser(const TriangleMesh &mesh, const Aabb &bounds, int longest_cells) : mesh_(mesh) {
      grid_.origin = bounds.min;
      const Eigen::Vector3d extent = bounds.size();
      const double h = extent.maxCoeff() / longest_cells;
      for (int k = 0; k < 3; ++k) {
         grid_.counts[k] = std::max(1, static_cast<int>(std::lround(extent[k] / h)));
         grid_.cell[k] = extent[k] / grid_.counts[k];
      }
      grid_.solid.assign(static_cast<size_t>(grid_.counts[0]) * grid_.counts[1] * grid_.counts[2], 0);
      mark_surface();
      mark_inside();
   }

   const VoxelGrid &grid() const { return grid_; }

private:
   int cell_of(double v, int k) const {
      return std::clamp(static_cast<int>(std::floor((v - grid_.origin[k]) / grid_.cell[k])), 0, grid_.counts[k] - 1);
   }

   void mark_surface() {
      // Shrunk by a hair so a face lying on a voxel's side (a box on grid lines) does not claim it.
      const Eigen::Vector3d half = grid_.cell / 2 * (1 - 1e-9);
      for (size_t t = 0; t < mesh_.triangle_count(); ++t) {
         const Eigen::Vector3d a = vertex(mesh_, mesh_.triangles[3 * t]), b = vertex(mesh_, mesh_.triangles[3 * t + 1]),
                               c = vertex(mesh_, mesh_.triangles[3 * t + 2]);
         const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
         for (int k = cell_of(lo.z(), 2); k <= cell_of(hi.z(), 2); ++k)
            for (int j = cell_of(lo.y(), 1); j <= cell_of(hi.y(), 1); ++j)
               for (int i = cell_of(lo.x(), 0); i <= cell_of(hi.x(), 0); ++i) {
                  const Eigen::Vector3d centre = grid_.origin + Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(grid_.cell);
                  if (triangle_overlaps_box(a - centre, b - centre, c - centre, half)) grid_.solid[grid_.index(i, j, k)] = 1;
               }
      }
   }

   /// Voxel centres inside the mesh: along the vertical line through each column's centre, inside
   /// where the winding number of the crossings below is positive. A column whose crossings do not
   /// balance (an open mesh) has no inside.
   void mark_inside() {
      std::vector<std::vector<uint32_t>> bins(static_cast<size_t>(grid_.counts[0]) * grid_.counts[1]);
      for (size_t t = 0; t < mesh_.triangle_count(); ++t) {
         Aabb box;
         for (int c = 0; c < 3; ++c) box.extend(vertex(mesh_, mesh_.triangles[3 * t + c]));
         for (int j = cell_of(box.min.y(), 1); j <= cell_of(box.max.y(), 1); ++j)
            for (int i = cell_of(box.min.x(), 0); i <= cell_of(box.max.x(), 0); ++i)
               bins[static_cast<size_t>(i) + static_cast<size_t>(grid_.counts[0]) * j].push_back(static_cast<uint32_t>(t));
      }
      // Off the centre by independent irrational fractions of a cell (√2, √3 thousandths): no line
      // with rational coefficients, such as the diagonal of a face on round coordinates, runs exactly
      // through it, so no crossing is counted twice or missed on a shared edge.
      const double jitter_x = 1e-3 * M_SQRT2, jitter_y = 1e-3 * std::sqrt(3.0);
      const auto orient = [](double px, double py, double qx, double qy, double rx, double ry) {
         return (qx - px) * (ry - py) - (qy - py) * (rx - px);
      };
      std::vector<std::pair<double, int>> hits;
      for (int j = 0; j < grid_.counts[1]; ++j)
         for (int i = 0; i < grid_.counts[0]; ++i) {
            const double x = grid_.origin.x() + (i + 0.5 + jitter_x) * grid_.cell.x(), y = grid_.origin.y() + (j + 0.5 + jitter_y) * grid_.cell.y();
            hits.clear();
            for (uint32_t t : bins[static_cast<size_t>(i) + static_cast<size_t>(grid_.counts[0]) * j]) {
               const Eigen::Vector3d a = vertex(mesh_, mesh_.triangles[3 * t]), b = vertex(mesh_, mesh_.triangles[3 * t + 1]),
                                     c = vertex(mesh_, mesh_.triangles[3 * t + 2]);
               const double d = orient(a.x(), a.y(), b.x(), b.y(), c.x(), c.y());
               if (d == 0.0) continue;  // seen edge-on from above
               const double wa = orient(b.x(), b.y(), c.x(), c.y(), x, y), wb = orient(c.x(), c.y(), a.x(), a.y(), x, y),
                            wc = orient(a.x(), a.y(), b.x(), b.y(), x, y);
               const bool inside = d > 0 ? (wa >= 0 && wb >= 0 && wc >= 0) : (wa <= 0 && wb <= 0 && wc <= 0);
               // Facing up (d > 0) the line leaves the solid going up; facing down it enters.
               if (inside) hits.emplace_back((wa * a.z() + wb * b.z() + wc * c.z()) / d, d > 0 ? -1 : 1);
            }
            std::sort(hits.begin(), hits.end());
            int total = 0;
            for (const auto &hit : hits) total += hit.second;
            if (total != 0) continue;
            int winding = 0;
            size_t next = 0;
            for (int k = 0; k < grid_.counts[2]; ++k) {
               const double z = grid_.origin.z() + (k + 0.5) * grid_.cell.z();
               while (next < hits.size() && hits[next].first <= z) winding += hits[next++].second;
               if (winding > 0) grid_.solid[grid_.index(i, j, k)] = 1;
            }
         }
   }

   const TriangleMesh &mesh_;
   VoxelGrid grid_;
};

std::vector<ConvexPiece> voxel_pieces(const TriangleMesh &mesh, const Aabb &bounds, size_t max_boxes) {
   for (int cells = kFinestCells; cells >= 1; cells = std::min(cells - 1, static_cast<int>(cells * 0.85))) {
      std::vector<ConvexPiece> pieces = voxel_box_pieces(Voxeliser(mesh, bounds, cells).grid());
      if (pieces.empty()) return {};
      if (pieces.size() > max_boxes && cells > 1) continue;
      return pieces;
   }
   return {};
}

} // namespace

ObjectModel object_from_mesh(TriangleMesh mesh, std::string id, double mass, size_t max_boxes) {
   if (id.empty()) fail(GAZE_ERROR_INVALID_ARGUMENT, "object_from_mesh: the id is empty");
   const std::string what = "object_from_mesh('" + id + "')";
   if (!(mass > 0.0) || !std::isfinite(mass))
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": mass must be finite and > 0, got " + std::to_string(mass));
   if (max_boxes == 0) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": max_boxes must be >= 1");
   check_mesh(mesh, what);
   drop_degenerate_triangles(mesh);
   if (mesh.triangles.empty()) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": the mesh has no non-degenerate triangle");
   drop_unused_vertices(mesh);
   const bool closed = edge_report(mesh).closed();
   if (closed && signed_volume(mesh) < 0) flip_winding(mesh);
   Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
   shift.translation() = table_offset(mesh);
   transform_mesh(mesh, shift);

   ObjectModel model;
   model.id = std::move(id);
   model.mass = mass;
   const Aabb bounds = mesh_bounds(mesh);
   if (!(bounds.size().minCoeff() > 0.0)) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": the mesh is flat: it encloses no volume");
   if (is_convex(mesh, 1e-6 * bounds.size().maxCoeff())) model.pieces.push_back(mesh_piece("hull", mesh.vertices));
   else model.pieces = voxel_pieces(mesh, bounds, max_boxes);
   if (model.pieces.empty()) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": the mesh encloses no volume (no voxel lies inside it)");

   MassProperties unit;  // density 1
   if (closed) {
      unit = mesh_mass_properties(mesh, 1.0);
   } else {
      for (const ConvexPiece &p : model.pieces) unit = combine(unit, box_mass_properties(p.size, p.pose, 1.0));
   }
   model.density = mass / unit.volume;
   model.centre_of_mass = unit.centre_of_mass;
   model.inertia = unit.inertia * model.density;
   model.mesh = std::move(mesh);
   return model;
}

} // namespace gaze
