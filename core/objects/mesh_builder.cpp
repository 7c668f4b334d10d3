#include "core/objects/mesh_builder.h"

#include "core/common/error.h"
#include "core/objects/mesh_geometry.h"

#include <cmath>
#include <string>

namespace gaze {

namespace {

[[noreturn]] void refuse(const char *builder, const std::string &why) {
   fail(GAZE_ERROR_INVALID_ARGUMENT, std::string(builder) + ": " + why);
}

uint32_t add_vertex(TriangleMesh &mesh, const Eigen::Vector3d &p) {
   const uint32_t index = static_cast<uint32_t>(mesh.vertex_count());
   for (int k = 0; k < 3; ++k) mesh.vertices.push_back(static_cast<float>(p[k]));
   return index;
}

void add_triangle(TriangleMesh &mesh, uint32_t a, uint32_t b, uint32_t c) {
   mesh.triangles.push_back(a);
   mesh.triangles.push_back(b);
   mesh.triangles.push_back(c);
}

/// The builders wind every triangle consistently; this turns the whole component outward.
TriangleMesh outward(TriangleMesh mesh, const char *builder) {
   const double volume = signed_volume(mesh);
   if (!(std::abs(volume) > 0.0) || !std::isfinite(volume)) refuse(builder, "the solid has no volume");
   if (volume < 0) flip_winding(mesh);
   return mesh;
}

double cross2(const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return a.x() * b.y() - a.y() * b.x(); }

} // namespace

std::vector<Eigen::Vector2d> superellipse_points(double a, double b, double exponent, int count) {
   if (!(a > 0) || !(b > 0) || !(exponent > 0) || count < 3)
      refuse("superellipse_points", "needs a, b, exponent > 0 and count >= 3");
   std::vector<Eigen::Vector2d> points;
   points.reserve(static_cast<size_t>(count));
   const double power = 2.0 / exponent;
   for (int k = 0; k < count; ++k) {
      const double t = 2 * M_PI * k / count, c = std::cos(t), s = std::sin(t);
      points.emplace_back(a * std::copysign(std::pow(std::abs(c), power), c), b * std::copysign(std::pow(std::abs(s), power), s));
   }
   return points;
}

TriangleMesh lathe_mesh(const std::vector<Eigen::Vector2d> &profile, int segments) {
   if (profile.size() < 3 || segments < 3) refuse("lathe_mesh", "needs >= 3 profile points and >= 3 segments");
   if (profile.front().x() != 0.0 || profile.back().x() != 0.0)
      refuse("lathe_mesh", "the profile must start and end on the axis (r = 0)");
   for (size_t i = 0; i < profile.size(); ++i) {
      if (!profile[i].allFinite()) refuse("lathe_mesh", "profile point " + std::to_string(i) + " is not finite");
      if (i > 0 && i + 1 < profile.size() && !(profile[i].x() > 0.0))
         refuse("lathe_mesh", "profile point " + std::to_string(i) + " must have r > 0");
   }
   TriangleMesh mesh;
   const size_t n = profile.size();
   const uint32_t s = static_cast<uint32_t>(segments);
   std::vector<uint32_t> first(n);  // first vertex of each profile point's ring (a pole has one)
   for (size_t i = 0; i < n; ++i) {
      const double r = profile[i].x(), z = profile[i].y();
      if (i == 0 || i + 1 == n) {
         first[i] = add_vertex(mesh, {0, 0, z});
         continue;
      }
      first[i] = static_cast<uint32_t>(mesh.vertex_count());
      for (uint32_t j = 0; j < s; ++j) {
         const double phi = 2 * M_PI * j / segments;
         add_vertex(mesh, {r * std::cos(phi), r * std::sin(phi), z});
      }
   }
   const auto at = [&](size_t i, uint32_t j) { return (i == 0 || i + 1 == n) ? first[i] : first[i] + j % s; };
   for (size_t i = 0; i + 1 < n; ++i)
      for (uint32_t j = 0; j < s; ++j) {
         const uint32_t a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
         if (i == 0) add_triangle(mesh, a, c, d);             // a == b: the fan of the first pole
         else if (i + 2 == n) add_triangle(mesh, a, b, c);    // c == d: the fan of the last pole
         else {
            add_triangle(mesh, a, b, c);
            add_triangle(mesh, a, c, d);
         }
      }
   return outward(std::move(mesh), "lathe_mesh");
}

TriangleMesh cylinder_mesh(double radius, double z0, double z1, int segments) {
   if (!(radius > 0) || !(z1 > z0)) refuse("cylinder_mesh", "needs radius > 0 and z1 > z0");
   return lathe_mesh({{0, z0}, {radius, z0}, {radius, z1}, {0, z1}}, segments);
}

TriangleMesh box_mesh(const Eigen::Vector3d &half_extents) {
   if (!(half_extents.array() > 0).all()) refuse("box_mesh", "half extents must be > 0");
   std::array<Eigen::Vector3d, 8> corners;
   for (int i = 0; i < 8; ++i)
      corners[i] = Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1).cwiseProduct(half_extents);
   return hexahedron_mesh(corners);
}

