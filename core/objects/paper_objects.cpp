#include "core/objects/paper_objects.h"

#include "core/common/error.h"
#include "core/objects/mesh_builder.h"
#include "core/objects/mesh_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

namespace gaze {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// ---- Seeded parameters ----------------------------------------------------------------------------

/// splitmix64 (Steele, Lea, Flood 2014): one 64-bit state, a fixed sequence per seed.
class SplitMix64 {
public:
   explicit SplitMix64(uint64_t state) : state_(state) {}
   uint64_t next() {
      uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      return z ^ (z >> 31);
   }
   /// Uniform in [0, 1), 53 bits.
   double unit() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

private:
   uint64_t state_;
};

uint64_t fnv1a(const std::string &text) {
   uint64_t h = 0xcbf29ce484222325ULL;
   for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
   return h;
}

/// The parameters of one build: nominal values at seed 0, nominal × (1 + spread · u), u uniform in
/// [−1, 1], otherwise, drawn in the order the builder asks for them. Every value is recorded.
class Params {
public:
   Params(const std::string &id, uint64_t seed) : seed_(seed), rng_(seed ^ (fnv1a(id) * 0x9e3779b97f4a7c15ULL)) {}

   double operator()(const char *name, double nominal, double spread = 0.12) {
      double value = nominal;
      if (seed_ != 0) value = nominal * (1.0 + spread * (2.0 * rng_.unit() - 1.0));
      values_.emplace_back(name, value);
      return value;
   }
   /// A value that does not vary with the seed (a density, a count), recorded for reports.
   double fixed(const char *name, double value) {
      values_.emplace_back(name, value);
      return value;
   }
   std::vector<std::pair<std::string, double>> take() { return std::move(values_); }

private:
   uint64_t seed_;
   SplitMix64 rng_;
   std::vector<std::pair<std::string, double>> values_;
};

// ---- Assembly -------------------------------------------------------------------------------------

/// What a builder produces before mass properties and the resting pose.
struct Draft {
   TriangleMesh mesh;
   std::vector<ConvexPiece> pieces;
   double density = 0.0;
   bool transparent = false;

   void add(TriangleMesh part, const Eigen::Isometry3d &pose = Eigen::Isometry3d::Identity()) {
      transform_mesh(part, pose);
      append_mesh(mesh, part);
   }
};

constexpr int kSegments = 48;       // around a solid of revolution
constexpr int kTubeSegments = 16;   // around a handle

Eigen::Isometry3d at(const Vector3d &t, const Eigen::Matrix3d &r = Eigen::Matrix3d::Identity()) {
   Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
   pose.linear() = r;
   pose.translation() = t;
   return pose;
}
Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(); }

std::string numbered(const char *prefix, size_t i) {
   char buffer[32];
   std::snprintf(buffer, sizeof buffer, "%s_%02zu", prefix, i);
   return buffer;
}

size_t count_prefix(const std::vector<ConvexPiece> &pieces, const char *prefix) {
   return static_cast<size_t>(std::count_if(pieces.begin(), pieces.end(), [&](const ConvexPiece &p) {
      return p.name.rfind(prefix, 0) == 0;
   }));
}

/// A ring of `count` thin boxes about the z axis along a wall whose mid-surface runs from (r, z) =
/// `mid0` to `mid1`: each box is tangent to the wall, `thickness` thick, wide enough that
/// neighbours meet on the outer surface.
void add_wall_ring(Draft &d, const Vector2d &mid0, const Vector2d &mid1, double thickness, int count) {
   const Vector2d along = mid1 - mid0;
   const double tilt = std::atan2(along.x(), along.y());  // from vertical toward +r
   const double half_width = (std::max(mid0.x(), mid1.x()) + thickness / 2) * std::tan(M_PI / count);
   const Vector2d centre = (mid0 + mid1) / 2;
   size_t index = count_prefix(d.pieces, "wall");
   for (int i = 0; i < count; ++i) {
      const double phi = 2 * M_PI * i / count;
      d.pieces.push_back(box_piece(numbered("wall", index++), {thickness / 2, half_width, along.norm() / 2},
                                   at({centre.x() * std::cos(phi), centre.x() * std::sin(phi), centre.y()},
                                      rot_z(phi) * rot_y(tilt))));
   }
}

