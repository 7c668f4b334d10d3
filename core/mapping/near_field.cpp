#include "core/mapping/near_field.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace gaze::mapping {

namespace {

using PixelRay = NearFieldBuffers::PixelRay;

/// Whether the segment from the origin along `ray` (t ∈ [0, 1]) passes through the interior of the cube
/// whose corners relative to the origin are `lo` and `lo + size`.
bool crosses_cube(const PixelRay &ray, const double lo[3], double size) {
   if (std::isnan(ray.inverse[0])) return false;  // no ray (std::max and std::min would skip a NaN)
   double t_in = 0, t_out = 1;
   for (int a = 0; a < 3; ++a) {
      const double inv = ray.inverse[a];
      if (std::isinf(inv)) {  // parallel to the slab: inside it or not at all
         if (!(lo[a] < 0 && lo[a] + size > 0)) return false;
         continue;
      }
      double ta = lo[a] * inv, tb = (lo[a] + size) * inv;
      if (ta > tb) std::swap(ta, tb);
      t_in = std::max(t_in, ta);
      t_out = std::min(t_out, tb);
   }
   return t_in < t_out;
}

/// The range of j ∈ [0, count) with a + b·j ≥ c, widened by one on each side (the caller re-checks).
void restrict_range(double a, double b, double c, int count, int &lo, int &hi) {
   if (b == 0) {
      if (!(a >= c)) hi = -1;
      return;
   }
   const double j = (c - a) / b;
   if (!std::isfinite(j)) return;
   const double limit = static_cast<double>(count) + 1;
   if (b > 0) lo = std::max(lo, static_cast<int>(std::max(-1.0, std::min(limit, std::ceil(j)))) - 1);
   else hi = std::min(hi, static_cast<int>(std::max(-1.0, std::min(limit, std::floor(j)))) + 1);
}

} // namespace

NearField plan_near_field(const ScanCamera &camera, double resolution) {
   NearField near;
   const gaze_intrinsics_t &k = camera.intrinsics;
   if (camera.point_of_pixel.size() != static_cast<size_t>(k.width) * k.height) return near;
   const std::array<double, 9> &r = camera.rotation;
   const double length = std::sqrt(r[2] * r[2] + r[5] * r[5] + r[8] * r[8]);
   if (!(length > 0.5 && length < 2)) return near;
   near.axis[0] = r[2] / length;
   near.axis[1] = r[5] / length;
   near.axis[2] = r[8] / length;
   near.extent = resolution * (std::fabs(near.axis[0]) + std::fabs(near.axis[1]) + std::fabs(near.axis[2]));
   near.z_near = near.extent;
   return near;
}

