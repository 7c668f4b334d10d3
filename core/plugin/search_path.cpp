#include "core/plugin/search_path.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace gaze {

namespace {

void add_unique(std::vector<std::string> &dirs, const std::string &dir) {
   if (!dir.empty() && std::find(dirs.begin(), dirs.end(), dir) == dirs.end()) dirs.push_back(dir);
}

} // namespace

std::vector<std::string> default_plugin_directories() {
   std::vector<std::string> dirs;
   if (const char *env = std::getenv("GAZE_PLUGIN_PATH")) {
      std::string list = env;
      size_t start = 0;
      while (start <= list.size()) {
         size_t end = list.find(':', start);
         if (end == std::string::npos) end = list.size();
         add_unique(dirs, list.substr(start, end - start));
         start = end + 1;
      }
   }
   Dl_info info{};
   if (dladdr(reinterpret_cast<void *>(&default_plugin_directories), &info) && info.dli_fname) {
      std::error_code ec;
      const std::filesystem::path binary = std::filesystem::absolute(info.dli_fname, ec);
      add_unique(dirs, (binary.parent_path() / "gaze" / "plugins").string());
   }
   add_unique(dirs, GAZE_INSTALL_PLUGIN_DIR);
   return dirs;
}

} // namespace gaze