/// `count` boxes along the chords of a dense planar `path` (a handle): section half-axes `half_in_plane`
/// (across the path, in its plane) and `half_normal` (along `plane_normal`); each box is lengthened
/// to close the wedge its bend opens on the outside.
void add_path_boxes(Draft &d, const char *prefix, const std::vector<Vector3d> &path, const Vector3d &plane_normal,
                    double half_in_plane, double half_normal, int count) {
   std::vector<Vector3d> knots;
   for (int k = 0; k <= count; ++k) knots.push_back(path[static_cast<size_t>(std::lround(double(k) * (path.size() - 1) / count))]);
   const Vector3d y = plane_normal.normalized();
   size_t index = count_prefix(d.pieces, prefix);
   for (int k = 0; k < count; ++k) {
      const Vector3d a = knots[k], b = knots[k + 1];
      const Vector3d z = (b - a).normalized();
      const auto bend = [&](int j) {  // angle between chord k and chord j (0 at the path's ends)
         if (j < 0 || j >= count) return 0.0;
         return std::acos(std::clamp(z.dot((knots[j + 1] - knots[j]).normalized()), -1.0, 1.0));
      };
      const double extra = half_in_plane * (std::tan(bend(k - 1) / 2) + std::tan(bend(k + 1) / 2)) / 2;
      Eigen::Matrix3d r;
      r.col(0) = y.cross(z);
      r.col(1) = y;
      r.col(2) = z;
      d.pieces.push_back(box_piece(numbered(prefix, index++), {half_in_plane, half_normal, (b - a).norm() / 2 + extra},
                                   at((a + b) / 2, r)));
   }
}

std::vector<float> vertices_of(const TriangleMesh &mesh) { return mesh.vertices; }

std::vector<float> flatten(const std::vector<std::vector<Vector3d>> &rings) {
   std::vector<float> v;
   for (const auto &ring : rings)
      for (const Vector3d &p : ring)
         for (int k = 0; k < 3; ++k) v.push_back(static_cast<float>(p[k]));
   return v;
}

/// Mass properties from the closed mesh at the draft's density (scaled into the mass range if
/// needed), then the resting pose.
ObjectModel finish(const std::string &id, Draft d, Params &p) {
   ObjectModel m;
   m.id = id;
   MassProperties mp = mesh_mass_properties(d.mesh, d.density);
   const double mass = std::clamp(mp.mass, kPaperObjectMinMass, kPaperObjectMaxMass);
   const double scale = mass / mp.mass;
   m.mesh = std::move(d.mesh);
   m.pieces = std::move(d.pieces);
   m.mass = mass;
   m.density = d.density * scale;
   m.centre_of_mass = mp.centre_of_mass;
   m.inertia = mp.inertia * scale;
   m.transparent = d.transparent;
   p.fixed("mass", m.mass);
   m.parameters = p.take();
   place_on_table(m);
   return m;
}

// ---- Shared shapes --------------------------------------------------------------------------------

/// A tapered open container (cup, glass, mug, jug, bucket): outer radius rb at the bottom, rt at the
/// rim, height h, wall t (horizontal), bottom tb. Mesh, bottom cylinder and a ring of 20 wall boxes.
void add_container(Draft &d, double rb, double rt, double h, double t, double tb) {
   d.add(lathe_mesh({{0, 0}, {rb, 0}, {rt, h}, {rt - t, h}, {rb - t, tb}, {0, tb}}, kSegments));
   d.pieces.push_back(cylinder_piece("bottom", rb, tb / 2, at({0, 0, tb / 2})));
   const auto mid = [&](double z) { return Vector2d(rb + (rt - rb) * z / h - t / 2, z); };
   add_wall_ring(d, mid(tb), mid(h), t, 20);
}

