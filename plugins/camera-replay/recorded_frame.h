#pragma once
/// @file recorded_frame.h
/// @brief The data of one session frame, read from its file and checked against the session.

#include "plugins/camera-replay/session.h"

#include <gaze/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace gaze::camera_replay {

/// @brief One frame as the camera serves it.
struct RecordedFrame {
   gaze_pose_t pose{};          ///< optical frame → world
   bool is_cloud = false;
   std::vector<float> depth;    ///< depth frames: width × height metres, row-major, 0 or NaN invalid
   std::vector<float> points;   ///< clouds: x y z per point, world frame (non-finite points kept: sensor data)
   std::size_t valid = 0;       ///< depth pixels > 0 or finite points
};

/// @brief Largest accepted deviation, metres or radians, between a cloud_pcd frame's `pose` and
/// its file's VIEWPOINT (PCL writes VIEWPOINT with 6 significant digits).
constexpr double kViewpointTolerance = 1e-5;

/// @brief Reads `entry`'s file. Throws gaze::sdk::Error naming the file (and `where`, the frame's key
/// path in session.json): GAZE_ERROR_NOT_FOUND for a missing file; GAZE_ERROR_IO for a PNG that is
/// not 16-bit greyscale of the session's size, a raw file whose size is not width × height × 4
/// bytes, a negative or infinite depth, a malformed PCD (core/io's reader), a PCD VIEWPOINT that
/// differs from the frame's pose.
RecordedFrame read_recorded_frame(const FrameEntry &entry, const gaze_intrinsics_t &intrinsics, const std::string &where);

} // namespace gaze::camera_replay
