#pragma once
/// @file scan_volume.h
/// @brief Internal to DenseIntegrator: OctoMap keys, key boxes, and the per-scan mark volume (one state
/// byte per voxel) with its pyramid of summaries over aligned cubes.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gaze::mapping {

constexpr int kKeyOffset = 32768;           ///< OctoMap's tree_max_val at depth 16
constexpr int kKeyCount = 2 * kKeyOffset;   ///< keys per axis
/// @brief Pyramid levels above the voxels: the mark volume is aligned to cubes of 2^kTopLevel voxels,
/// which are octree nodes five levels above the leaves (8 cm at 2.5 mm).
constexpr int kTopLevel = 5;
constexpr int kAlign = 1 << kTopLevel;

/// @brief A voxel's state in the current scan; a pyramid cell's summary of the voxels below it.
constexpr uint8_t kUntouched = 0, kFree = 1, kOccupied = 2, kMixed = 3;

using Key = std::array<int, 3>;

/// @brief OctoMap's coordToKeyChecked (floor(coordinate · resolution_factor) + 32768, in double),
/// without its undefined float-to-int conversion for coordinates far outside the map.
inline bool checked_key(double inverse_resolution, double coordinate, int &key) {
   const double scaled = std::floor(inverse_resolution * coordinate);
   if (!(scaled >= -kKeyOffset && scaled < kKeyOffset)) return false;
   key = static_cast<int>(scaled) + kKeyOffset;
   return true;
}
inline bool checked_key(double inverse_resolution, const std::array<float, 3> &p, Key &key) {
   return checked_key(inverse_resolution, p[0], key[0]) && checked_key(inverse_resolution, p[1], key[1]) &&
          checked_key(inverse_resolution, p[2], key[2]);
}

/// @brief A key packed into 48 bits, ordered z, y, x.
inline uint64_t pack(const Key &k) {
   return static_cast<uint64_t>(k[0]) | static_cast<uint64_t>(k[1]) << 16 | static_cast<uint64_t>(k[2]) << 32;
}

/// @brief Marks are written by several threads at once. A byte only goes 0 → 1 (free) in the free-space
/// passes, which start after the occupied pass (0 → 2) has finished, so relaxed byte atomics suffice.
inline uint8_t load_mark(const uint8_t *m) { return __atomic_load_n(m, __ATOMIC_RELAXED); }
inline void store_mark(uint8_t *m, uint8_t v) { __atomic_store_n(m, v, __ATOMIC_RELAXED); }
/// @brief Marks a voxel free unless it is marked already.
inline void mark_free(uint8_t *m) {
   if (load_mark(m) == kUntouched) store_mark(m, kFree);
}

/// @brief A key box [lo, lo + n) per axis.
struct KeyBox {
   Key lo{}, n{};
   uint64_t count() const { return static_cast<uint64_t>(n[0]) * n[1] * n[2]; }
   bool empty() const { return n[0] <= 0 || n[1] <= 0 || n[2] <= 0; }
   bool contains(const Key &k) const {
      return static_cast<unsigned>(k[0] - lo[0]) < static_cast<unsigned>(n[0]) &&
             static_cast<unsigned>(k[1] - lo[1]) < static_cast<unsigned>(n[1]) &&
             static_cast<unsigned>(k[2] - lo[2]) < static_cast<unsigned>(n[2]);
   }
};

/// @brief The smallest box of whole kAlign-cubes holding [lo, hi] (inclusive), within the key range.
inline KeyBox aligned_box(const Key &lo, const Key &hi) {
   KeyBox box;
   for (int a = 0; a < 3; ++a) {
      box.lo[a] = lo[a] & ~(kAlign - 1);
      const int end = (hi[a] + kAlign) & ~(kAlign - 1);
      box.n[a] = (end < kKeyCount ? end : kKeyCount) - box.lo[a];
   }
   return box;
}

inline KeyBox intersect(const KeyBox &a, const KeyBox &b) {
   KeyBox r;
   for (int i = 0; i < 3; ++i) {
      r.lo[i] = a.lo[i] > b.lo[i] ? a.lo[i] : b.lo[i];
      const int end_a = a.lo[i] + a.n[i], end_b = b.lo[i] + b.n[i];
      const int n = (end_a < end_b ? end_a : end_b) - r.lo[i];
      r.n[i] = n > 0 ? n : 0;
   }
   return r;
}

/// @brief The marks of one scan over an aligned box (x fastest), and pyramid levels 1 … kTopLevel whose
/// cells summarise aligned cubes of 2^level voxels (kMixed when the voxels differ).
struct MarkVolume {
   KeyBox box;
   uint8_t *marks = nullptr;
   const std::vector<std::vector<uint8_t>> *pyramid = nullptr;  ///< [level − 1]

   size_t index(const Key &k) const {
      return (static_cast<size_t>(k[2] - box.lo[2]) * box.n[1] + static_cast<size_t>(k[1] - box.lo[1])) * box.n[0] +
             static_cast<size_t>(k[0] - box.lo[0]);
   }
   /// @brief The summary of the aligned cube of 2^level voxels with corner `base`, level ≤ kTopLevel.
   uint8_t cell(int level, const Key &base) const {
      if (!box.contains(base)) return kUntouched;
      if (level == 0) return marks[index(base)];
      const int nx = box.n[0] >> level, ny = box.n[1] >> level;
      const size_t i = (static_cast<size_t>((base[2] - box.lo[2]) >> level) * ny + ((base[1] - box.lo[1]) >> level)) * nx +
                       ((base[0] - box.lo[0]) >> level);
      return (*pyramid)[level - 1][i];
   }
};

/// @brief Builds the pyramid of `volume` into `levels` (kTopLevel of them) and counts the voxels
/// marked free and occupied.
void build_pyramid(const MarkVolume &volume, std::vector<std::vector<uint8_t>> &levels, uint64_t &free_voxels,
                   uint64_t &occupied_voxels);

} // namespace gaze::mapping
