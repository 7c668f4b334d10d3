#include "plugins/camera-replay/replay_session.h"

#include "core/common/carmine.h"

#include <gaze/sdk/plugin.hpp>

#include <sstream>

namespace gaze::camera_replay {

ReplaySession::ReplaySession() : intrinsics_(carmine_intrinsics()) {}

ReplaySession::ReplaySession(const std::string &path) {
   SessionIndex index = load_session_index(path);
   index_path_ = index.index_path;
   intrinsics_ = index.intrinsics;
   entries_ = std::move(index.frames);
   frames_.reserve(entries_.size());
   for (std::size_t i = 0; i < entries_.size(); ++i) {
      frames_.push_back(read_recorded_frame(entries_[i], intrinsics_, index_path_ + ": frames[" + std::to_string(i) + "]"));
      poses_.push_back(frames_.back().pose);
   }
}

const RecordedFrame &ReplaySession::frame_at(const gaze_pose_t &pose, const PoseTolerance &tolerance) const {
   std::ostringstream os;
   os.precision(9);
   os << "no recorded frame within " << tolerance.position << " m and " << tolerance.angle
      << " rad of camera_pose (position " << pose.position.x << " " << pose.position.y << " " << pose.position.z
      << ", orientation " << pose.orientation.x << " " << pose.orientation.y << " " << pose.orientation.z << " "
      << pose.orientation.w << ")";
   if (frames_.empty()) {
      os << ": the session has no frames" << (index_path_.empty() ? " (no \"session\" configured)" : " (" + index_path_ + ")");
      throw gaze::sdk::Error(GAZE_ERROR_NOT_FOUND, os.str());
   }
   const PoseMatch match = nearest_pose(poses_, pose, tolerance);
   if (match.within) return frames_[match.index];
   const FrameEntry &entry = entries_[match.index];
   const gaze_pose_t &near = poses_[match.index];
   os << "; the nearest is frames[" << match.index << "]";
   if (entry.view) os << " (view " << *entry.view << ")";
   os << ", " << entry.file << ", " << match.distance.position << " m and " << match.distance.angle
      << " rad away, recorded at position " << near.position.x << " " << near.position.y << " " << near.position.z
      << ", orientation " << near.orientation.x << " " << near.orientation.y << " " << near.orientation.z << " "
      << near.orientation.w << " (" << index_path_ << ")";
   throw gaze::sdk::Error(GAZE_ERROR_NOT_FOUND, os.str());
}

} // namespace gaze::camera_replay
