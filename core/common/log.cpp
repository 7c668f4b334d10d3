#include "core/common/log.h"

#include <cstdio>

namespace gaze {

void Logger::set_destination(Callback callback, void *user_data, gaze_log_severity_t min_severity) {
   std::lock_guard<std::mutex> lock(mutex_);
   callback_ = callback;
   user_data_ = user_data;
   min_severity_ = min_severity;
}

void Logger::log(gaze_log_severity_t severity, const std::string &source, const std::string &message) const {
   std::lock_guard<std::mutex> lock(mutex_);
   if (severity < min_severity_) return;
   if (callback_) {
      callback_(user_data_, severity, source.c_str(), message.c_str());
      return;
   }
   std::fprintf(stderr, "gaze [%s] %s: %s\n", severity_name(severity), source.c_str(), message.c_str());
}

const char *severity_name(gaze_log_severity_t severity) noexcept {
   switch (severity) {
   case GAZE_LOG_DEBUG: return "debug";
   case GAZE_LOG_INFO: return "info";
   case GAZE_LOG_WARNING: return "warning";
   case GAZE_LOG_ERROR: return "error";
   default: return "log";
   }
}

} // namespace gaze
