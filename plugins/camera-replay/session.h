#pragma once
/// @file session.h
/// @brief The `gaze.session/1` index (`session.json`): the intrinsics and, per frame, the pose it was
/// recorded from and the file holding its data. Parsing checks every key; the frame files are read
/// by recorded_frame.h. Format: docs/file-formats.md, "Sessions"; docs/replay.md.

#include <gaze/types.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gaze::camera_replay {

/// @brief The format string a session.json must carry under "format".
constexpr const char *kSessionFormat = "gaze.session/1";

/// @brief Largest accepted image side, pixels (bounds what a lying index can make us allocate).
constexpr std::uint32_t kMaxImageSide = 16384;

/// @brief How one frame's data is stored.
enum class FrameStorage {
   depth_png, ///< 16-bit greyscale PNG, `depth_scale` metres per unit, 0 = invalid
   depth_raw, ///< width × height little-endian float32 metres, row-major
   cloud_pcd, ///< a PCD cloud in the world frame whose VIEWPOINT is the camera pose
};

/// @brief "depth_png", "depth_raw" or "cloud_pcd": the frame key naming the file.
const char *storage_key(FrameStorage storage) noexcept;

/// @brief One entry of `frames`.
struct FrameEntry {
   /// @brief Optical frame → world, as written (|q| within 1e-3 of 1). For a PCD frame without
   /// a `pose` key this is filled from the file's VIEWPOINT when the frame is read.
   gaze_pose_t pose{};
   bool has_pose = false;               ///< false only for a PCD frame whose pose comes from its VIEWPOINT
   std::optional<std::uint32_t> view;   ///< the candidate view's index, when the recorder knew it
   std::optional<std::uint64_t> seed;   ///< the noise seed of a simulated recording (informational)
   FrameStorage storage = FrameStorage::depth_raw;
   std::string file;                    ///< the path as written in session.json
   std::string path;                    ///< resolved against the session folder
   double depth_scale = 0.0;            ///< depth_png only: metres per unit
};

/// @brief A parsed session.json.
struct SessionIndex {
   std::string index_path;              ///< the session.json read
   std::string folder;                  ///< its directory: relative frame paths start here
   gaze_intrinsics_t intrinsics{};
   std::vector<FrameEntry> frames;
};

/// @brief `path` names a session folder or its session.json; returns the session.json path.
std::string session_index_path(const std::string &path);

/// @brief Parses the text of a session.json; `index_path` is used in messages and to resolve frame
/// files. Throws gaze::sdk::Error GAZE_ERROR_IO "<index_path>: <key path>: <problem>" for malformed
/// JSON, a wrong format string, unknown keys, a missing or mistyped key, bad intrinsics, a
/// non-finite pose or a quaternion further than 1e-3 from unit length, a frame with none or several
/// of depth_png / depth_raw / cloud_pcd, a depth_scale that is not positive and finite.
SessionIndex parse_session_index(const std::string &text, const std::string &index_path);

/// @brief Reads and parses the session.json of `path` (a folder or the file). Throws
/// GAZE_ERROR_NOT_FOUND naming the file when it does not exist, else as parse_session_index().
SessionIndex load_session_index(const std::string &path);

} // namespace gaze::camera_replay