/// A C-shaped handle on the +x side of a container whose outer radius at height z is radius(z): its
/// centre line leaves the wall `embed` inside the outer surface at z_bottom and z_top and bulges out
/// `reach` beyond the wall (outer edge); section `thickness` (radial) × `width` (along y).
template <class Radius>
void add_side_handle(Draft &d, Radius radius, double z_bottom, double z_top, double reach, double thickness, double width,
                     double embed, int boxes) {
   const double a = thickness / 2, b = width / 2;
   const double zm = (z_bottom + z_top) / 2, az = (z_top - z_bottom) / 2, ax = reach + embed - a;
   std::vector<Vector3d> path;
   const int n = 33;
   for (int k = 0; k < n; ++k) {
      const double theta = -M_PI / 2 + M_PI * k / (n - 1);
      const double z = zm + az * std::sin(theta);
      path.emplace_back(radius(z) - embed + ax * std::cos(theta), 0.0, z);
   }
   d.add(tube_mesh(path, Vector3d::UnitY(), a, b, kTubeSegments));
   add_path_boxes(d, "handle", path, Vector3d::UnitY(), a, b, boxes);
}

// ---- The 14 objects -------------------------------------------------------------------------------

ObjectModel bowl_small(Params &p) {
   Draft d;
   const double rim = p("rim_diameter", 0.130) / 2, foot = p("foot_diameter", 0.060) / 2, h = p("height", 0.060, 0.12);
   const double t = p("wall", 0.004, 0.10), tb = p("bottom", 0.005, 0.10);
   d.density = p.fixed("density", 2300);  // stoneware
   const double a = rim - foot;
   const auto outer = [&](double th) { return Vector2d(foot + a * std::sin(th), h * (1 - std::cos(th))); };
   const auto inner = [&](double th) { return Vector2d(foot - t + a * std::sin(th), tb + (h - tb) * (1 - std::cos(th))); };
   std::vector<Vector2d> profile{{0, 0}};
   const int m = 16;
   for (int k = 0; k <= m; ++k) profile.push_back(outer(M_PI / 2 * k / m));
   for (int k = m; k >= 0; --k) profile.push_back(inner(M_PI / 2 * k / m));
   profile.emplace_back(0, tb);
   d.add(lathe_mesh(profile, kSegments));
   d.pieces.push_back(cylinder_piece("bottom", foot, tb / 2, at({0, 0, tb / 2})));
   // Three tiers of 16 boxes along the curved wall; each as thick as the wall at its middle.
   const int tiers = 3;
   for (int k = 0; k < tiers; ++k) {
      const double th0 = M_PI / 2 * k / tiers, th1 = M_PI / 2 * (k + 1) / tiers, thm = (th0 + th1) / 2;
      const double thickness = (t * h * std::sin(thm) + tb * a * std::cos(thm) * std::cos(thm)) /
                               std::hypot(a * std::cos(thm), h * std::sin(thm));
      add_wall_ring(d, (outer(th0) + inner(th0)) / 2, (outer(th1) + inner(th1)) / 2, thickness, 16);
   }
   return finish("bowl_small", std::move(d), p);
}

ObjectModel bucket(Params &p) {
   Draft d;
   const double rt = p("top_diameter", 0.200) / 2, rb = p("bottom_diameter", 0.170) / 2, h = p("height", 0.180);
   const double t = p("wall", 0.002, 0.10), tb = p("bottom", 0.0025, 0.10);
   const double ah = p("handle_diameter", 0.008, 0.10) / 2, lug = p("lug_radius", 0.006, 0.10);
   d.density = p.fixed("density", 950);  // polypropylene
   add_container(d, rb, rt, h, t, tb);
   // Pivot lugs through the wall near the rim, and a semicircular wire handle standing upright.
   const double zp = 0.915 * h, wall = rb + (rt - rb) * zp / h;
   const double rho = wall + 0.004 + ah;  // handle centre line, 4 mm clear of the wall
   const double y0 = wall - t / 2, y1 = rho + ah + 0.001;
   for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0;
      const double lo = side == 0 ? y0 : -y1, hi = side == 0 ? y1 : -y0;
      d.add(cylinder_mesh(lug, lo, hi, 24), at({0, 0, zp}, rot_x(-M_PI / 2)));
      d.pieces.push_back(cylinder_piece(side == 0 ? "lug_00" : "lug_01", lug, (y1 - y0) / 2,
                                        at({0, s * (y0 + y1) / 2, zp}, rot_x(-M_PI / 2))));
   }
   std::vector<Vector3d> path;
   const int n = 49;
   for (int k = 0; k < n; ++k) {
      const double theta = M_PI * k / (n - 1);
      path.emplace_back(0.0, rho * std::cos(theta), zp + rho * std::sin(theta));
   }
   d.add(tube_mesh(path, Vector3d::UnitX(), ah, ah, 12));
   add_path_boxes(d, "handle", path, Vector3d::UnitX(), ah, ah, 10);
   return finish("bucket", std::move(d), p);
}

