/* gaze plugin ABI: component descriptors and instances. */
#ifndef GAZE_COMPONENT_H
#define GAZE_COMPONENT_H

#include "status.h"
#include "version.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef int32_t gaze_component_kind_t;
enum {
   GAZE_KIND_UTILITY = 1,            /**< scores candidate views: interface GAZE_UTILITY_ID */
   GAZE_KIND_GRASP_SYNTHESIZER = 2,  /**< plans grasps on Γ: GAZE_GRASP_SYNTHESIZER_ID */
   GAZE_KIND_CAMERA = 3,             /**< captures depth frames: GAZE_CAMERA_ID */
   GAZE_KIND_ROBOT = 4               /**< reaches poses and executes grasps: GAZE_ROBOT_ID */
};

/* Feature strings a descriptor may list. */
#define GAZE_FEATURE_DETERMINISTIC "deterministic" /**< same inputs and seed → same outputs */
#define GAZE_FEATURE_REENTRANT "reentrant" /**< the kind's interface may be called from several threads at once */

typedef int32_t gaze_param_type_t;
enum {
   GAZE_PARAM_NUMBER = 0,   /**< JSON number within [min_value, max_value] */
   GAZE_PARAM_INTEGER = 1,  /**< JSON integer within [min_value, max_value] */
   GAZE_PARAM_BOOLEAN = 2,
   GAZE_PARAM_STRING = 3,   /**< one of `choices` when that is not NULL */
   GAZE_PARAM_JSON = 4      /**< any JSON value; the component validates it */
};

/** One key of a component's JSON config. The host validates a config against these before
 *  `create_component` sees it: an unknown key, a wrong type or a value out of range is refused with
 *  a message naming the key. */
typedef struct gaze_param_descriptor {
   const char *name;
   gaze_param_type_t type;
   const char *default_json;    /**< the value used when the key is absent, as JSON text */
   double min_value, max_value; /**< for NUMBER and INTEGER */
   const char *const *choices;  /**< for STRING: NULL-terminated list, or NULL for any string */
   const char *description;
} gaze_param_descriptor_t;

/** Describes one component a factory can create. Owned by the plugin, valid from `init` of the
 *  entry until `deinit`. The host refuses a plugin whose descriptor breaks these rules: version
 *  compatible; a known kind; `id` reverse-DNS in lower case (labels of [a-z0-9_-], at least two);
 *  `name` and `version` non-empty; `description` not NULL; `vendor` may be NULL; `features`
 *  NULL-terminated within 64 entries; params well-formed (named, unique, defaults that fit). */
typedef struct gaze_component_descriptor {
   gaze_version_t abi_version;
   gaze_component_kind_t kind;
   const char *id;          /**< reverse-DNS, unique across all loaded plugins: "gaze.utility.random" */
   const char *name;        /**< for people: "Random view utility" */
   const char *vendor;
   const char *version;     /**< the component's own version, "1.0.0"; recorded with every result */
   const char *description; /**< one sentence */
   const char *const *features; /**< NULL-terminated; never NULL itself */
   const gaze_param_descriptor_t *params;
   uint32_t param_count;
} gaze_component_descriptor_t;

/** A live component. Created by the factory, owned by the host until it calls `destroy`. */
typedef struct gaze_component {
   gaze_version_t abi_version;
   const gaze_component_descriptor_t *descriptor; /**< one of the factory's descriptors */
   void *component_data;                          /**< reserved for the component */

   /** Finishes setting up after creation; may use the host's services. Called once, before any
    *  other function. On failure the host calls `destroy` next.
    *  [main-thread] */
   gaze_status_t (*init)(const struct gaze_component *component, gaze_message_t *message);

   /** Frees the component. `component` is invalid afterwards.
    *  [main-thread] */
   void (*destroy)(const struct gaze_component *component);

   /** Returns the interface table `interface_id` (e.g. GAZE_UTILITY_ID), owned by the component and
    *  valid until `destroy`, or NULL when the component does not implement it.
    *  [thread-safe] */
   const void *(*get_interface)(const struct gaze_component *component, const char *interface_id);
} gaze_component_t;

#ifdef __cplusplus
}
#endif

#endif
