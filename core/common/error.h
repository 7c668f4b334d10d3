#pragma once
/// @file error.h
/// @brief The exception the core throws, carrying a gaze status code; turned into a status at the C API.

#include <gaze/status.h>

#include <stdexcept>
#include <string>

namespace gaze {

/// @brief A failure with the status code the C API reports and a message naming what is wrong.
class Error : public std::runtime_error {
public:
   Error(gaze_status_t status, const std::string &message) : std::runtime_error(message), status_(status) {}
   /// @brief The status code the C API returns for this failure.
   gaze_status_t status() const noexcept { return status_; }

private:
   gaze_status_t status_;
};

/// @brief Throws gaze::Error; a function so call sites stay one line.
[[noreturn]] inline void fail(gaze_status_t status, const std::string &message) { throw Error(status, message); }

/// @brief `status` if it is one of the ABI's error codes, else GAZE_ERROR_PLUGIN_FAULT: a plugin's
/// status is passed on only when it means something to the caller.
inline gaze_status_t known_error(gaze_status_t status) noexcept {
   return status >= GAZE_ERROR_INVALID_ARGUMENT && status <= GAZE_ERROR_INTERNAL ? status : GAZE_ERROR_PLUGIN_FAULT;
}

/// @brief The constant's name, "GAZE_ERROR_CONFIG".
inline const char *status_name(gaze_status_t status) noexcept {
   switch (status) {
   case GAZE_OK: return "GAZE_OK";
   case GAZE_ERROR_INVALID_ARGUMENT: return "GAZE_ERROR_INVALID_ARGUMENT";
   case GAZE_ERROR_NOT_FOUND: return "GAZE_ERROR_NOT_FOUND";
   case GAZE_ERROR_NOT_AVAILABLE: return "GAZE_ERROR_NOT_AVAILABLE";
   case GAZE_ERROR_CONFIG: return "GAZE_ERROR_CONFIG";
   case GAZE_ERROR_ABI_MISMATCH: return "GAZE_ERROR_ABI_MISMATCH";
   case GAZE_ERROR_LOAD: return "GAZE_ERROR_LOAD";
   case GAZE_ERROR_PLUGIN_FAULT: return "GAZE_ERROR_PLUGIN_FAULT";
   case GAZE_ERROR_IO: return "GAZE_ERROR_IO";
   case GAZE_ERROR_STATE: return "GAZE_ERROR_STATE";
   case GAZE_ERROR_OUT_OF_MEMORY: return "GAZE_ERROR_OUT_OF_MEMORY";
   case GAZE_ERROR_FAILED: return "GAZE_ERROR_FAILED";
   case GAZE_ERROR_INTERNAL: return "GAZE_ERROR_INTERNAL";
   default: return "GAZE_ERROR_UNKNOWN";
   }
}

} // namespace gaze
