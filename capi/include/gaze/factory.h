/* gaze plugin ABI: the plugin factory, which lists components and creates them. */
#ifndef GAZE_FACTORY_H
#define GAZE_FACTORY_H

#include "component.h"
#include "host.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GAZE_PLUGIN_FACTORY_ID "gaze.plugin-factory/1"

typedef struct gaze_plugin_factory {
   /** Number of components this plugin offers. [thread-safe] */
   uint32_t (*get_component_count)(const struct gaze_plugin_factory *factory);

   /** Descriptor `index` (< count), or NULL for an index out of range. Owned by the plugin.
    *  [thread-safe] */
   const gaze_component_descriptor_t *(*get_component_descriptor)(
      const struct gaze_plugin_factory *factory, uint32_t index);

   /** Creates component `component_id` with `config_json`, a JSON object. The gaze host checks it
    *  against the descriptor's params first and passes every param, defaults filled in; other hosts
    *  (the validator's raw checks) may pass "{}" or malformed text, which the component must refuse
    *  or complete without crashing. `host` is the instance's own host
    *  table, valid until the component's destroy. On GAZE_OK `*component` receives the new
    *  instance; on failure it is left NULL and `message` says why (unknown id: GAZE_ERROR_NOT_FOUND;
    *  bad config: GAZE_ERROR_CONFIG naming the key).
    *  [main-thread] */
   gaze_status_t (*create_component)(const struct gaze_plugin_factory *factory,
                                     const gaze_host_t *host, const char *component_id,
                                     const char *config_json, const gaze_component_t **component,
                                     gaze_message_t *message);
} gaze_plugin_factory_t;

#ifdef __cplusplus
}
#endif

#endif
