#include "core/visibility/projection_visible_set.h"

#include "core/visibility/visibility_detail.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gaze {
namespace {

/// @brief A voxel's ray-pixel rectangle (inclusive) and centre depth.
struct Footprint {
   int col_lo, col_hi, row_lo, row_hi;
   float depth;
};

/// @brief Projects voxels of one view: a voxel centre in camera coordinates is affine in its key.
class Projector {
public:
   Projector(const RayCamera &camera, const DenseGrid &grid, const std::array<int, 3> &key_origin, ProjectionFootprint mode)
       : camera_(camera), mode_(mode), width_(static_cast<int>(camera.width())), height_(static_cast<int>(camera.height())) {
      const double res = grid.resolution();
      std::array<double, 3> centre0;
      for (int a = 0; a < 3; ++a) centre0[a] = (static_cast<double>(key_origin[a] - DenseGrid::kKeyOffset) + 0.5) * res;
      base_ = camera.to_camera(centre0);
      const auto &r = camera.rotation();  // optical → world, row-major: columns are the optical axes
      for (int a = 0; a < 3; ++a)
         for (int b = 0; b < 3; ++b) axis_[a][b] = r[3 * a + b] * res;  // world axis a, in camera coordinates
      for (int c = 0; c < 8; ++c)
         for (int b = 0; b < 3; ++b)
            corner_[c][b] = 0.5 * (((c & 1) ? axis_[0][b] : -axis_[0][b]) + ((c & 2) ? axis_[1][b] : -axis_[1][b]) +
                                   ((c & 4) ? axis_[2][b] : -axis_[2][b]));
   }

   /// @brief The voxel `offset` keys from key_origin; false when its centre is outside the frustum.
   bool footprint(const std::array<int, 3> &offset, Footprint &f) const noexcept {
      double p[3];
      for (int b = 0; b < 3; ++b)
         p[b] = base_[b] + offset[0] * axis_[0][b] + offset[1] * axis_[1][b] + offset[2] * axis_[2][b];
      if (!(p[2] > 0.0) || p[2] > camera_.max_range()) return false;
      const double u = camera_.fx() * p[0] / p[2] + camera_.cx(), v = camera_.fy() * p[1] / p[2] + camera_.cy();
      const double col = std::floor(u + 0.5), row = std::floor(v + 0.5);
      if (col < 0.0 || row < 0.0 || col >= width_ || row >= height_) return false;
      f.col_lo = f.col_hi = static_cast<int>(col);
      f.row_lo = f.row_hi = static_cast<int>(row);
      f.depth = static_cast<float>(p[2]);
      if (mode_ == ProjectionFootprint::kCentre) return true;
      double umin = std::numeric_limits<double>::infinity(), umax = -umin, vmin = umin, vmax = -umin;
      for (int c = 0; c < 8; ++c) {
         const double z = p[2] + corner_[c][2];
         if (!(z > 1e-9)) return true;  // a corner behind the camera: the voxel's own pixel only
         const double cu = camera_.fx() * (p[0] + corner_[c][0]) / z + camera_.cx();
         const double cv = camera_.fy() * (p[1] + corner_[c][1]) / z + camera_.cy();
         umin = std::min(umin, cu);
         umax = std::max(umax, cu);
         vmin = std::min(vmin, cv);
         vmax = std::max(vmax, cv);
      }
      const double c0 = std::max(0.0, std::ceil(umin)), c1 = std::min(width_ - 1.0, std::floor(umax));
      const double r0 = std::max(0.0, std::ceil(vmin)), r1 = std::min(height_ - 1.0, std::floor(vmax));
      if (c0 <= c1 && r0 <= r1) {
         f.col_lo = std::min(f.col_lo, static_cast<int>(c0));
         f.col_hi = std::max(f.col_hi, static_cast<int>(c1));
         f.row_lo = std::min(f.row_lo, static_cast<int>(r0));
         f.row_hi = std::max(f.row_hi, static_cast<int>(r1));
      }
      return true;
   }

private:
   const RayCamera &camera_;
   ProjectionFootprint mode_;
   int width_, height_;
   std::array<double, 3> base_;
   double axis_[3][3];
   double corner_[8][3];
};

/// @brief A footprint as stored between the passes; col_lo < 0 marks a voxel outside the frustum.
struct StoredFootprint {
   int16_t col_lo, col_hi, row_lo, row_hi;
   float depth;
};

void project_one(const DenseGrid &grid, const Region &region, const RayCamera &camera, const VisibilityRequest &request,
                 std::vector<StoredFootprint> &footprints, ViewVisibility &out) {
   const int width = static_cast<int>(camera.width());
   std::vector<float> zbuffer(static_cast<size_t>(camera.width()) * camera.height(), std::numeric_limits<float>::infinity());
   const Projector projector(camera, grid, region.key_lo(), request.footprint);
   const float *values = grid.data();
   const float threshold = request.occupancy_threshold_log_odds;
   footprints.resize(region.size());

   // Pass 1: every voxel's footprint; the z-buffer of the non-free ones.
   Footprint f;
   for (uint32_t id = 0; id < region.size(); ++id) {
      const VoxelKey k = region.key(id);
      const std::array<int, 3> offset{k[0] - region.key_lo()[0], k[1] - region.key_lo()[1], k[2] - region.key_lo()[2]};
      StoredFootprint &stored = footprints[id];
      if (!projector.footprint(offset, f)) {
         stored.col_lo = -1;
         continue;
      }
      stored = StoredFootprint{static_cast<int16_t>(f.col_lo), static_cast<int16_t>(f.col_hi), static_cast<int16_t>(f.row_lo),
                               static_cast<int16_t>(f.row_hi), f.depth};
      if (values[region.flat_index(id)] < threshold) continue;  // free: transparent
      for (int row = f.row_lo; row <= f.row_hi; ++row) {
         float *line = zbuffer.data() + static_cast<size_t>(row) * width;
         for (int col = f.col_lo; col <= f.col_hi; ++col) line[col] = std::min(line[col], f.depth);
      }
   }
   // Pass 2: every voxel in front of (or at) the z-buffer somewhere in its footprint.
   for (uint32_t id = 0; id < region.size(); ++id) {
      const StoredFootprint &g = footprints[id];
      if (g.col_lo < 0) continue;
      bool seen = false;
      for (int row = g.row_lo; row <= g.row_hi && !seen; ++row) {
         const float *line = zbuffer.data() + static_cast<size_t>(row) * width;
         for (int col = g.col_lo; col <= g.col_hi; ++col)
            if (g.depth <= line[col]) {
               seen = true;
               break;
            }
      }
      if (!seen) continue;
      out.voxels.push_back(detail::make_visible_voxel(grid, region.flat_index(id), request));
      ++out.class_counts[static_cast<size_t>(out.voxels.back().voxel_class)];
   }
}

} // namespace

VisibilityResult project_visible_sets(const DenseGrid &grid, const Region &region, const std::vector<RayCamera> &cameras,
                                      const VisibilityRequest &request) {
   VisibilityResult result;
   result.method = VisibilityMethod::kProjection;
   result.ray_width = request.ray_width;
   result.ray_height = request.ray_height;
   result.views.resize(cameras.size());
   tbb::parallel_for(tbb::blocked_range<size_t>(0, cameras.size()), [&](const tbb::blocked_range<size_t> &range) {
      std::vector<StoredFootprint> footprints;
      for (size_t v = range.begin(); v != range.end(); ++v)
         project_one(grid, region, cameras[v], request, footprints, result.views[v]);
   });
   return result;
}

} // namespace gaze
