#pragma once
/// @file plugin_host.h
/// @brief The registry of loaded plugins and their components; creates component instances by id.

#include "core/common/log.h"
#include "core/plugin/component_instance.h"
#include "core/plugin/plugin_file.h"

#include <memory>
#include <string>
#include <vector>

namespace gaze {

/// @brief One component a loaded plugin offers.
struct ComponentRecord {
   const gaze_component_descriptor_t *descriptor;
   const PluginFile *plugin;
   std::string features;     ///< space-separated
   std::string params_json;  ///< JSON array, see params_as_json
};

/// @brief Loads plugin files and directories, keeps them loaded until destroyed, refuses duplicates.
///
/// A plugin file is loaded and initialised once per process however many hosts use it: hosts share
/// it, and its `deinit` runs when the last one lets go (the entry's "called once" contract). Load
/// and create from one thread at a time across the hosts of a process ([main-thread] in the ABI).
class PluginHost {
public:
   explicit PluginHost(std::shared_ptr<Logger> logger = std::make_shared<Logger>());
   /// @brief Unloads every plugin, newest first. Instances must already be destroyed.
   ~PluginHost();
   PluginHost(const PluginHost &) = delete;
   PluginHost &operator=(const PluginHost &) = delete;

   /// @brief Loads the plugin file `path`, or each `*.so` in the directory `path` (sorted by name).
   /// Returns the number of components added. A file already loaded is skipped. Every refusal is
   /// collected; after the rest of a directory has loaded, throws the first refusal's status with
   /// all the messages.
   size_t load(const std::string &path);

   /// @brief Loads every existing directory of `directories`, skipping missing ones. A refusal in
   /// one directory does not stop the others; afterwards the refusals are thrown together as in load().
   size_t load_directories(const std::vector<std::string> &directories);

   const std::vector<ComponentRecord> &components() const noexcept { return components_; }
   /// @brief The component `id`, or nullptr.
   const ComponentRecord *find(const std::string &id) const noexcept;

   /// @brief Validates `config_json` against the component's params and creates it. Throws
   /// GAZE_ERROR_NOT_FOUND for an unknown id (naming the ids that exist) and GAZE_ERROR_CONFIG for a bad config.
   std::unique_ptr<ComponentInstance> create(const std::string &id, const char *config_json) const;

   Logger &logger() noexcept { return *logger_; }
   std::shared_ptr<Logger> shared_logger() const noexcept { return logger_; }

private:
   size_t load_file(const std::string &path);

   std::shared_ptr<Logger> logger_;
   std::vector<std::shared_ptr<const PluginFile>> plugins_;
   std::vector<ComponentRecord> components_;
};

} // namespace gaze
