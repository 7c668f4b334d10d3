#pragma once
/// @file search_path.h
/// @brief Where plugins are looked for by default.

#include <string>
#include <vector>

namespace gaze {

/// @brief GAZE_PLUGIN_PATH (colon-separated), then `<dir of the binary holding the core>/gaze/plugins`
/// (libgaze.so's directory: the build tree and an install look alike), then the install's plugin dir.
/// Duplicates removed, order kept.
std::vector<std::string> default_plugin_directories();

} // namespace gaze
