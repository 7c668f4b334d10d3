#pragma once
/// @file dense_integrator.h
/// @brief Integrates a scan into the occupancy map Λ: the OctoMap of record and its dense mirror.

#include "core/mapping/dense_grid.h"
#include "core/mapping/frame_to_cloud.h"
#include "core/mapping/sensor_model.h"

#include <octomap/OcTree.h>

#include <cstdint>
#include <memory>

namespace gaze {

/// @brief What one DenseIntegrator::integrate call did.
struct IntegrationStats {
   uint64_t rays = 0;                  ///< end points integrated
   uint64_t truncated_rays = 0;        ///< of those, longer than max_range: free up to max_range, no hit
   uint64_t dropped = 0;               ///< scan.dropped + points not finite or outside the map's key range
   uint64_t free_voxels = 0;           ///< voxels updated with a miss (each at most once per scan)
   uint64_t occupied_voxels = 0;       ///< voxels updated with a hit (a hit wins over a miss)
   uint64_t voxels_outside_volume = 0; ///< of those, updated through the slow path (see DenseIntegrator)
   uint64_t scan_volume_voxels = 0;    ///< size of the per-scan mark volume
   bool near_field = false;            ///< the voxels in front of the nearest end were found by projection
};

/// @brief Tuning of DenseIntegrator; the defaults suit a tabletop at 2.5 mm.
struct DenseIntegratorOptions {
   /// @brief Largest per-scan mark volume (one byte per voxel). A scan whose rays span more is marked
   /// in the dense box (and the origin, when that fits) only, and the rest of its rays go through a
   /// slower sorted-key path with the same result.
   uint64_t max_scan_volume_voxels = uint64_t{1} << 27;
   /// @brief For scans with a camera (Scan::camera): find the free voxels in front of the nearest ray end
   /// by projecting them into the image rather than tracing every ray through them (near_field.h).
   bool near_field = true;
};

/// @brief Updates the OctoMap of record and the dense grid from scans, with OctoMap's ray semantics.
///
/// Per scan, exactly as OcTree::insertPointCloud(points, origin, max_range, lazy_eval, discretize=false):
/// every voxel a ray passes from the origin's voxel up to (not including) its end point's voxel is free;
/// every end point's voxel is occupied, and occupied wins; each voxel is updated at most once; a ray
/// longer than max_range marks free space up to the point at max_range (its voxel excluded) and no hit;
/// a ray whose end lies outside the map's key range is ignored. Updates are OctoMap's (updated_log_odds).
///
/// The tree receives every update, inside and outside the dense box, so it holds what insertPointCloud
/// would have produced; the dense grid receives the updates of the voxels inside its box, so that at any
/// time every voxel of the grid equals tree.search(key) (NaN for no node) exactly.
///
/// How: the voxels a scan touches are marked in a per-scan byte volume over the rays' key box (hits
/// first, then free space, so a hit wins and every voxel is updated once), in parallel over rays; then
/// the marks are applied to the dense grid (parallel) and to the tree (one thread, one descent per
/// touched node, see octree_writer.h). For a scan with a camera (Scan::camera), the free voxels in front
/// of the nearest ray end are found by projecting them into the image (near_field.h), which gives the
/// same voxels as tracing, and the rays are traced only near the origin and beyond that depth.
///
/// @note The traversal is our own 3D DDA (double precision, stops exactly at the end voxel); OctoMap's
/// computeRayKeys differs from it on a few voxels per frame where a ray passes within rounding error of
/// a voxel edge or corner. docs/mapping.md gives the measured difference (about 0.001 %).
/// @note [single-writer] One integrate call at a time, and nobody else writing the tree or the grid
/// meanwhile; integrate is parallel inside (oneTBB) and writes the tree from one thread.
class DenseIntegrator {
public:
   /// @brief Binds the map; sets the tree's sensor model to `model` (hit, miss, clamping, threshold).
   /// @throws Error GAZE_ERROR_INVALID_ARGUMENT when the model is unusable, the tree and the grid have
   /// different resolutions, or the grid lies outside the tree's key range.
   DenseIntegrator(DenseGrid &grid, octomap::OcTree &tree, const MappingSensorModel &model,
                   const DenseIntegratorOptions &options = {});
   ~DenseIntegrator();
   DenseIntegrator(const DenseIntegrator &) = delete;
   DenseIntegrator &operator=(const DenseIntegrator &) = delete;

   /// @brief Integrates one scan (Λ ← Λ + L(s | o) for every voxel the scan observes; Eqs. 8–9).
   /// An empty scan is valid and changes nothing. The first call allocates the mark volume (reused).
   /// @throws Error GAZE_ERROR_INVALID_ARGUMENT when scan.origin is not finite or lies outside the map.
   IntegrationStats integrate(const Scan &scan);

   const MappingSensorModel &model() const noexcept { return model_; }

private:
   DenseGrid &grid_;
   octomap::OcTree &tree_;
   MappingSensorModel model_;
   DenseIntegratorOptions options_;
   float hit_ = 0, miss_ = 0, clamp_min_ = 0, clamp_max_ = 0;

   struct Scratch;                    // per-scan buffers, kept across scans (dense_integrator.cpp)
   std::unique_ptr<Scratch> scratch_;
};

} // namespace gaze
