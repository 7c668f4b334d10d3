#pragma once
/// @file shared_library.h
/// @brief A shared object opened with dlopen(RTLD_NOW | RTLD_LOCAL), with errors that say what to fix.

#include <string>

namespace gaze {

/// @brief Owns one dlopen handle; closes it on destruction.
class SharedLibrary {
public:
   /// @brief Opens `path`. Throws GAZE_ERROR_NOT_FOUND for a missing file and GAZE_ERROR_LOAD for a
   /// file that is not a shared object or has undefined symbols, each naming the file and the fix.
   explicit SharedLibrary(const std::string &path);
   ~SharedLibrary();
   SharedLibrary(const SharedLibrary &) = delete;
   SharedLibrary &operator=(const SharedLibrary &) = delete;

   /// @brief The address of `name`, or nullptr when the library does not export it.
   void *symbol(const char *name) const noexcept;
   const std::string &path() const noexcept { return path_; }

private:
   std::string path_;
   void *handle_ = nullptr;
};

/// @brief Whether `path` starts with the ELF magic bytes.
bool is_elf_file(const std::string &path);

} // namespace gaze
