#include "core/mapping/scan_volume.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace gaze::mapping {

namespace {

/// Pyramid level `level` from the level below (`below`, dimensions n_below); counts voxel states when
/// the level below is the marks.
void build_level(const uint8_t *below, const Key &n_below, uint8_t *out, uint64_t *free_count, uint64_t *occupied_count) {
   const int nx = n_below[0] / 2, ny = n_below[1] / 2, nz = n_below[2] / 2;
   const size_t row = n_below[0], slice = static_cast<size_t>(n_below[0]) * n_below[1];
   struct Counts {
      uint64_t free = 0, occupied = 0;
   };
   const Counts total = tbb::parallel_reduce(
       tbb::blocked_range<int>(0, nz), Counts{},
       [&](const tbb::blocked_range<int> &zs, Counts counts) {
          uint64_t histogram[4] = {0, 0, 0, 0};
          for (int z = zs.begin(); z != zs.end(); ++z)
             for (int y = 0; y < ny; ++y) {
                const uint8_t *r00 = below + (2 * z) * slice + (2 * y) * row;
                const uint8_t *r01 = r00 + row, *r10 = r00 + slice, *r11 = r10 + row;
                uint8_t *o = out + (static_cast<size_t>(z) * ny + y) * nx;
                for (int x = 0; x < nx; ++x) {
                   const int i = 2 * x;
                   const uint8_t v = r00[i];
                   const bool same = r00[i + 1] == v && r01[i] == v && r01[i + 1] == v && r10[i] == v && r10[i + 1] == v &&
                                     r11[i] == v && r11[i + 1] == v;
                   o[x] = same ? v : kMixed;
                   if (free_count) {
                      if (same) histogram[v] += 8;
                      else
                         for (uint8_t c : {r00[i], r00[i + 1], r01[i], r01[i + 1], r10[i], r10[i + 1], r11[i], r11[i + 1]})
                            ++histogram[c];
                   }
                }
             }
          counts.free += histogram[kFree];
          counts.occupied += histogram[kOccupied];
          return counts;
       },
       [](Counts a, const Counts &b) {
          a.free += b.free;
          a.occupied += b.occupied;
          return a;
       });
   if (free_count) *free_count = total.free;
   if (occupied_count) *occupied_count = total.occupied;
}

} // namespace

void build_pyramid(const MarkVolume &volume, std::vector<std::vector<uint8_t>> &levels, uint64_t &free_voxels,
                   uint64_t &occupied_voxels) {
   levels.resize(kTopLevel);
   Key dims = volume.box.n;
   const uint8_t *below = volume.marks;
   for (int level = 1; level <= kTopLevel; ++level) {
      std::vector<uint8_t> &cells = levels[level - 1];
      cells.resize(static_cast<size_t>(dims[0] / 2) * (dims[1] / 2) * (dims[2] / 2));
      if (level == 1) build_level(below, dims, cells.data(), &free_voxels, &occupied_voxels);
      else build_level(below, dims, cells.data(), nullptr, nullptr);
      for (int a = 0; a < 3; ++a) dims[a] /= 2;
      below = cells.data();
   }
}

} // namespace gaze::mapping
