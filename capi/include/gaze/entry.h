/* gaze plugin ABI: the one symbol a plugin exports. */
#ifndef GAZE_ENTRY_H
#define GAZE_ENTRY_H

#include "status.h"
#include "version.h"

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#define GAZE_PLUGIN_EXPORT __declspec(dllexport)
#else
#define GAZE_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

/** The root of a plugin. A plugin exports exactly one data symbol of this type, named
 *  `gaze_plugin_entry`, and hides everything else. */
typedef struct gaze_plugin_entry {
   gaze_version_t abi_version; /**< GAZE_ABI_VERSION_INIT */

   /** Called once per process after loading, before anything else (the gaze host shares one loaded
    *  plugin file among all its contexts). `plugin_path` is the file's path, valid
    *  during the call. Returns GAZE_OK, or an error with `message` filled; the host then unloads
    *  the plugin without calling deinit.
    *  [main-thread] */
   gaze_status_t (*init)(const char *plugin_path, gaze_message_t *message);

   /** Called once before unloading, after every component was destroyed.
    *  [main-thread] */
   void (*deinit)(void);

   /** Returns the factory `factory_id` (GAZE_PLUGIN_FACTORY_ID), owned by the plugin and valid
    *  until deinit, or NULL for an id the plugin does not know.
    *  [thread-safe] */
   const void *(*get_factory)(const char *factory_id);
} gaze_plugin_entry_t;

#define GAZE_PLUGIN_ENTRY_SYMBOL "gaze_plugin_entry"

/** The declaration every plugin defines exactly once. */
GAZE_PLUGIN_EXPORT extern const gaze_plugin_entry_t gaze_plugin_entry;

#ifdef __cplusplus
}
#endif

#endif
