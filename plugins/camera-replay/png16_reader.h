#pragma once
/// @file png16_reader.h
/// @brief Decodes a 16-bit greyscale PNG held in memory with libpng, whose errors never leave it
/// as a long jump or a C++ exception through C frames: they come back as gaze::sdk::Error.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gaze::camera_replay {

/// @brief A decoded 16-bit greyscale image.
struct Grey16Image {
   std::uint32_t width = 0, height = 0;
   std::vector<std::uint16_t> pixels; ///< row-major, width × height
};

/// @brief Decodes `bytes` (borrowed for the call); `name` is used in messages. Throws
/// gaze::sdk::Error GAZE_ERROR_IO "<name>: <problem>" for anything but a whole, valid 16-bit
/// greyscale PNG (bad signature, truncated data, bad CRC, a colour type or bit depth other than
/// greyscale 16, a side beyond `max_side`). Interlaced images are accepted.
Grey16Image decode_grey16_png(std::string_view bytes, const std::string &name, std::uint32_t max_side);

} // namespace gaze::camera_replay
