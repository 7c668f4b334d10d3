/* gaze plugin ABI: status codes and the caller-owned message buffer. */
#ifndef GAZE_STATUS_H
#define GAZE_STATUS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Result of every fallible call. Fixed width; the named constants below are the only values. */
typedef int32_t gaze_status_t;

enum {
   GAZE_OK = 0,
   GAZE_ERROR_INVALID_ARGUMENT = 1, /**< an argument is malformed (NULL, NaN, out of range) */
   GAZE_ERROR_NOT_FOUND = 2,        /**< an id, file or key does not exist */
   GAZE_ERROR_NOT_AVAILABLE = 3,    /**< a service is not provided by this host or component */
   GAZE_ERROR_CONFIG = 4,           /**< a JSON config is malformed or names an unknown key */
   GAZE_ERROR_ABI_MISMATCH = 5,     /**< versions are incompatible */
   GAZE_ERROR_LOAD = 6,             /**< a plugin file cannot be loaded */
   GAZE_ERROR_PLUGIN_FAULT = 7,     /**< a plugin broke its contract (NaN, wrong count, exception) */
   GAZE_ERROR_IO = 8,               /**< reading or writing a file failed */
   GAZE_ERROR_STATE = 9,            /**< the object is closed or not in a state for this call */
   GAZE_ERROR_OUT_OF_MEMORY = 10,
   GAZE_ERROR_FAILED = 11,          /**< the operation ran and failed; the message says why */
   GAZE_ERROR_INTERNAL = 12         /**< a bug in gaze; please report the message */
};

/** A message buffer owned by the caller. The callee writes at most `capacity` bytes including the
 *  terminating NUL, truncating longer text; it leaves the buffer alone on success. A NULL
 *  `gaze_message_t*` or a NULL `text` means the caller wants no message. */
typedef struct gaze_message {
   char *text;
   uint32_t capacity;
} gaze_message_t;

#ifdef __cplusplus
}
#endif

#endif
