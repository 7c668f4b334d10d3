#pragma once
/// @file raw_plugin.h
/// @brief A plugin file opened without the host's checks, so a check can look at exactly the part
/// the host would refuse and say what is wrong with it.

#include "core/plugin/shared_library.h"

#include <gaze/entry.h>
#include <gaze/factory.h>

#include <memory>
#include <string>
#include <vector>

namespace gaze::validator {

/// @brief dlopen'd (through the host's SharedLibrary, RTLD_NOW | RTLD_LOCAL) with its entry found and
/// its ABI stamp checked; calls deinit on destruction when init succeeded.
class RawPlugin {
public:
   /// @brief Skips the running check when the file does not open, lacks the entry symbol or is
   /// stamped with another ABI: the entry's layout is then unknown, and `loads` reports why.
   explicit RawPlugin(const std::string &path);
   ~RawPlugin();
   RawPlugin(const RawPlugin &) = delete;
   RawPlugin &operator=(const RawPlugin &) = delete;

   const std::string &path() const noexcept { return path_; }
   /// @brief "plugin <path>", how messages name it.
   std::string who() const { return "plugin " + path_; }
   const gaze_plugin_entry_t &entry() const noexcept { return *entry_; }

   /// @brief Calls the entry's init once; skips the check when init is NULL or fails (the plugin is
   /// then unloaded without going further, as the host does).
   void init();

   /// @brief init, then the factory GAZE_PLUGIN_FACTORY_ID; skips the check when there is none or
   /// one of its functions is NULL (`entry-functions` and `factory-consistency` report those).
   const gaze_plugin_factory_t &factory();

private:
   std::string path_;
   std::unique_ptr<SharedLibrary> library_;
   const gaze_plugin_entry_t *entry_ = nullptr;
   bool initialised_ = false;
};

} // namespace gaze::validator
