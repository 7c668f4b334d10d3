#include "core/plugin/shared_library.h"

#include "core/common/error.h"

#include <dlfcn.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstring>

namespace gaze {

bool is_elf_file(const std::string &path) {
   FILE *file = std::fopen(path.c_str(), "rb");
   if (!file) return false;
   unsigned char magic[4] = {0, 0, 0, 0};
   const size_t n = std::fread(magic, 1, 4, file);
   std::fclose(file);
   return n == 4 && magic[0] == 0x7f && magic[1] == 'E' && magic[2] == 'L' && magic[3] == 'F';
}

SharedLibrary::SharedLibrary(const std::string &path) : path_(path) {
   struct stat info {};
   if (::stat(path.c_str(), &info) != 0)
      fail(GAZE_ERROR_NOT_FOUND, "plugin " + path + ": no such file; check the path or GAZE_PLUGIN_PATH");
   if (!S_ISREG(info.st_mode))
      fail(GAZE_ERROR_LOAD, "plugin " + path + ": not a regular file");
   if (!is_elf_file(path))
      fail(GAZE_ERROR_LOAD, "plugin " + path +
                                ": not a shared object (no ELF header); a plugin is a .so built with "
                                "gaze_add_plugin() or `-shared`");
   dlerror();
   // RTLD_NOW: an undefined symbol is refused here, not found later in the middle of a trial.
   // dlopen searches the library path for a name without a slash; a plugin path always names a file,
   // the one stat() found above.
   const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
   handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
   if (!handle_) {
      const char *raw = dlerror();
      const std::string reason = raw ? raw : "unknown dlopen error";
      if (reason.find("undefined symbol") != std::string::npos)
         fail(GAZE_ERROR_LOAD, "plugin " + path + " has undefined symbols (" + reason +
                                   "); link it against every library it uses (build with -Wl,--no-undefined "
                                   "to see this at link time)");
      if (reason.find("wrong ELF class") != std::string::npos || reason.find("invalid ELF header") != std::string::npos)
         fail(GAZE_ERROR_LOAD, "plugin " + path + " is not a shared object for this machine (" + reason + ")");
      fail(GAZE_ERROR_LOAD, "plugin " + path + " cannot be loaded: " + reason);
   }
}

SharedLibrary::~SharedLibrary() {
   if (handle_) dlclose(handle_);
}

void *SharedLibrary::symbol(const char *name) const noexcept {
   dlerror();
   return dlsym(handle_, name);
}

} // namespace gaze
