#pragma once
/// @file near_field.h
/// @brief Internal to DenseIntegrator: the free voxels in front of a depth camera's nearest end point,
/// found by projecting voxels into the image instead of tracing every ray through them.
///
/// Depth is measured along the camera's optical axis a from the origin o. Let Z0 be the smallest depth
/// of any ray's free end and D = resolution · (|a_x| + |a_y| + |a_z|) the depth extent of one voxel.
/// Every voxel then falls in one of three sets, and each set is handled exactly:
/// - min depth ≤ z_near (around the origin): each ray is traced from the origin up to depth z_near + D,
///   beyond which it cannot be in such a voxel;
/// - max depth ≥ Z0: each ray is traced from depth Z0 − D to its end, before which it cannot be in such
///   a voxel;
/// - in between (the near field): no ray ends there, so a voxel is free iff some ray crosses it; the
///   voxel's centre is projected to the nearest pixel, and that pixel's ray (or, failing it, the rays of
///   the pixels its corners span) is intersected with the voxel's cube.
/// The traced rays skip the near field: about 70 % of the steps of a tabletop view at 0.5 m.
/// @note A ray crossing a voxel's interior is what the DDA visits; the two can differ only for rays
/// passing within rounding error of a voxel's edge or corner.

#include "core/mapping/frame_to_cloud.h"
#include "core/mapping/scan_volume.h"
#include "core/mapping/voxel_traversal.h"

#include <tbb/enumerable_thread_specific.h>

#include <array>
#include <cmath>
#include <vector>

namespace gaze::mapping {

/// @brief Where the near field lies along the optical axis; inactive when it would be empty.
/// plan_near_field sets the axis and the voxel extent; set_far then bounds it by the scan's ray ends.
struct NearField {
   bool active = false;
   double axis[3] = {0, 0, 0};  ///< the optical axis a, world frame, unit
   double z_near = 0;           ///< voxels with min depth ≤ z_near are traced from the origin
   double z_far = 0;            ///< Z0
   double extent = 0;           ///< D

   /// @brief Depth of a ray's end (its direction's component along a).
   double depth(const Ray &ray) const { return depth(ray.direction); }
   double depth(const double offset[3]) const { return axis[0] * offset[0] + axis[1] * offset[1] + axis[2] * offset[2]; }

   /// @brief Bounds the near field by Z0, the smallest depth of a ray's free end (each computed with
   /// depth()), and activates it when it is deep enough to be worth it.
   void set_far(double smallest_end_depth, double resolution) {
      z_far = smallest_end_depth;
      active = std::isfinite(z_far) && extent > 0 && (z_far - extent) - (z_near + extent) > 4 * resolution;
   }
   /// @brief The ray parameter up to which the ray is traced from the origin.
   double t_origin_part(const Ray &ray) const { return (z_near + extent) / depth(ray); }
   /// @brief The ray parameter from which the ray is traced to its end.
   double t_end_part(const Ray &ray) const { return (z_far - extent) / depth(ray); }
};

/// @brief The optical axis and voxel extent of the camera's near field (inactive until set_far), or an
/// inactive plan when the camera does not describe its scan's pixels.
NearField plan_near_field(const ScanCamera &camera, double resolution);

/// @brief Per-pixel buffers of carve_near_field, kept across scans (a multi-megabyte allocation per
/// call can cost more than the carving: it may make malloc consolidate every small block freed since).
struct NearFieldBuffers {
   struct PixelRay {
      double inverse[3];  ///< 1 / (end − origin) of the pixel's ray; NaN when the pixel has none
   };
   std::vector<PixelRay> rays;
   std::vector<uint8_t> has_ray;
   std::vector<uint32_t> with_ray;   ///< summed-area table of has_ray, (width + 1) × (height + 1)
   std::vector<double> pixel_x, pixel_y;
};

/// @brief Inputs of carve_near_field.
struct NearFieldScan {
   const ScanCamera *camera;
   const double *origin;                         ///< the origin, as the rays use it
   const std::array<float, 3> *ends;             ///< per point: its ray's free end
   const uint8_t *usable;                        ///< per point: nonzero when its ray is integrated
   size_t point_count;
   double resolution;
};

/// @brief Marks free (0 → 1) every near-field voxel inside `reach` that a ray crosses: in `volume` when
/// it holds the voxel, else appended (packed) to `outside` (which may then not be null).
/// @note Writes plain bytes: run it while no other pass writes the marks.
void carve_near_field(const NearField &near, const NearFieldScan &scan, const KeyBox &reach, const MarkVolume &volume,
                      tbb::enumerable_thread_specific<std::vector<uint64_t>> *outside, NearFieldBuffers &buffers);

} // namespace gaze::mapping
