#pragma once
/// @file api_error.h
/// @brief The C API's error boundary: every exception becomes a status and a thread-local message.

#include "core/common/error.h"

#include <new>
#include <string>

namespace gaze::api {

/// @brief Sets the message gaze_last_error() returns on this thread.
void set_last_error(const std::string &message) noexcept;
/// @brief The last message set on this thread ("" when none); a successful call does not clear it.
const char *last_error() noexcept;

/// @brief Runs `body`; returns GAZE_OK or the status of what it threw, with the message recorded.
template <class Body>
gaze_status_t guarded(Body &&body) noexcept {
   try {
      body();
      return GAZE_OK;
   } catch (const Error &e) {
      set_last_error(e.what());
      return e.status();
   } catch (const std::bad_alloc &) {
      set_last_error("out of memory");
      return GAZE_ERROR_OUT_OF_MEMORY;
   } catch (const std::exception &e) {
      set_last_error(std::string("internal error: ") + e.what());
      return GAZE_ERROR_INTERNAL;
   } catch (...) {
      set_last_error("internal error: unknown exception");
      return GAZE_ERROR_INTERNAL;
   }
}

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `name` when `pointer` is NULL.
inline void require(const void *pointer, const char *name) {
   if (!pointer) fail(GAZE_ERROR_INVALID_ARGUMENT, std::string(name) + " is NULL");
}

} // namespace gaze::api
