#pragma once
/// @file session_writer.h
/// @brief Writes gaze.session/1 folders for the replay tests: session.json, 16-bit PNGs (a minimal
/// encoder over zlib, so the tests can also write the broken ones), raw float32 and PCD frames.

#include "core/io/point_cloud_file.h"

#include <gaze/types.h>

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace gaze::camera_replay::test {

inline void write_file(const std::filesystem::path &path, const std::string &bytes) {
   std::ofstream out(path, std::ios::binary | std::ios::trunc);
   out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline void put_u32_be(std::string &out, uint32_t v) {
   for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xff));
}

inline std::string png_chunk(const char *kind, const std::string &body) {
   std::string chunk;
   put_u32_be(chunk, static_cast<uint32_t>(body.size()));
   const std::string typed = std::string(kind, 4) + body;
   chunk += typed;
   put_u32_be(chunk, static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef *>(typed.data()), static_cast<uInt>(typed.size()))));
   return chunk;
}

/// A greyscale PNG of `bit_depth` 8 or 16 (samples big-endian), filter 0 on every row.
inline std::string grey_png(uint32_t width, uint32_t height, const std::vector<uint16_t> &samples, int bit_depth = 16) {
   std::string ihdr;
   put_u32_be(ihdr, width);
   put_u32_be(ihdr, height);
   ihdr += std::string{static_cast<char>(bit_depth), 0, 0, 0, 0};
   std::string raw;
   for (uint32_t r = 0; r < height; ++r) {
      raw.push_back(0);
      for (uint32_t c = 0; c < width; ++c) {
         const uint16_t v = samples[r * width + c];
         if (bit_depth == 16) raw.push_back(static_cast<char>(v >> 8));
         raw.push_back(static_cast<char>(v & 0xff));
      }
   }
   std::vector<Bytef> packed(compressBound(static_cast<uLong>(raw.size())));
   uLongf size = static_cast<uLongf>(packed.size());
   compress(packed.data(), &size, reinterpret_cast<const Bytef *>(raw.data()), static_cast<uLong>(raw.size()));
   return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) +
          png_chunk("IDAT", std::string(reinterpret_cast<const char *>(packed.data()), size)) + png_chunk("IEND", "");
}

/// Little-endian float32 values.
inline std::string raw_depth(const std::vector<float> &depth) {
   std::string bytes;
   for (float z : depth) {
      uint32_t word;
      std::memcpy(&word, &z, 4);
      for (int s = 0; s < 32; s += 8) bytes.push_back(static_cast<char>((word >> s) & 0xff));
   }
   return bytes;
}

inline nlohmann::json pose_json(const gaze_pose_t &p) {
   return {{"position", {p.position.x, p.position.y, p.position.z}},
           {"orientation", {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w}}};
}

inline nlohmann::json intrinsics_json(const gaze_intrinsics_t &k) {
   return {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx},
           {"cy", k.cy}, {"min_range", k.min_range}, {"max_range", k.max_range}};
}

/// A fresh folder under the system's temporary directory, removed with the object.
class SessionFolder {
public:
   explicit SessionFolder(const std::string &name)
       : path_(std::filesystem::temp_directory_path() / ("gaze_replay_" + name + "_" + std::to_string(::getpid()))) {
      std::filesystem::remove_all(path_);
      std::filesystem::create_directories(path_);
   }
   ~SessionFolder() {
      std::error_code ec;
      std::filesystem::remove_all(path_, ec);
   }
   SessionFolder(const SessionFolder &) = delete;
   SessionFolder &operator=(const SessionFolder &) = delete;

   const std::filesystem::path &path() const { return path_; }
   std::string str() const { return path_.string(); }
   void write(const std::string &name, const std::string &bytes) const { write_file(path_ / name, bytes); }
   void write_index(const nlohmann::json &index) const { write("session.json", index.dump(2)); }

private:
   std::filesystem::path path_;
};

} // namespace gaze::camera_replay::test
