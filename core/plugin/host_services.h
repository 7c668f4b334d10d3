#pragma once
/// @file host_services.h
/// @brief The host table (gaze_host_t) each component instance receives, and the services behind it.

#include "core/common/log.h"

#include <gaze/host.h>

#include <memory>
#include <string>

namespace gaze {

/// @brief What a component's host table points back to: who it is, where its logs go.
struct HostInstanceData {
   std::string source;                 ///< the component id, the log source
   std::shared_ptr<const Logger> logger;
};

/// @brief A gaze_host_t for one instance; `data` must outlive the table.
gaze_host_t make_host_table(HostInstanceData *data) noexcept;

/// @brief The table of service `id`, or nullptr; what gaze_host_t::get_extension answers.
const void *host_extension(const char *id) noexcept;

} // namespace gaze