ObjectModel chopsticks(Params &p) {
   Draft d;
   const double length = p("length", 0.230, 0.10), r = p("radius", 0.004, 0.10), gap = p("gap", 0.002, 0.10);
   d.density = p.fixed("density", 2700);  // aluminium: a wooden pair (~15 g) is below the mass range
   for (int i = 0; i < 2; ++i) {
      const double y = (i == 0 ? -1 : 1) * (r + gap / 2);
      d.add(cylinder_mesh(r, -length / 2, length / 2, 24), at({0, y, r}, rot_y(M_PI / 2)));
      d.pieces.push_back(cylinder_piece(numbered("rod", static_cast<size_t>(i)), r, length / 2, at({0, y, r}, rot_y(M_PI / 2))));
   }
   return finish("chopsticks", std::move(d), p);
}

ObjectModel coke(Params &p) {
   Draft d;
   const double r = p("diameter", 0.066, 0.10) / 2, h = p("height", 0.122, 0.10);
   d.density = p.fixed("density", 900);  // a full 330 ml can, averaged over its volume
   // Domed base standing on a ring, straight body, tapered neck, rim and recessed lid.
   d.add(lathe_mesh({{0, 0.05 * h},
                     {0.72 * r, 0.012 * h},
                     {0.82 * r, 0},
                     {0.94 * r, 0.025 * h},
                     {r, 0.07 * h},
                     {r, 0.88 * h},
                     {0.84 * r, 0.965 * h},
                     {0.82 * r, h},
                     {0.76 * r, h},
                     {0.76 * r, 0.975 * h},
                     {0, 0.975 * h}},
                    kSegments));
   d.pieces.push_back(cylinder_piece("body", r, 0.45 * h, at({0, 0, 0.45 * h})));
   d.pieces.push_back(cylinder_piece("neck", 0.82 * r, 0.05 * h, at({0, 0, 0.95 * h})));
   return finish("coke", std::move(d), p);
}

ObjectModel cup1(Params &p) {
   Draft d;
   const double rt = p("top_diameter", 0.085) / 2, rb = p("bottom_diameter", 0.060) / 2, h = p("height", 0.100);
   const double t = p("wall", 0.003, 0.10), tb = p("bottom", 0.004, 0.10);
   d.density = p.fixed("density", 1050);  // polystyrene
   add_container(d, rb, rt, h, t, tb);
   return finish("cup1", std::move(d), p);
}

