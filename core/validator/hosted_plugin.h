#pragma once
/// @file hosted_plugin.h
/// @brief The plugin under test loaded through the real gaze::PluginHost, as a run loads it.

#include "core/plugin/plugin_host.h"

#include <memory>
#include <string>
#include <vector>

namespace gaze::validator {

/// @brief A PluginHost holding only the plugin under test, logging to nowhere (plugin messages
/// would otherwise interleave with the report).
class HostedPlugin {
public:
   /// @brief Skips the running check when the host refuses the plugin; `loads` reports why.
   explicit HostedPlugin(const std::string &path);

   PluginHost &host() noexcept { return *host_; }
   const std::vector<ComponentRecord> &components() const noexcept { return host_->components(); }
   /// @brief The components of `kind`, in the factory's order.
   std::vector<const ComponentRecord *> of_kind(gaze_component_kind_t kind) const;
   /// @brief The loaded plugin file, or nullptr when it offers no component.
   const PluginFile *file() const noexcept;

private:
   std::unique_ptr<PluginHost> host_;
};

/// @brief A logger that drops everything: what plugins log is not part of the verdict.
std::shared_ptr<Logger> silent_logger();

/// @brief Whether `descriptor` lists `feature`.
bool has_feature(const gaze_component_descriptor_t &descriptor, const char *feature) noexcept;

} // namespace gaze::validator
