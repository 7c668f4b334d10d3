#include "capi/src/api_error.h"

namespace gaze::api {

namespace {
thread_local std::string t_last_error;
}

void set_last_error(const std::string &message) noexcept {
   try {
      t_last_error = message;
   } catch (...) {
      t_last_error.clear();
   }
}

const char *last_error() noexcept { return t_last_error.c_str(); }

} // namespace gaze::api