ObjectModel dustpan(Params &p) {
   Draft d;
   const double w = p("width", 0.230), lf = p("floor_length", 0.160), rb = p("back_radius", 0.055);
   const double hb = p("back_height", 0.025), hf = p("front_height", 0.012), t = p("wall", 0.0025, 0.10);
   const double lh = p("handle_length", 0.110), wh = p("handle_width", 0.024, 0.10), th = p("handle_thickness", 0.010, 0.10);
   const double tilt = p("handle_tilt", 12 * M_PI / 180, 0.10);
   d.density = p.fixed("density", 950);  // polypropylene
   // Side view (x forward, z up): a flat floor from the front lip (x = lf) back to x = 0, a quarter
   // circle of radius rb curving up to the vertical back (x = −rb), the back rising hb more.
   const int m = 12;
   std::vector<Vector2d> outer{{lf, 0}, {0, 0}}, inner{{lf, t}, {0, t}};
   for (int k = 1; k <= m; ++k) {
      const double phi = -M_PI / 2 - M_PI / 2 * k / m;
      outer.emplace_back(rb * std::cos(phi), rb + rb * std::sin(phi));
      inner.emplace_back((rb - t) * std::cos(phi), rb + (rb - t) * std::sin(phi));
   }
   outer.emplace_back(-rb, rb + hb);
   inner.emplace_back(-rb + t, rb + hb);
   // Sketch plane (u, v) = (x, z), extruded along −y: columns x, z, −y (right-handed).
   Eigen::Matrix3d sketch;
   sketch.col(0) = Vector3d::UnitX();
   sketch.col(1) = Vector3d::UnitZ();
   sketch.col(2) = -Vector3d::UnitY();
   d.add(strip_prism_mesh(outer, inner, at({0, w / 2, 0}, sketch), w));
   // Side plates: the region above the outer curve and below the line from the back top to the
   // front (convex), t thick, closing both ends of the shell.
   std::vector<Vector2d> plate(outer.begin(), outer.end());
   plate.emplace_back(lf, hf);
   const TriangleMesh left = convex_prism_mesh(plate, at({0, w / 2 + t, 0}, sketch), t);
   const TriangleMesh right = convex_prism_mesh(plate, at({0, -w / 2, 0}, sketch), t);
   d.add(left);
   d.add(right);
   // Handle: a bar leaving the back's outer face, tilted up, cut vertically at both ends.
   std::array<Vector3d, 8> bar;
   const double zc = rb + hb / 2;
   for (int i = 0; i < 8; ++i) {
      const double x = (i & 1) ? -rb : -rb - lh;
      const double z = zc + ((i & 1) ? 0.0 : lh * std::tan(tilt)) + ((i & 4) ? th / 2 : -th / 2);
      bar[i] = Vector3d(x, (i & 2) ? wh / 2 : -wh / 2, z);
   }
   const TriangleMesh handle = hexahedron_mesh(bar);
   d.add(handle);
   // Pieces: floor, six boxes along the curve, the back, the two plates, the handle.
   const double half_y = w / 2 + t;
   d.pieces.push_back(box_piece("wall_00", {lf / 2, half_y, t / 2}, at({lf / 2, 0, t / 2})));
   const double rm = rb - t / 2;
   for (int k = 0; k < 6; ++k) {
      const double p0 = -M_PI / 2 - M_PI / 2 * k / 6, p1 = -M_PI / 2 - M_PI / 2 * (k + 1) / 6;
      const Vector3d a(rm * std::cos(p0), 0, rb + rm * std::sin(p0)), b(rm * std::cos(p1), 0, rb + rm * std::sin(p1));
      Eigen::Matrix3d r;
      r.col(2) = (b - a).normalized();
      r.col(1) = Vector3d::UnitY();
      r.col(0) = r.col(1).cross(r.col(2));
      d.pieces.push_back(box_piece(numbered("wall", static_cast<size_t>(k + 1)), {t / 2, half_y, (b - a).norm() / 2}, at((a + b) / 2, r)));
   }
   d.pieces.push_back(box_piece("wall_07", {t / 2, half_y, hb / 2}, at({-rb + t / 2, 0, rb + hb / 2})));
   d.pieces.push_back(mesh_piece("wall_08", vertices_of(left)));
   d.pieces.push_back(mesh_piece("wall_09", vertices_of(right)));
   d.pieces.push_back(mesh_piece("handle_00", vertices_of(handle)));
   return finish("dustpan", std::move(d), p);
}

ObjectModel glass2(Params &p) {
   Draft d;
   const double rt = p("top_diameter", 0.076) / 2, rb = p("bottom_diameter", 0.062) / 2, h = p("height", 0.120);
   const double t = p("wall", 0.0025, 0.10), tb = p("bottom", 0.010, 0.10);
   d.density = p.fixed("density", 2500);  // soda-lime glass
   d.transparent = true;
   add_container(d, rb, rt, h, t, tb);
   return finish("glass2", std::move(d), p);
}

ObjectModel guttering(Params &p) {
   Draft d;
   const double length = p("length", 0.300, 0.10), r = p("diameter", 0.115, 0.10) / 2, t = p("wall", 0.0025, 0.10);
   d.density = p.fixed("density", 1400);  // PVC
   // Half-round section (open side up) in the (y, z) plane, extruded along x.
   const int m = 32;
   std::vector<Vector2d> outer, inner;
   for (int k = 0; k <= m; ++k) {
      const double phi = M_PI + M_PI * k / m;
      outer.emplace_back(r * std::cos(phi), r + r * std::sin(phi));
      inner.emplace_back((r - t) * std::cos(phi), r + (r - t) * std::sin(phi));
   }
   Eigen::Matrix3d sketch;  // (u, v) = (y, z), extruded along +x
   sketch.col(0) = Vector3d::UnitY();
   sketch.col(1) = Vector3d::UnitZ();
   sketch.col(2) = Vector3d::UnitX();
   d.add(strip_prism_mesh(outer, inner, at({-length / 2, 0, 0}, sketch), length));
   const int count = 12;
   const double rm = r - t / 2, half_width = r * std::tan(M_PI / (2 * count));
   for (int i = 0; i < count; ++i) {
      const double phi = M_PI + M_PI * (i + 0.5) / count;
      Eigen::Matrix3d rot;
      rot.col(0) = Vector3d(0, std::cos(phi), std::sin(phi));  // radial
      rot.col(1) = Vector3d::UnitX();                          // along the pipe
      rot.col(2) = rot.col(0).cross(rot.col(1));               // around
      d.pieces.push_back(box_piece(numbered("wall", static_cast<size_t>(i)), {t / 2, length / 2, half_width},
                                   at({0, rm * std::cos(phi), r + rm * std::sin(phi)}, rot)));
   }
   return finish("guttering", std::move(d), p);
}