TriangleMesh hexahedron_mesh(const std::array<Eigen::Vector3d, 8> &corners) {
   // Faces of the reference box, each wound outward: −x, +x, −y, +y, −z, +z.
   static const uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
   TriangleMesh mesh;
   for (const Eigen::Vector3d &c : corners) {
      if (!c.allFinite()) refuse("hexahedron_mesh", "a corner is not finite");
      add_vertex(mesh, c);
   }
   for (const auto &f : faces) {
      add_triangle(mesh, f[0], f[1], f[2]);
      add_triangle(mesh, f[0], f[2], f[3]);
   }
   return outward(std::move(mesh), "hexahedron_mesh");
}

TriangleMesh prism_mesh(const std::vector<Eigen::Vector2d> &loop, const std::vector<std::array<uint32_t, 3>> &cap,
                        const Eigen::Isometry3d &frame, double depth) {
   const size_t n = loop.size();
   if (n < 3 || cap.size() != n - 2 || !(depth > 0)) refuse("prism_mesh", "needs >= 3 points, n - 2 cap triangles and depth > 0");
   double area2 = 0;
   for (size_t i = 0; i < n; ++i) area2 += cross2(loop[i], loop[(i + 1) % n]);
   TriangleMesh mesh;
   for (size_t i = 0; i < n; ++i) add_vertex(mesh, frame * Eigen::Vector3d(loop[i].x(), loop[i].y(), 0));
   for (size_t i = 0; i < n; ++i) add_vertex(mesh, frame * Eigen::Vector3d(loop[i].x(), loop[i].y(), depth));
   const uint32_t top = static_cast<uint32_t>(n);
   for (const auto &t : cap) {
      if (t[0] >= n || t[1] >= n || t[2] >= n) refuse("prism_mesh", "a cap index is outside the loop");
      // The bottom cap runs against the loop's direction, the top cap with it (see the sides below).
      const bool with_loop = (cross2(loop[t[1]] - loop[t[0]], loop[t[2]] - loop[t[0]]) > 0) == (area2 > 0);
      const uint32_t a = t[0], b = with_loop ? t[1] : t[2], c = with_loop ? t[2] : t[1];
      add_triangle(mesh, a, c, b);
      add_triangle(mesh, top + a, top + b, top + c);
   }
   for (uint32_t i = 0; i < n; ++i) {
      const uint32_t j = static_cast<uint32_t>((i + 1) % n);
      add_triangle(mesh, i, j, top + j);
      add_triangle(mesh, i, top + j, top + i);
   }
   return outward(std::move(mesh), "prism_mesh");
}

TriangleMesh convex_prism_mesh(const std::vector<Eigen::Vector2d> &loop, const Eigen::Isometry3d &frame, double depth) {
   std::vector<std::array<uint32_t, 3>> cap;
   for (uint32_t i = 1; i + 1 < loop.size(); ++i) cap.push_back({0, i, i + 1});
   return prism_mesh(loop, cap, frame, depth);
}

