#pragma once
/// @file log.h
/// @brief Where the host's and the plugins' log messages go: a callback or standard error.

#include <gaze/host/log.h>

#include <mutex>
#include <string>

namespace gaze {

/// @brief A log destination shared by a context and its plugins. [thread-safe]
class Logger {
public:
   using Callback = void (*)(void *user_data, gaze_log_severity_t severity, const char *source,
                             const char *message);

   /// @brief Routes messages to `callback`, or with NULL to stderr for severity ≥ `min_severity`.
   void set_destination(Callback callback, void *user_data, gaze_log_severity_t min_severity);

   /// @brief Emits one message from `source` (a component id or "gaze").
   void log(gaze_log_severity_t severity, const std::string &source, const std::string &message) const;

private:
   mutable std::mutex mutex_;
   Callback callback_ = nullptr;
   void *user_data_ = nullptr;
   gaze_log_severity_t min_severity_ = GAZE_LOG_WARNING;
};

/// @brief "debug", "info", "warning", "error".
const char *severity_name(gaze_log_severity_t severity) noexcept;

} // namespace gaze