ObjectModel jug(Params &p) {
   Draft d;
   const double rb = p("bottom_diameter", 0.120) / 2, rt = p("top_diameter", 0.105) / 2, h = p("height", 0.190);
   const double t = p("wall", 0.003, 0.10), tb = p("bottom", 0.004, 0.10);
   const double reach = p("handle_reach", 0.040), ht = p("handle_thickness", 0.012, 0.10), hw = p("handle_width", 0.022, 0.10);
   const double spout = p("spout_length", 0.015);
   d.density = p.fixed("density", 950);  // polypropylene
   add_container(d, rb, rt, h, t, tb);
   const auto radius = [&](double z) { return rb + (rt - rb) * z / h; };
   add_side_handle(d, radius, 0.30 * h, 0.84 * h, reach, ht, hw, t / 2, 8);
   // Spout on −x: a beak from the wall (inside its thickness, ±12° about −x) out to a narrow tip.
   std::array<Vector3d, 8> beak;
   const double z_low = 0.84 * h, half_angle = 12 * M_PI / 180;
   for (int i = 0; i < 8; ++i) {
      const double s = (i & 2) ? 1.0 : -1.0;
      if (i & 1) {  // wall side
         const double z = (i & 4) ? h : z_low, rr = radius(z) - t / 2;
         beak[i] = Vector3d(-rr * std::cos(half_angle), s * rr * std::sin(half_angle), z);
      } else {  // tip
         beak[i] = Vector3d(-(rt + spout), s * 0.003, h + ((i & 4) ? 0.004 : -0.004));
      }
   }
   const TriangleMesh beak_mesh = hexahedron_mesh(beak);
   d.add(beak_mesh);
   d.pieces.push_back(mesh_piece("spout", vertices_of(beak_mesh)));
   return finish("jug", std::move(d), p);
}

