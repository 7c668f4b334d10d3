#include "core/perception/quadric_curvature.h"

#include <cmath>

namespace gaze::perception_detail {

namespace {

// Plain arrays, no Eigen: this file compiled in 25 s with Eigen's LDLT and generalized eigensolver.
struct Vec3 {
   double x, y, z;
   Vec3 operator-(const Vec3 &o) const { return {x - o.x, y - o.y, z - o.z}; }
   Vec3 operator+(const Vec3 &o) const { return {x + o.x, y + o.y, z + o.z}; }
   Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
   double dot(const Vec3 &o) const { return x * o.x + y * o.y + z * o.z; }
   Vec3 cross(const Vec3 &o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
   double norm() const { return std::sqrt(dot(*this)); }
   double operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
};

Vec3 vec(const std::array<float, 3> &p) { return {p[0], p[1], p[2]}; }
bool finite(const Vec3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// A unit vector perpendicular to unit `n`: n × (the world axis least aligned with n), x before y before z.
Vec3 perpendicular(const Vec3 &n) {
   int axis = 0;
   for (int i = 1; i < 3; ++i)
      if (std::fabs(n[i]) < std::fabs(n[axis])) axis = i;
   const Vec3 e = {axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
   const Vec3 p = n.cross(e);
   return p * (1.0 / p.norm());
}

/// Solves the symmetric positive definite system A x = b (6 × 6, lower triangle used) by Cholesky.
/// False when A is not positive definite or is ill-conditioned (smallest / largest squared pivot
/// below 1e-12: neighbours on a line or a single ring leave a direction of the quadric undetermined).
bool solve_spd6(double a[6][6], const double b[6], double x[6]) {
   double l[6][6] = {};
   double lo = INFINITY, hi = 0.0;
   for (int j = 0; j < 6; ++j) {
      double d = a[j][j];
      for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
      if (!(d > 0.0)) return false;
      l[j][j] = std::sqrt(d);
      lo = std::fmin(lo, d);
      hi = std::fmax(hi, d);
      for (int i = j + 1; i < 6; ++i) {
         double s = a[i][j];
         for (int k = 0; k < j; ++k) s -= l[i][k] * l[j][k];
         l[i][j] = s / l[j][j];
      }
   }
   if (!(lo > 1e-12 * hi)) return false;
   double y[6];
   for (int i = 0; i < 6; ++i) {
      double s = b[i];
      for (int k = 0; k < i; ++k) s -= l[i][k] * y[k];
      y[i] = s / l[i][i];
   }
   for (int i = 5; i >= 0; --i) {
      double s = y[i];
      for (int k = i + 1; k < 6; ++k) s -= l[k][i] * x[k];
      x[i] = s / l[i][i];
   }
   for (int i = 0; i < 6; ++i)
      if (!std::isfinite(x[i])) return false;
   return true;
}

} // namespace

bool quadric_curvature(const std::vector<std::array<float, 3>> &points, uint32_t centre, const std::array<float, 3> &normal,
                       const int *neighbours, size_t count, double radius, PrincipalCurvature &out) {
   if (count < kMinQuadricNeighbours || !(radius > 0.0)) return false;
   Vec3 n = vec(normal);
   const double length = n.norm();
   if (!(length > 0.0) || !std::isfinite(length)) return false;
   n = n * (1.0 / length);
   const Vec3 u = perpendicular(n), v = n.cross(u);
   const Vec3 p = vec(points[centre]);

   // Normal equations of the 6-parameter fit in radius-scaled coordinates (all terms O(1)).
   double ata[6][6] = {}, atb[6] = {};
   const double scale = 1.0 / radius;
   for (size_t j = 0; j < count; ++j) {
      const Vec3 q = (vec(points[static_cast<size_t>(neighbours[j])]) - p) * scale;
      const double x = q.dot(u), y = q.dot(v), h = q.dot(n);
      const double row[6] = {x * x, x * y, y * y, x, y, 1.0};
      for (int r = 0; r < 6; ++r) {
         for (int c = 0; c <= r; ++c) ata[r][c] += row[r] * row[c];
         atb[r] += row[r] * h;
      }
   }
   double c[6];
   if (!solve_spd6(ata, atb, c)) return false;

   // Back to metres: h = (a x² + b x y + c y²)/r + d x + e y + f r. Gradient (d, e) is scale-free.
   const double a = c[0] * scale, b = c[1] * scale, cc = c[2] * scale, d = c[3], e = c[4];
   // First (E, F, G) and second (L, M, N) fundamental forms of the graph (x, y, h(x, y)) at the origin.
   const double w = std::sqrt(1.0 + d * d + e * e);
   const double E = 1.0 + d * d, F = d * e, G = 1.0 + e * e;
   const double L = 2.0 * a / w, M = b / w, N = 2.0 * cc / w;
   // Shape operator eigenvalues κ (II t = κ I t): H ± sqrt(H² − K). κ > 0 where the surface bends
   // toward +n (concave), so the curvature reported (convex positive) is −κ.
   const double det = E * G - F * F;
   const double H = (E * N - 2.0 * F * M + G * L) / (2.0 * det), K = (L * N - M * M) / det;
   const double root = std::sqrt(std::fmax(0.0, H * H - K));
   const double kappa_min = H - root;  // → k1 = −κ_min ≥ k2 = −κ_max
   // Its direction: a null vector of II − κ I; of the two rows' perpendiculars, the longer.
   const double r0x = M - kappa_min * F, r0y = -(L - kappa_min * E);
   const double r1x = N - kappa_min * G, r1y = -(M - kappa_min * F);
   double tx = r0x, ty = r0y;
   if (r1x * r1x + r1y * r1y > r0x * r0x + r0y * r0y) tx = r1x, ty = r1y;
   if (!(tx * tx + ty * ty > 1e-300)) tx = 1.0, ty = 0.0;  // umbilic (sphere, plane): every direction
   Vec3 dir = (u + n * d) * tx + (v + n * e) * ty;
   const double dir_length = dir.norm();
   if (!(dir_length > 0.0)) return false;
   dir = dir * (1.0 / dir_length);
   int largest = 0;
   for (int i = 1; i < 3; ++i)
      if (std::fabs(dir[i]) > std::fabs(dir[largest])) largest = i;
   if (dir[largest] < 0.0) dir = dir * -1.0;
   const double k1 = -kappa_min, k2 = -(H + root);
   if (!(std::isfinite(k1) && std::isfinite(k2) && finite(dir))) return false;
   out.k1 = static_cast<float>(k1);
   out.k2 = static_cast<float>(k2);
   out.direction = {static_cast<float>(dir.x), static_cast<float>(dir.y), static_cast<float>(dir.z)};
   return true;
}

} // namespace gaze::perception_detail
