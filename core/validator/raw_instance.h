#pragma once
/// @file raw_instance.h
/// @brief A component created straight through the plugin's factory, with a strict host table and
/// none of the host's repairs, so a check sees exactly what the plugin does.

#include "core/validator/strict_host.h"

#include <gaze/factory.h>

#include <memory>
#include <string>

namespace gaze::validator {

/// @brief Calls create_component (with `config_json`, the effective config as the host would pass
/// it) and checks the instance it returns; destroys it on destruction.
class RawInstance {
public:
   /// @brief Fails the running check when create_component fails, returns no instance, writes the
   /// message buffer although it succeeded, or returns an instance with a wrong stamp, descriptor or
   /// NULL function.
   RawInstance(const gaze_plugin_factory_t &factory, const gaze_component_descriptor_t &descriptor,
               const std::string &config_json);
   ~RawInstance();
   RawInstance(const RawInstance &) = delete;
   RawInstance &operator=(const RawInstance &) = delete;

   /// @brief "component <id>", how messages name it.
   const std::string &who() const noexcept { return who_; }
   const gaze_component_t &component() const noexcept { return *component_; }
   const StrictHost &host() const noexcept { return *host_; }

   /// @brief Calls init; fails the check when it fails.
   void init();
   /// @brief get_interface(`interface_id`).
   const void *get_interface(const char *interface_id) const;
   /// @brief Destroys the instance now, then fails the check if the strict host saw a misuse.
   void destroy();

private:
   void destroy_instance();

   std::string who_;
   std::unique_ptr<StrictHost> host_;
   const gaze_component_t *component_ = nullptr;
};

} // namespace gaze::validator
