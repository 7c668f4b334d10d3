#pragma once
/// @file component_instance.h
/// @brief A live component created from a plugin: its instance, its host table, its checked interface.

#include "core/plugin/host_services.h"

#include <gaze/component.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <mutex>
#include <string>

namespace gaze {

class PluginFile;

/// @brief Creates, initialises and finally destroys one component; hands out its kind's interface.
class ComponentInstance {
public:
   /// @brief Creates `descriptor`'s component from `plugin` with the already-validated `config`.
   /// Throws gaze::Error with the plugin's message when create or init fails, and
   /// GAZE_ERROR_PLUGIN_FAULT when it breaks the ABI (NULL instance, wrong descriptor, missing interface).
   ComponentInstance(const PluginFile &plugin, const gaze_component_descriptor_t &descriptor,
                     nlohmann::json config, std::shared_ptr<const Logger> logger);
   ~ComponentInstance();
   ComponentInstance(const ComponentInstance &) = delete;
   ComponentInstance &operator=(const ComponentInstance &) = delete;

   const gaze_component_descriptor_t &descriptor() const noexcept { return descriptor_; }
   const std::string &id() const noexcept { return host_data_.source; }
   const std::string &plugin_path() const noexcept;
   /// @brief The effective config (defaults filled in) as JSON text.
   const std::string &config_json() const noexcept { return config_json_; }
   const gaze_component_t &component() const noexcept { return *component_; }
   /// @brief The kind's interface table, checked at creation to have every function set.
   const void *kind_interface() const noexcept { return interface_; }
   /// @brief Whether the descriptor lists `feature`.
   bool has_feature(const char *feature) const noexcept;
   /// @brief Held during calls into a component that is not "reentrant", so one thread calls at a time.
   std::unique_lock<std::mutex> call_guard() const;
   std::shared_ptr<const Logger> logger() const noexcept { return host_data_.logger; }

private:
   const PluginFile &plugin_;
   const gaze_component_descriptor_t &descriptor_;
   HostInstanceData host_data_;
   gaze_host_t host_;
   std::string config_json_;
   const gaze_component_t *component_ = nullptr;
   const void *interface_ = nullptr;
   bool reentrant_ = false;
   mutable std::mutex call_mutex_;
};

/// @brief Throws GAZE_ERROR_PLUGIN_FAULT naming `who` when the interface table of `kind` has a NULL function.
void check_interface_table(gaze_component_kind_t kind, const void *table, const std::string &who);

} // namespace gaze
