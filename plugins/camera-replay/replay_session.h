#pragma once
/// @file replay_session.h
/// @brief A whole recorded session in memory: the index read, every frame file read and checked,
/// and the lookup of the frame recorded at a requested pose.

#include "plugins/camera-replay/pose_distance.h"
#include "plugins/camera-replay/recorded_frame.h"
#include "plugins/camera-replay/session.h"

#include <string>
#include <vector>

namespace gaze::camera_replay {

class ReplaySession {
public:
   /// @brief An empty session: no frames, the Carmine's intrinsics (what the component has without
   /// a `session` config).
   ReplaySession();

   /// @brief Reads `path` (a session folder or its session.json) and every frame it lists, so a bad
   /// file is refused now, not in the middle of a run. Throws as load_session_index() and
   /// read_recorded_frame().
   explicit ReplaySession(const std::string &path);

   const gaze_intrinsics_t &intrinsics() const noexcept { return intrinsics_; }
   const std::vector<RecordedFrame> &frames() const noexcept { return frames_; }
   const std::vector<FrameEntry> &entries() const noexcept { return entries_; }
   const std::string &index_path() const noexcept { return index_path_; }

   /// @brief The frame recorded at `pose` within `tolerance`, the nearest when several are.
   /// Throws gaze::sdk::Error GAZE_ERROR_NOT_FOUND naming the nearest frame (its index, view and
   /// file) and its distance and angle, or saying that the session has no frames.
   const RecordedFrame &frame_at(const gaze_pose_t &pose, const PoseTolerance &tolerance) const;

private:
   std::string index_path_;
   gaze_intrinsics_t intrinsics_{};
   std::vector<FrameEntry> entries_;
   std::vector<RecordedFrame> frames_;
   std::vector<gaze_pose_t> poses_;
};

} // namespace gaze::camera_replay
