/* gaze plugin ABI: the version stamp every root struct starts with. */
#ifndef GAZE_VERSION_H
#define GAZE_VERSION_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** The ABI version a plugin or host was compiled against. While major is 0, a host accepts only an
 *  exact major.minor match; from 1 on, the same major and a minor no newer than the host's. */
typedef struct gaze_version {
   uint32_t major;
   uint32_t minor;
   uint32_t patch;
} gaze_version_t;

#define GAZE_ABI_VERSION_MAJOR 0
#define GAZE_ABI_VERSION_MINOR 2
#define GAZE_ABI_VERSION_PATCH 0

/** Initialiser for the version field of every root struct. */
#define GAZE_ABI_VERSION_INIT \
   { (uint32_t)GAZE_ABI_VERSION_MAJOR, (uint32_t)GAZE_ABI_VERSION_MINOR, (uint32_t)GAZE_ABI_VERSION_PATCH }

/** Whether a struct stamped with `v` may be used by code compiled against this header. */
static inline int gaze_version_is_compatible(gaze_version_t v) {
   if (v.major != (uint32_t)GAZE_ABI_VERSION_MAJOR) return 0;
   if (v.major == 0) return v.minor == (uint32_t)GAZE_ABI_VERSION_MINOR;
   return v.minor <= (uint32_t)GAZE_ABI_VERSION_MINOR;
}

#ifdef __cplusplus
}
#endif

#endif
