#include "core/visibility/naive_visible_set.h"

#include "core/common/error.h"
#include "core/visibility/ray_camera.h"
#include "core/visibility/visibility_detail.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>

namespace gaze {

VisibilityResult naive_visible_sets(const octomap::OcTree &tree, const DenseGrid &grid, const Region &region,
                                    const gaze_intrinsics_t &intrinsics, const std::vector<gaze_pose_t> &views,
                                    const VisibilityRequest &request) {
   if (std::fabs(tree.getResolution() - grid.resolution()) > 1e-12 * grid.resolution())
      fail(GAZE_ERROR_INVALID_ARGUMENT, "naive visibility: tree resolution " + std::to_string(tree.getResolution()) +
                                            " differs from the grid's " + std::to_string(grid.resolution()));
   const std::vector<RayCamera> cameras = detail::make_cameras(intrinsics, views, request);
   VisibilityResult result;
   result.method = VisibilityMethod::kRayTraversal;
   result.ray_width = request.ray_width;
   result.ray_height = request.ray_height;
   result.views.resize(cameras.size());

   const float threshold = request.occupancy_threshold_log_odds;
   const OutsideOccluders outside = request.outside_occluders;
   octomap::KeyRay ray;
   for (size_t v = 0; v < cameras.size(); ++v) {
      std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash> seen;
      ViewVisibility &out = result.views[v];
      for (uint32_t row = 0; row < request.ray_height; ++row)
         for (uint32_t col = 0; col < request.ray_width; ++col) {
            const RaySegment s = cameras[v].ray(col, row);
            const octomap::point3d origin(s.origin[0], s.origin[1], s.origin[2]);
            const octomap::point3d end(s.end[0], s.end[1], s.end[2]);
            if (!tree.computeRayKeys(origin, end, ray)) continue;
            ++out.rays_cast;
            const octomap::OcTreeKey key_end = tree.coordToKey(end);
            auto visit = [&](const octomap::OcTreeKey &key) {
               if (!grid.contains(key[0], key[1], key[2])) return true;  // outside the dense grid: transparent
               const octomap::OcTreeNode *node = tree.search(key);
               const bool free = node != nullptr && node->getLogOdds() < threshold;
               const bool member = region.member(key[0], key[1], key[2]) >= 0;
               if (member) seen.insert(key);
               if (free || member || outside == OutsideOccluders::kNonFree) return free;
               return outside == OutsideOccluders::kNone || node == nullptr;
            };
            bool open = true;
            for (auto it = ray.begin(); it != ray.end() && open; ++it) open = visit(*it);
            if (open) visit(key_end);
         }
      out.voxels.reserve(seen.size());
      for (const octomap::OcTreeKey &key : seen) {
         const octomap::OcTreeNode *node = tree.search(key);
         VisibleVoxel voxel;
         voxel.index = grid.index(key[0], key[1], key[2]);
         if (node == nullptr) {
            voxel.voxel_class = VisibilityClass::kUnknown;
            voxel.log_odds = request.unknown_log_odds;
         } else {
            voxel.log_odds = node->getLogOdds();
            voxel.voxel_class = voxel.log_odds < threshold ? VisibilityClass::kFree : VisibilityClass::kOccupied;
         }
         out.voxels.push_back(voxel);
         ++out.class_counts[static_cast<size_t>(voxel.voxel_class)];
      }
      std::sort(out.voxels.begin(), out.voxels.end(),
                [](const VisibleVoxel &a, const VisibleVoxel &b) { return a.index < b.index; });
   }
   return result;
}

} // namespace gaze