TriangleMesh strip_prism_mesh(const std::vector<Eigen::Vector2d> &outer, const std::vector<Eigen::Vector2d> &inner,
                              const Eigen::Isometry3d &frame, double depth) {
   if (outer.size() != inner.size() || outer.size() < 2) refuse("strip_prism_mesh", "needs two polylines of the same length >= 2");
   const uint32_t m = static_cast<uint32_t>(outer.size());
   std::vector<Eigen::Vector2d> loop(outer);
   loop.insert(loop.end(), inner.rbegin(), inner.rend());
   const auto in = [&](uint32_t i) { return 2 * m - 1 - i; };  // loop index of inner[i]
   std::vector<std::array<uint32_t, 3>> cap;
   for (uint32_t i = 0; i + 1 < m; ++i) {
      cap.push_back({i, i + 1, in(i + 1)});
      cap.push_back({i, in(i + 1), in(i)});
   }
   return prism_mesh(loop, cap, frame, depth);
}

TriangleMesh loft_mesh(const std::vector<std::vector<Eigen::Vector3d>> &rings) {
   if (rings.size() < 2 || rings.front().size() < 3) refuse("loft_mesh", "needs >= 2 rings of >= 3 points");
   const uint32_t k = static_cast<uint32_t>(rings.front().size());
   TriangleMesh mesh;
   for (const auto &ring : rings) {
      if (ring.size() != k) refuse("loft_mesh", "rings differ in their number of points");
      for (const Eigen::Vector3d &p : ring) {
         if (!p.allFinite()) refuse("loft_mesh", "a ring point is not finite");
         add_vertex(mesh, p);
      }
   }
   const auto centroid = [&](const std::vector<Eigen::Vector3d> &ring) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d &p : ring) c += p;
      return Eigen::Vector3d(c / ring.size());
   };
   const uint32_t c0 = add_vertex(mesh, centroid(rings.front())), c1 = add_vertex(mesh, centroid(rings.back()));
   const uint32_t last = static_cast<uint32_t>(rings.size() - 1);
   for (uint32_t r = 0; r < last; ++r)
      for (uint32_t i = 0; i < k; ++i) {
         const uint32_t j = (i + 1) % k;
         const uint32_t a = r * k + i, b = r * k + j, c = (r + 1) * k + j, d = (r + 1) * k + i;
         add_triangle(mesh, a, b, c);
         add_triangle(mesh, a, c, d);
      }
   for (uint32_t i = 0; i < k; ++i) {
      const uint32_t j = (i + 1) % k;
      add_triangle(mesh, c0, j, i);
      add_triangle(mesh, c1, last * k + i, last * k + j);
   }
   return outward(std::move(mesh), "loft_mesh");
}

TriangleMesh tube_mesh(const std::vector<Eigen::Vector3d> &path, const Eigen::Vector3d &plane_normal, double half_in_plane,
                       double half_normal, int segments) {
   if (path.size() < 2 || segments < 3 || !(half_in_plane > 0) || !(half_normal > 0) || !(plane_normal.norm() > 0))
      refuse("tube_mesh", "needs >= 2 path points, >= 3 segments, half axes > 0 and a plane normal");
   const Eigen::Vector3d e3 = plane_normal.normalized();
   std::vector<std::vector<Eigen::Vector3d>> rings;
   for (size_t i = 0; i < path.size(); ++i) {
      const Eigen::Vector3d &before = path[i == 0 ? 0 : i - 1], &after = path[i + 1 == path.size() ? i : i + 1];
      const Eigen::Vector3d tangent = (after - before).normalized();
      const Eigen::Vector3d across = e3.cross(tangent).normalized();
      std::vector<Eigen::Vector3d> ring;
      for (int j = 0; j < segments; ++j) {
         const double phi = 2 * M_PI * j / segments;
         ring.push_back(path[i] + half_in_plane * std::cos(phi) * across + half_normal * std::sin(phi) * e3);
      }
      rings.push_back(std::move(ring));
   }
   return loft_mesh(rings);
}

} // namespace gaze
