#pragma once
/// @file plugin_call.h
/// @brief Calls into plugin code with C++ exceptions contained: a plugin that lets one escape its C
/// functions is reported as a fault instead of unwinding through the host.

#include "core/common/error.h"

#include <gaze/version.h>

#include <exception>
#include <string>

namespace gaze {

/// @brief Runs `call` (a call into a plugin); an exception escaping it becomes GAZE_ERROR_PLUGIN_FAULT
/// naming `who` and `what`.
template <class Call>
auto call_plugin(const std::string &who, const char *what, Call &&call) -> decltype(call()) {
   try {
      return call();
   } catch (const std::exception &e) {
      fail(GAZE_ERROR_PLUGIN_FAULT, who + ": " + what + " threw a C++ exception across the C ABI (" + e.what() +
                                        "); plugin functions must not throw: use the noexcept trampolines of plugins/sdk");
   } catch (...) {
      fail(GAZE_ERROR_PLUGIN_FAULT, who + ": " + what +
                                        " threw a C++ exception across the C ABI; plugin functions must not throw: "
                                        "use the noexcept trampolines of plugins/sdk");
   }
}

/// @brief "0.1.0".
inline std::string version_text(const gaze_version_t &v) {
   return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch);
}

} // namespace gaze
