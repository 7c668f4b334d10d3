/* gaze plugin ABI: the host table a component receives, and how it asks for host services. */
#ifndef GAZE_HOST_H
#define GAZE_HOST_H

#include "version.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The host as a component sees it. The host hands every component instance a table of its own;
 *  it stays valid until the instance's `destroy` returns. Components must not write to it. */
typedef struct gaze_host {
   gaze_version_t abi_version;  /**< first, as in every root struct */
   void *host_data;             /**< reserved for the host; components leave it alone */
   const char *name;            /**< e.g. "gaze" or "gaze-validate" */
   const char *vendor;
   const char *version;         /**< the host program's version string */

   /** Returns the host service `extension_id` (e.g. GAZE_HOST_LOG_ID), or NULL when the host lacks
    *  it. The returned table is owned by the host and valid as long as `host`.
    *  [thread-safe] */
   const void *(*get_extension)(const struct gaze_host *host, const char *extension_id);
} gaze_host_t;

#ifdef __cplusplus
}
#endif

#endif
