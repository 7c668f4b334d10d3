#include "core/objects/voxel_boxes.h"

#include <cstdio>
#include <utility>

namespace gaze {

namespace {

struct Box {
   std::array<int, 3> lo, hi;  // voxel index range [lo, hi)
};

/// Greedy merge of solid voxels into boxes, growing along axes[0], then axes[1], then axes[2].
std::vector<Box> merge_boxes(const VoxelGrid &grid, const std::array<int, 3> &axes) {
   const std::array<int, 3> &n = grid.counts;
   const auto index = [&](const std::array<int, 3> &p) { return grid.index(p[0], p[1], p[2]); };
   std::vector<char> used(grid.solid.size(), 0);
   const auto free_block = [&](std::array<int, 3> lo, std::array<int, 3> hi) {
      std::array<int, 3> p;
      for (p[2] = lo[2]; p[2] < hi[2]; ++p[2])
         for (p[1] = lo[1]; p[1] < hi[1]; ++p[1])
            for (p[0] = lo[0]; p[0] < hi[0]; ++p[0])
               if (!grid.solid[index(p)] || used[index(p)]) return false;
      return true;
   };
   std::vector<Box> boxes;
   std::array<int, 3> p;
   const int a0 = axes[0], a1 = axes[1], a2 = axes[2];
   for (p[a2] = 0; p[a2] < n[a2]; ++p[a2])
      for (p[a1] = 0; p[a1] < n[a1]; ++p[a1])
         for (p[a0] = 0; p[a0] < n[a0]; ++p[a0]) {
            if (!grid.solid[index(p)] || used[index(p)]) continue;
            Box box{p, {p[0] + 1, p[1] + 1, p[2] + 1}};
            for (int axis : axes) {
               for (;;) {
                  if (box.hi[axis] >= n[axis]) break;
                  std::array<int, 3> lo = box.lo, hi = box.hi;
                  lo[axis] = box.hi[axis];
                  hi[axis] = box.hi[axis] + 1;
                  if (!free_block(lo, hi)) break;
                  ++box.hi[axis];
               }
            }
            std::array<int, 3> q;
            for (q[2] = box.lo[2]; q[2] < box.hi[2]; ++q[2])
               for (q[1] = box.lo[1]; q[1] < box.hi[1]; ++q[1])
                  for (q[0] = box.lo[0]; q[0] < box.hi[0]; ++q[0]) used[index(q)] = 1;
            boxes.push_back(box);
         }
   return boxes;
}

} // namespace

std::vector<ConvexPiece> voxel_box_pieces(const VoxelGrid &grid) {
   static const std::array<std::array<int, 3>, 6> orders = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
   std::vector<Box> best;
   bool first = true;
   for (const auto &order : orders) {
      std::vector<Box> boxes = merge_boxes(grid, order);
      if (first || boxes.size() < best.size()) best = std::move(boxes);
      first = false;
   }
   std::vector<ConvexPiece> pieces;
   pieces.reserve(best.size());
   for (size_t b = 0; b < best.size(); ++b) {
      Eigen::Vector3d lo, hi;
      for (int k = 0; k < 3; ++k) {
         lo[k] = grid.origin[k] + best[b].lo[k] * grid.cell[k];
         hi[k] = grid.origin[k] + best[b].hi[k] * grid.cell[k];
      }
      char name[32];
      std::snprintf(name, sizeof name, "voxel_%02zu", b);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = (lo + hi) / 2;
      pieces.push_back(box_piece(name, (hi - lo) / 2, pose));
   }
   return pieces;
}

} // namespace gaze