ObjectModel mrmuscle(Params &p) {
   Draft d;
   const double hx = p("body_width", 0.095) / 2, hy = p("body_depth", 0.060) / 2, hb = p("body_height", 0.190);
   const double rn = p("neck_radius", 0.014, 0.10), hn = p("neck_height", 0.020, 0.10), hh = p("head_height", 0.050, 0.10);
   d.density = p.fixed("density", 300);  // a trigger-spray bottle about a third full
   // Body: rounded-rectangle sections (superellipses) from a bevelled base to a round neck.
   struct Station {
      double z, a, b, n;  // height, half-axes, superellipse exponent
   };
   const Station stations[] = {{0.0, 0.90 * hx, 0.88 * hy, 4.0},      {0.025 * hb, hx, hy, 4.0},
                               {0.70 * hb, hx, hy, 4.0},              {0.82 * hb, 0.86 * hx, 0.90 * hy, 3.4},
                               {0.92 * hb, 0.55 * hx, 0.70 * hy, 2.6}, {0.97 * hb, 1.25 * rn, 1.25 * rn, 2.1},
                               {hb, rn, rn, 2.0}};
   const auto rings = [&](int points, size_t from, size_t to) {
      std::vector<std::vector<Vector3d>> out;
      for (size_t i = from; i <= to; ++i) {
         std::vector<Vector3d> ring;
         for (const Vector2d &q : superellipse_points(stations[i].a, stations[i].b, stations[i].n, points))
            ring.emplace_back(q.x(), q.y(), stations[i].z);
         out.push_back(std::move(ring));
      }
      return out;
   };
   d.add(loft_mesh(rings(32, 0, 6)));
   const double zh = hb + hn;  // bottom of the sprayer head
   d.add(cylinder_mesh(rn, hb, zh, 32));
   // Head: a block over the neck, a shroud forward, a nozzle, a trigger under the shroud.
   const Vector3d head_lo(-(rn + 0.008), -(rn + 0.002), zh), head_hi(rn + 0.006, rn + 0.002, zh + hh);
   const Vector3d shroud_lo(rn + 0.006, -rn, zh + 0.44 * hh), shroud_hi(rn + 0.044, rn, zh + hh);
   d.add(box_mesh((head_hi - head_lo) / 2), at((head_lo + head_hi) / 2));
   d.add(box_mesh((shroud_hi - shroud_lo) / 2), at((shroud_lo + shroud_hi) / 2));
   const double nozzle_z = zh + 0.72 * hh;
   d.add(cylinder_mesh(0.005, 0, 0.008, 24), at({shroud_hi.x(), 0, nozzle_z}, rot_y(M_PI / 2)));
   std::array<Vector3d, 8> lever;
   for (int i = 0; i < 8; ++i) {
      const bool top = (i & 4) != 0;
      const double x0 = top ? rn + 0.016 : rn + 0.010;
      lever[i] = Vector3d(x0 + ((i & 1) ? 0.010 : 0.0), (i & 2) ? 0.008 : -0.008, top ? shroud_lo.z() : zh - 0.012);
   }
   const TriangleMesh trigger = hexahedron_mesh(lever);
   d.add(trigger);
   d.pieces.push_back(mesh_piece("body_00", flatten(rings(16, 0, 2))));
   d.pieces.push_back(mesh_piece("body_01", flatten(rings(16, 2, 6))));
   d.pieces.push_back(cylinder_piece("neck", rn, hn / 2, at({0, 0, hb + hn / 2})));
   d.pieces.push_back(box_piece("head", (head_hi - head_lo) / 2, at((head_lo + head_hi) / 2)));
   d.pieces.push_back(box_piece("shroud", (shroud_hi - shroud_lo) / 2, at((shroud_lo + shroud_hi) / 2)));
   d.pieces.push_back(cylinder_piece("nozzle", 0.005, 0.004, at({shroud_hi.x() + 0.004, 0, nozzle_z}, rot_y(M_PI / 2))));
   d.pieces.push_back(mesh_piece("trigger", vertices_of(trigger)));
   return finish("mrmuscle", std::move(d), p);
}

ObjectModel mug1(Params &p) {
   Draft d;
   const double r = p("diameter", 0.082) / 2, h = p("height", 0.095);
   const double t = p("wall", 0.004, 0.10), tb = p("bottom", 0.006, 0.10);
   const double reach = p("handle_reach", 0.032), ht = p("handle_thickness", 0.009, 0.10), hw = p("handle_width", 0.014, 0.10);
   d.density = p.fixed("density", 2300);  // stoneware
   add_container(d, r, r, h, t, tb);
   add_side_handle(d, [&](double) { return r; }, 0.25 * h, 0.85 * h, reach, ht, hw, t / 2, 8);
   return finish("mug1", std::move(d), p);
}

ObjectModel rennie(Params &p) {
   Draft d;
   const double l = p("length", 0.100), w = p("width", 0.055), t = p("thickness", 0.025);
   d.density = p.fixed("density", 600);  // a carton of tablets in blister packs
   d.add(box_mesh({l / 2, w / 2, t / 2}), at({0, 0, t / 2}));
   d.pieces.push_back(box_piece("box", {l / 2, w / 2, t / 2}, at({0, 0, t / 2})));
   return finish("rennie", std::move(d), p);
}

