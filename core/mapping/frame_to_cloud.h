#pragma once
/// @file frame_to_cloud.h
/// @brief A depth frame or a point cloud as one scan: world-frame end points and the sensor origin.

#include <gaze/types.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace gaze {

/// @brief The pinhole camera a scan was taken with, and which pixel gave which point.
/// @note With it, the integrator finds the free voxels in front of the nearest end point by projecting
/// each voxel into the image instead of tracing every ray through them (docs/mapping.md). It must
/// describe the scan's points as scan_from_depth_frame made them: reset it after editing the points.
struct ScanCamera {
   gaze_intrinsics_t intrinsics{};
   std::array<double, 9> rotation{};        ///< optical frame → world, row-major
   std::vector<int32_t> point_of_pixel;     ///< per pixel (row-major): index into Scan::points, or −1
};

/// @brief One scan in the world frame: finite ray end points and the origin all rays start from.
/// @note Coordinates are floats, as OctoMap's point3d, so that the same scan given to OctoMap and to
/// the DenseIntegrator describes the same rays to the last bit.
struct Scan {
   std::array<float, 3> origin{};               ///< sensor origin (the camera's optical centre)
   std::vector<std::array<float, 3>> points;    ///< ray end points, all finite (from a depth frame: in 8 × 8 pixel tiles)
   uint64_t dropped = 0;                        ///< invalid pixels or non-finite points left out
   std::optional<ScanCamera> camera;            ///< set by scan_from_depth_frame; optional otherwise
};

/// @brief Back-projects a depth frame into the world frame (pinhole, optical frame z forward).
/// Pixels with depth 0, NaN, or outside [min_range, max_range] are left out and counted in `dropped`;
/// the origin is the camera position.
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT naming the field when the intrinsics, the pose, the depth
/// pointer or the row stride is unusable.
Scan scan_from_depth_frame(const gaze_depth_frame_t &frame);

/// @brief Copies a world-frame point cloud; non-finite points are left out and counted in `dropped`.
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT when cloud.sensor_origin is not finite, or positions or
/// stride is unusable (NULL positions with a non-zero count, stride below 3 floats).
Scan scan_from_cloud(const gaze_cloud_t &cloud);

} // namespace gaze
