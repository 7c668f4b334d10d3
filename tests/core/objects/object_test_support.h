#pragma once
/// @file object_test_support.h
/// @brief Mesh checks written independently of core/objects (edge use, volume, components, areas),
/// for the objects tests.

#include "core/objects/triangle_mesh.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace gaze::test {

inline Eigen::Vector3d corner(const TriangleMesh &m, uint32_t i) {
   return {m.vertices[3 * i], m.vertices[3 * i + 1], m.vertices[3 * i + 2]};
}

/// @brief Counts of directed edges without their reverse and of directed edges used more than once:
/// both are 0 exactly when every edge is shared by two triangles wound in opposite directions.
struct EdgeCheck {
   size_t unmatched = 0;  ///< directed edge (a, b) with no (b, a): a hole or a flipped neighbour
   size_t repeated = 0;   ///< directed edge used by two or more triangles
};

inline EdgeCheck check_edges(const TriangleMesh &m) {
   std::map<std::pair<uint32_t, uint32_t>, int> directed;
   for (size_t t = 0; t < m.triangles.size() / 3; ++t)
      for (int k = 0; k < 3; ++k) ++directed[{m.triangles[3 * t + k], m.triangles[3 * t + (k + 1) % 3]}];
   EdgeCheck c;
   for (const auto &[edge, n] : directed) {
      if (n > 1) ++c.repeated;
      const auto reverse = directed.find({edge.second, edge.first});
      if (reverse == directed.end() || reverse->second != n) ++c.unmatched;
   }
   return c;
}

/// @brief Signed volume of the triangles listed in `triangles` (all when empty), by tetrahedra from the origin.
inline double volume_of(const TriangleMesh &m, const std::vector<size_t> &triangles = {}) {
   double six = 0;
   const auto add = [&](size_t t) {
      six += corner(m, m.triangles[3 * t]).dot(corner(m, m.triangles[3 * t + 1]).cross(corner(m, m.triangles[3 * t + 2])));
   };
   if (triangles.empty())
      for (size_t t = 0; t < m.triangles.size() / 3; ++t) add(t);
   for (size_t t : triangles) add(t);
   return six / 6;
}

/// @brief Triangles grouped by connected component (triangles sharing a vertex are connected).
inline std::vector<std::vector<size_t>> components(const TriangleMesh &m) {
   std::vector<uint32_t> parent(m.vertices.size() / 3);
   std::iota(parent.begin(), parent.end(), 0u);
   const auto find = [&](uint32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
   };
   for (size_t t = 0; t < m.triangles.size() / 3; ++t) {
      parent[find(m.triangles[3 * t])] = find(m.triangles[3 * t + 1]);
      parent[find(m.triangles[3 * t + 1])] = find(m.triangles[3 * t + 2]);
   }
   std::map<uint32_t, std::vector<size_t>> groups;
   for (size_t t = 0; t < m.triangles.size() / 3; ++t) groups[find(m.triangles[3 * t])].push_back(t);
   std::vector<std::vector<size_t>> out;
   for (auto &[root, list] : groups) out.push_back(std::move(list));
   return out;
}

/// @brief The smallest triangle area, and whether any triangle repeats an index.
inline std::pair<double, bool> smallest_area(const TriangleMesh &m) {
   double smallest = INFINITY;
   bool repeats = false;
   for (size_t t = 0; t < m.triangles.size() / 3; ++t) {
      const uint32_t a = m.triangles[3 * t], b = m.triangles[3 * t + 1], c = m.triangles[3 * t + 2];
      repeats |= a == b || b == c || a == c;
      smallest = std::min(smallest, 0.5 * (corner(m, b) - corner(m, a)).cross(corner(m, c) - corner(m, a)).norm());
   }
   return {smallest, repeats};
}

/// @brief Min and max corner of all vertices.
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds_of(const TriangleMesh &m) {
   Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
   for (size_t i = 0; i < m.vertices.size() / 3; ++i) {
      lo = lo.cwiseMin(corner(m, static_cast<uint32_t>(i)));
      hi = hi.cwiseMax(corner(m, static_cast<uint32_t>(i)));
   }
   return {lo, hi};
}

} // namespace gaze::test
