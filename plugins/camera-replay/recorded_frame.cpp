#include "plugins/camera-replay/recorded_frame.h"

#include "core/common/error.h"
#include "core/io/point_cloud_file.h"
#include "plugins/camera-replay/png16_reader.h"
#include "plugins/camera-replay/pose_distance.h"

#include <gaze/sdk/plugin.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gaze::camera_replay {

namespace {

using gaze::sdk::Error;

/// The whole file; `name` (the frame's key and the path) starts every message.
std::string read_bytes(const std::string &path, const std::string &name) {
   std::error_code ec;
   if (!std::filesystem::exists(path, ec)) throw Error(GAZE_ERROR_NOT_FOUND, name + ": no such file");
   if (!std::filesystem::is_regular_file(path, ec)) throw Error(GAZE_ERROR_IO, name + ": not a regular file");
   std::ifstream in(path, std::ios::binary);
   if (!in.is_open()) throw Error(GAZE_ERROR_IO, name + ": cannot be opened");
   std::ostringstream bytes;
   bytes << in.rdbuf();
   if (in.bad()) throw Error(GAZE_ERROR_IO, name + ": read error");
   return bytes.str();
}

std::string pixel_name(std::size_t i, std::uint32_t width) {
   return "pixel (row " + std::to_string(i / width) + ", column " + std::to_string(i % width) + ")";
}

/// A depth image from `bytes`, checked: no negative or infinite value (the host refuses negative
/// depths from a camera; an infinite one is no measurement a sensor makes).
void check_depths(const std::vector<float> &depth, std::uint32_t width, const std::string &name) {
   for (std::size_t i = 0; i < depth.size(); ++i)
      if (depth[i] < 0 || std::isinf(depth[i])) {
         std::ostringstream os;
         os << name << ": " << pixel_name(i, width) << " has depth " << depth[i] << ": must be >= 0 (0 = invalid) or NaN";
         throw Error(GAZE_ERROR_IO, os.str());
      }
}

void read_png(const FrameEntry &entry, const gaze_intrinsics_t &k, const std::string &name, RecordedFrame &frame) {
   const Grey16Image image = decode_grey16_png(read_bytes(entry.path, name), name, kMaxImageSide);
   if (image.width != k.width || image.height != k.height)
      throw Error(GAZE_ERROR_IO, name + ": the image is " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                                    ", the session's intrinsics say " + std::to_string(k.width) + " x " + std::to_string(k.height));
   frame.depth.resize(image.pixels.size());
   for (std::size_t i = 0; i < image.pixels.size(); ++i)
      frame.depth[i] = static_cast<float>(image.pixels[i] * entry.depth_scale);
}

void read_raw(const FrameEntry &entry, const gaze_intrinsics_t &k, const std::string &name, RecordedFrame &frame) {
   const std::string bytes = read_bytes(entry.path, name);
   const std::size_t pixels = static_cast<std::size_t>(k.width) * k.height;
   if (bytes.size() != pixels * sizeof(float))
      throw Error(GAZE_ERROR_IO, name + ": " + std::to_string(bytes.size()) + " bytes, expected " + std::to_string(k.width) + " x " +
                                    std::to_string(k.height) + " float32 = " + std::to_string(pixels * sizeof(float)) +
                                    (bytes.size() < pixels * sizeof(float) ? " (truncated)" : ""));
   frame.depth.resize(pixels);
   for (std::size_t i = 0; i < pixels; ++i) {
      unsigned char b[4];
      std::memcpy(b, bytes.data() + 4 * i, 4);
      const std::uint32_t word = static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
                                 static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
      std::memcpy(&frame.depth[i], &word, 4);
   }
   check_depths(frame.depth, k.width, name);
}

void read_pcd(const FrameEntry &entry, const std::string &label, const std::string &name, RecordedFrame &frame) {
   io::PcdReadResult read;
   std::error_code ec;
   if (!std::filesystem::exists(entry.path, ec)) throw Error(GAZE_ERROR_NOT_FOUND, name + ": no such file");
   try {
      read = io::load_pcd(entry.path);
   } catch (const gaze::Error &e) {
      throw Error(e.status(), label + ": " + e.what());  // core/io's message starts with the path
   }
   if (entry.has_pose) {
      const PoseDistance d = pose_distance(entry.pose, read.cloud.viewpoint);
      if (!(d.position <= kViewpointTolerance && d.angle <= kViewpointTolerance)) {
         std::ostringstream os;
         os << name << ": the file's VIEWPOINT is " << d.position << " m and " << d.angle
            << " rad from the frame's pose (at most 1e-5 each); leave out \"pose\" to take the VIEWPOINT";
         throw Error(GAZE_ERROR_IO, os.str());
      }
      frame.pose = entry.pose;
   } else {
      frame.pose = read.cloud.viewpoint;
   }
   frame.is_cloud = true;
   frame.points = std::move(read.cloud.xyz);
   frame.valid = read.cloud.size() - read.non_finite_points;
}

} // namespace

RecordedFrame read_recorded_frame(const FrameEntry &entry, const gaze_intrinsics_t &intrinsics, const std::string &where) {
   const std::string label = where + "." + storage_key(entry.storage);
   const std::string name = label + " " + entry.path;
   RecordedFrame frame;
   frame.pose = entry.pose;
   switch (entry.storage) {
   case FrameStorage::depth_png: read_png(entry, intrinsics, name, frame); break;
   case FrameStorage::depth_raw: read_raw(entry, intrinsics, name, frame); break;
   case FrameStorage::cloud_pcd: read_pcd(entry, label, name, frame); return frame;
   }
   for (float z : frame.depth) frame.valid += z > 0;
   return frame;
}

} // namespace gaze::camera_replay