ObjectModel stand2(Params &p) {
   Draft d;
   const double rb = p("base_diameter", 0.140) / 2, tb = p("base_thickness", 0.012, 0.10);
   const double rp = p("post_diameter", 0.028, 0.10) / 2, h = p("height", 0.260), rk = p("knob_radius", 0.018, 0.10);
   d.density = p.fixed("density", 700);  // wood
   // Round base with bevelled edges, a post with a fillet at its foot, a ball knob on top.
   const double zc = h - rk, z_join = zc - std::sqrt(rk * rk - rp * rp);
   std::vector<Vector2d> profile{{0, 0},       {rb - 0.002, 0},        {rb, 0.002},        {rb, tb - 0.002},
                                 {rb - 0.002, tb}, {rp + 0.004, tb}, {rp, tb + 0.004}};
   const double a0 = std::atan2(z_join - zc, rp);
   const int m = 12;
   for (int k = 0; k < m; ++k) {
      const double a = a0 + (M_PI / 2 - a0) * k / m;
      profile.emplace_back(rk * std::cos(a), zc + rk * std::sin(a));
   }
   profile.emplace_back(0, h);
   d.add(lathe_mesh(profile, kSegments));
   d.pieces.push_back(cylinder_piece("base", rb, tb / 2, at({0, 0, tb / 2})));
   d.pieces.push_back(cylinder_piece("post", rp, (zc - tb) / 2, at({0, 0, (zc + tb) / 2})));
   d.pieces.push_back(sphere_piece("knob", rk, at({0, 0, zc})));
   return finish("stand2", std::move(d), p);
}

ObjectModel toothpaste(Params &p) {
   Draft d;
   const double length = p("length", 0.190, 0.10), w = p("width", 0.045, 0.10), h = p("height", 0.035, 0.10);
   const double lc = p("cap_length", 0.020, 0.10), rc = p("cap_radius", 0.013, 0.10), ln = p.fixed("neck_length", 0.008);
   d.density = p.fixed("density", 1000);  // a partly used tube
   // Lying on its flat side: a round shoulder at the cap end flattening to the crimp; the bottom of
   // every section on the table, so the top slopes down toward the crimp.
   const double lb = length - lc - ln;
   const auto rings = [&](int points, int body_stations) {
      std::vector<std::vector<Vector3d>> out;
      const auto ring = [&](double x, double hw, double hh, double zc) {
         std::vector<Vector3d> r;
         for (const Vector2d &q : superellipse_points(hw, hh, 2.0, points)) r.emplace_back(x, q.x(), zc + q.y());
         out.push_back(std::move(r));
      };
      ring(-ln, 0.6 * rc, 0.6 * rc, h / 2);
      ring(-ln / 2, 0.75 * h / 2, 0.75 * h / 2, h / 2);
      for (int k = 0; k < body_stations; ++k) {
         const double s = double(k) / (body_stations - 1);
         const double hw = h / 2 + (w / 2 - h / 2) * s, hh = h / 2 * (1 - 0.95 * s * s);
         ring(s * lb, hw, hh, hh);
      }
      return out;
   };
   d.add(loft_mesh(rings(32, 12)));
   d.add(cylinder_mesh(rc, 0, lc, 32), at({-ln - lc, 0, h / 2}, rot_y(M_PI / 2)));
   d.pieces.push_back(mesh_piece("body", flatten(rings(12, 5))));
   d.pieces.push_back(cylinder_piece("cap", rc, lc / 2, at({-ln - lc / 2, 0, h / 2}, rot_y(M_PI / 2))));
   return finish("toothpaste", std::move(d), p);
}

struct Entry {
   const char *id;
   ObjectModel (*build)(Params &);
};

const Entry kObjects[] = {{"bowl_small", bowl_small}, {"bucket", bucket},       {"chopsticks", chopsticks}, {"coke", coke},
                          {"cup1", cup1},             {"dustpan", dustpan},     {"glass2", glass2},         {"guttering", guttering},
                          {"jug", jug},               {"mrmuscle", mrmuscle},   {"mug1", mug1},             {"rennie", rennie},
                          {"stand2", stand2},         {"toothpaste", toothpaste}};

} // namespace

std::vector<std::string> paper_object_ids() {
   std::vector<std::string> ids;
   for (const Entry &e : kObjects) ids.emplace_back(e.id);
   return ids;
}

ObjectModel make_paper_object(const std::string &id, uint64_t seed) {
   for (const Entry &e : kObjects)
      if (id == e.id) {
         Params params(id, seed);
         return e.build(params);
      }
   std::string known;
   for (const Entry &e : kObjects) known += (known.empty() ? "" : ", ") + std::string(e.id);
   fail(GAZE_ERROR_NOT_FOUND, "paper object '" + id + "': unknown id (known ids: " + known + ")");
}

} // namespace gaze