void carve_near_field(const NearField &near, const NearFieldScan &scan, const KeyBox &reach, const MarkVolume &volume,
                      tbb::enumerable_thread_specific<std::vector<uint64_t>> *outside, NearFieldBuffers &buffers) {
   const ScanCamera &camera = *scan.camera;
   const gaze_intrinsics_t &k = camera.intrinsics;
   const std::array<double, 9> &r = camera.rotation;
   const double rx[3] = {r[0], r[3], r[6]}, ry[3] = {r[1], r[4], r[7]};
   const double *rz = near.axis;
   const double *o = scan.origin;
   const double res = scan.resolution, half = res / 2, inv = 1.0 / res;
   const int width = static_cast<int>(k.width), height = static_cast<int>(k.height);
   const double centre_min = near.z_near + near.extent / 2, centre_max = near.z_far - near.extent / 2;

   // The rays through the corner pixels bound the near field: its world box, one voxel wider.
   Key lo{kKeyCount, kKeyCount, kKeyCount}, hi{-1, -1, -1};
   for (double depth : {near.z_near, near.z_far})
      for (double u : {0.0, width - 1.0})
         for (double v : {0.0, height - 1.0}) {
            const double x = (u - k.cx) / k.fx * depth, y = (v - k.cy) / k.fy * depth;
            for (int a = 0; a < 3; ++a) {
               int key;
               if (!checked_key(inv, o[a] + x * rx[a] + y * ry[a] + depth * rz[a], key)) return;
               lo[a] = std::min(lo[a], key - 1);
               hi[a] = std::max(hi[a], key + 1);
            }
         }
   const KeyBox box = intersect(KeyBox{lo, {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1}}, reach);
   if (box.empty()) return;

   // Side planes of the pyramid of pixel-centre rays, as normals n (world) with n · (p − o) ≥ 0 inside.
   const double u_lo = -k.cx / k.fx, u_hi = (width - 1 - k.cx) / k.fx;
   const double v_lo = -k.cy / k.fy, v_hi = (height - 1 - k.cy) / k.fy;
   double sides[4][3];
   for (int a = 0; a < 3; ++a) {
      sides[0][a] = rx[a] - u_lo * rz[a];
      sides[1][a] = -rx[a] + u_hi * rz[a];
      sides[2][a] = ry[a] - v_lo * rz[a];
      sides[3][a] = -ry[a] + v_hi * rz[a];
   }

   // Per pixel: its ray's inverse direction, and a summed-area table of the pixels that have a ray.
   const size_t pixel_count = static_cast<size_t>(width) * height;
   std::vector<PixelRay> &pixel_rays = buffers.rays;
   pixel_rays.resize(pixel_count);
   tbb::parallel_for(tbb::blocked_range<size_t>(0, pixel_count, 4096), [&](const tbb::blocked_range<size_t> &range) {
      for (size_t i = range.begin(); i != range.end(); ++i) {
         const int32_t point = camera.point_of_pixel[i];
         PixelRay &ray = pixel_rays[i];
         if (point >= 0 && static_cast<size_t>(point) < scan.point_count && scan.usable[point]) {
            for (int a = 0; a < 3; ++a) ray.inverse[a] = 1.0 / (static_cast<double>(scan.ends[point][a]) - o[a]);
         } else {
            ray.inverse[0] = ray.inverse[1] = ray.inverse[2] = std::numeric_limits<double>::quiet_NaN();
         }
      }
   });
   std::vector<uint8_t> &has_ray = buffers.has_ray;  // one byte per pixel: what the common case reads
   has_ray.resize(pixel_count);
   std::vector<uint32_t> &with_ray = buffers.with_ray;  // [v][u], one-based
   with_ray.assign((static_cast<size_t>(width) + 1) * (height + 1), 0);
   for (int v = 0; v < height; ++v) {
      uint32_t row_sum = 0;
      for (int u = 0; u < width; ++u) {
         const bool ray = !std::isnan(pixel_rays[static_cast<size_t>(v) * width + u].inverse[0]);
         has_ray[static_cast<size_t>(v) * width + u] = ray;
         row_sum += ray;
         with_ray[static_cast<size_t>(v + 1) * (width + 1) + u + 1] = with_ray[static_cast<size_t>(v) * (width + 1) + u + 1] + row_sum;
      }
   }
   auto rays_in = [&](int ua, int ub, int va, int vb) {  // pixels with a ray in [ua, ub] × [va, vb]
      const size_t w1 = static_cast<size_t>(width) + 1;
      return with_ray[(vb + 1) * w1 + ub + 1] - with_ray[va * w1 + ub + 1] - with_ray[(vb + 1) * w1 + ua] + with_ray[va * w1 + ua];
   };
   // The ideal ray of pixel (u, v), world frame, with unit optical depth: rx·x[u] + ry·y[v] + rz.
   std::vector<double> &pixel_x = buffers.pixel_x, &pixel_y = buffers.pixel_y;
   pixel_x.resize(width);
   pixel_y.resize(height);
   for (int u = 0; u < width; ++u) pixel_x[u] = (u - k.cx) / k.fx;
   for (int v = 0; v < height; ++v) pixel_y[v] = (v - k.cy) / k.fy;
   // A pixel's integrated ray runs from the float origin to its float end point, within a fraction of a
   // micrometre of the ideal ray; a ray through the voxel's inscribed sphere with this margin to spare
   // crosses the voxel's interior whatever that rounding.
   constexpr double kRoundingMargin = 1e-6;
   const double radius = half * std::sqrt(3.0) * (1 + 1e-9);  // of the cube's circumscribed sphere
   const double inner = std::max(0.0, half - kRoundingMargin), outer = radius + kRoundingMargin;
   double side_margin[4];
   for (int i = 0; i < 4; ++i) side_margin[i] = half * (std::fabs(sides[i][0]) + std::fabs(sides[i][1]) + std::fabs(sides[i][2]));

   const int rows = box.n[1] * box.n[2];
   tbb::parallel_for(tbb::blocked_range<int>(0, rows, 16), [&](const tbb::blocked_range<int> &range) {
      std::vector<uint64_t> *far = nullptr;
      for (int row = range.begin(); row != range.end(); ++row) {
         const int ky = box.lo[1] + row % box.n[1], kz = box.lo[2] + row / box.n[1];
         // Centre of the row's first voxel, relative to the origin; x advances by res.
         const double rel0[3] = {(box.lo[0] - kKeyOffset + 0.5) * res - o[0], (ky - kKeyOffset + 0.5) * res - o[1],
                                 (kz - kKeyOffset + 0.5) * res - o[2]};
         auto dot = [](const double *n, const double *v) { return n[0] * v[0] + n[1] * v[1] + n[2] * v[2]; };
         int j_lo = 0, j_hi = box.n[0] - 1;
         restrict_range(dot(rz, rel0), rz[0] * res, centre_min, box.n[0], j_lo, j_hi);
         restrict_range(-dot(rz, rel0), -rz[0] * res, -centre_max, box.n[0], j_lo, j_hi);
         for (int i = 0; i < 4; ++i) restrict_range(dot(sides[i], rel0), sides[i][0] * res, -side_margin[i], box.n[0], j_lo, j_hi);
         j_lo = std::max(j_lo, 0);
         j_hi = std::min(j_hi, box.n[0] - 1);
         // The row in camera coordinates: centre (X, Y, Z) + j · (dX, dY, dZ).
         const double x0 = dot(rx, rel0), y0 = dot(ry, rel0), z0 = dot(rz, rel0);
         const double dx = rx[0] * res, dy = ry[0] * res, dz = rz[0] * res;
         for (int j = j_lo; j <= j_hi; ++j) {
            const double cx = x0 + j * dx, cy = y0 + j * dy, cz = z0 + j * dz;
            if (!(cz > centre_min && cz < centre_max)) continue;
            const int kx = box.lo[0] + j;
            const double inv_z = 1.0 / cz;
            const double u = k.fx * cx * inv_z + k.cx, v = k.fy * cy * inv_z + k.cy;
            const int u0 = static_cast<int>(std::clamp(u, 0.0, width - 1.0) + 0.5);
            const int v0 = static_cast<int>(std::clamp(v, 0.0, height - 1.0) + 0.5);
            // The cube's low corner relative to the origin, on the DDA's voxel boundaries.
            const double cube[3] = {(kx - kKeyOffset) * res - o[0], (ky - kKeyOffset) * res - o[1],
                                    (kz - kKeyOffset) * res - o[2]};
            const double cc = cx * cx + cy * cy + cz * cz;
            // Whether pixel (pu, pv)'s ray crosses the cube. Its ideal ray (xn, yn, 1) in camera
            // coordinates passes the centre at distance² (|c|² |d|² − (c·d)²) / |d|²: inside the inscribed
            // sphere it crosses, outside the circumscribed one it does not (both with the rounding
            // margin), and only in between is the exact slab test with the float ray needed.
            auto crossed_by = [&](int pu, int pv) {
               const size_t pixel = static_cast<size_t>(pv) * width + pu;
               if (!has_ray[pixel]) return false;
               const double xn = pixel_x[pu], yn = pixel_y[pv];
               const double cd = cx * xn + cy * yn + cz, dd = xn * xn + yn * yn + 1;
               const double off_ray = cc * dd - cd * cd;
               if (off_ray < inner * inner * dd) return true;  // cd > 0: the near field is in front
               if (off_ray > outer * outer * dd) return false;
               return crosses_cube(pixel_rays[pixel], cube, res);
            };
            bool free = crossed_by(u0, v0);
            if (!free) {
               // Outside the pyramid of pixel rays: nothing crosses it.
               if (cx - u_lo * cz < -side_margin[0] || -cx + u_hi * cz < -side_margin[1] ||
                   cy - v_lo * cz < -side_margin[2] || -cy + v_hi * cz < -side_margin[3])
                  continue;
               // The pixels the cube can cover: it lies within `radius` of its centre, and a point that
               // far moves the projection by at most f · radius · (1 + |X| / Z) / (Z − radius); one more
               // pixel for the rounding of the float end points.
               const double reach_z = 1.0 / (cz - radius);
               const double du = k.fx * radius * (1 + std::fabs(cx) * inv_z) * reach_z + 1;
               const double dv = k.fy * radius * (1 + std::fabs(cy) * inv_z) * reach_z + 1;
               const int ua = static_cast<int>(std::max(0.0, std::floor(u - du)));
               const int ub = static_cast<int>(std::min(width - 1.0, std::ceil(u + du)));
               const int va = static_cast<int>(std::max(0.0, std::floor(v - dv)));
               const int vb = static_cast<int>(std::min(height - 1.0, std::ceil(v + dv)));
               if (ua > ub || va > vb || rays_in(ua, ub, va, vb) == 0) continue;
               for (int pv = va; pv <= vb && !free; ++pv)
                  for (int pu = ua; pu <= ub && !free; ++pu)
                     if (pu != u0 || pv != v0) free = crossed_by(pu, pv);
            }
            if (!free) continue;
            const Key key{kx, ky, kz};
            if (volume.box.contains(key)) mark_free(volume.marks + volume.index(key));
            else {
               if (!far) far = &outside->local();
               far->push_back(pack(key));  // each near-field voxel is visited once: no duplicates
            }
         }
      }
   });
}

} // namespace gaze::mapping
