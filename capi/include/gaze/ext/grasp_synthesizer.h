/* gaze plugin ABI: interface "gaze.grasp-synthesizer/1", plans ranked grasps on the object cloud Γ. */
#ifndef GAZE_EXT_GRASP_SYNTHESIZER_H
#define GAZE_EXT_GRASP_SYNTHESIZER_H

#include "../component.h"
#include "../host/world.h"
#include "../types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GAZE_GRASP_SYNTHESIZER_ID "gaze.grasp-synthesizer/1"

typedef struct gaze_grasp_query {
   const gaze_world_ref_t *world;  /**< the map and Γ, through the host's world queries; or NULL */
   const gaze_cloud_t *cloud;      /**< Γ with normals (and curvatures); NULL: ask the host's world */
   uint32_t max_grasps;            /**< push at most this many; 0 means the component's default */
   uint32_t reserved;
   uint64_t seed;
   double time_limit;              /**< seconds of wall time; ≤ 0 means the component's default */
} gaze_grasp_query_t;

/** Receives grasps best first. The host copies each grasp before `push` returns. A status other
 *  than GAZE_OK asks the synthesizer to stop and return it. [instance-thread] */
typedef struct gaze_grasp_sink {
   void *context;
   gaze_status_t (*push)(const struct gaze_grasp_sink *sink, const gaze_grasp_t *grasp);
} gaze_grasp_sink_t;

typedef struct gaze_grasp_synthesizer {
   /** Plans grasps for `query` and pushes them, ranked best first, to `sink`. Finding no grasp is a
    *  normal result: GAZE_OK with no push.
    *  [instance-thread]; [thread-safe] when the descriptor lists "reentrant" */
   gaze_status_t (*plan)(const gaze_component_t *component, const gaze_grasp_query_t *query,
                         const gaze_grasp_sink_t *sink, gaze_message_t *message);
} gaze_grasp_synthesizer_t;

#ifdef __cplusplus
}
#endif

#endif
