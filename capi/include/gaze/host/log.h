/* gaze plugin ABI: host service "gaze.host.log/1", log messages attributed to the component. */
#ifndef GAZE_HOST_LOG_H
#define GAZE_HOST_LOG_H

#include "../host.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GAZE_HOST_LOG_ID "gaze.host.log/1"

typedef int32_t gaze_log_severity_t;
enum {
   GAZE_LOG_DEBUG = 0,
   GAZE_LOG_INFO = 1,
   GAZE_LOG_WARNING = 2,
   GAZE_LOG_ERROR = 3
};

typedef struct gaze_host_log {
   /** Records `message` (NUL-terminated UTF-8, copied before return) from the component that owns
    *  `host`. Never fails.
    *  [thread-safe] */
   void (*log)(const gaze_host_t *host, gaze_log_severity_t severity, const char *message);
} gaze_host_log_t;

#ifdef __cplusplus
}
#endif

#endif
