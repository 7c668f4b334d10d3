#pragma once
/// @file plugin_file.h
/// @brief One loaded plugin file: its entry checked, initialised, its factory and descriptors validated.

#include "core/plugin/shared_library.h"

#include <gaze/entry.h>
#include <gaze/factory.h>

#include <memory>
#include <string>
#include <vector>

namespace gaze {

/// @brief A plugin that passed every load check. Calls the entry's deinit and unloads on destruction.
class PluginFile {
public:
   /// @brief Loads and checks `path`; throws gaze::Error naming the file and the fix for every refusal
   /// (not a shared object, no entry symbol, ABI mismatch, NULL function, init failing, bad descriptor).
   explicit PluginFile(const std::string &path);
   ~PluginFile();
   PluginFile(const PluginFile &) = delete;
   PluginFile &operator=(const PluginFile &) = delete;

   const std::string &path() const noexcept { return library_.path(); }
   const gaze_plugin_entry_t &entry() const noexcept { return *entry_; }
   const gaze_plugin_factory_t &factory() const noexcept { return *factory_; }
   const std::vector<const gaze_component_descriptor_t *> &descriptors() const noexcept { return descriptors_; }

private:
   void check_entry();
   void load_descriptors();

   SharedLibrary library_;
   const gaze_plugin_entry_t *entry_ = nullptr;
   const gaze_plugin_factory_t *factory_ = nullptr;
   std::vector<const gaze_component_descriptor_t *> descriptors_;
};

/// @brief Throws GAZE_ERROR_PLUGIN_FAULT naming `plugin_path` when a descriptor breaks the ABI's rules
/// (version, kind, reverse-DNS id, required strings, features list, params).
void check_descriptor(const gaze_component_descriptor_t *descriptor, const std::string &plugin_path, uint32_t index);

/// @brief "utility", "grasp-synthesizer", "camera", "robot" or "invalid".
const char *kind_name(gaze_component_kind_t kind) noexcept;

/// @brief The interface id a component of `kind` must provide ("gaze.utility/1"), or nullptr.
const char *kind_interface_id(gaze_component_kind_t kind) noexcept;

} // namespace gaze
