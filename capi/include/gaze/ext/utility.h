/* gaze plugin ABI: interface "gaze.utility/1", a view utility u(ξ) over a candidate view set. */
#ifndef GAZE_EXT_UTILITY_H
#define GAZE_EXT_UTILITY_H

#include "../component.h"
#include "../host/world.h"
#include "../types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GAZE_UTILITY_ID "gaze.utility/1"

/** What a utility scores. Everything is borrowed from the caller for the duration of `evaluate`. */
typedef struct gaze_utility_query {
   const gaze_world_ref_t *world;   /**< for the host's world queries; NULL when there is no world */
   const gaze_view_t *views;        /**< the candidate set Ξ, every view is scored */
   uint32_t view_count;
   uint32_t visited_count;
   const uint32_t *visited;         /**< V: positions in `views`, in visiting order; NULL when 0 */
   const gaze_grasp_t *grasp;       /**< τ with its contacts C and link normals F_τ; or NULL */
   const double *contact_quality;   /**< z_i (Eq. 3), `grasp->contact_count` entries; or NULL: compute from V */
   gaze_intrinsics_t intrinsics;    /**< the camera whose frustum the views use */
   uint64_t seed;                   /**< for any random choice; same seed, same scores */
} gaze_utility_query_t;

typedef struct gaze_utility {
   /** Writes one finite score per view into `scores` (caller-owned, `score_capacity` ≥
    *  `query->view_count` entries) and sets `*score_count` to `query->view_count`. Higher is
    *  better. The host checks the count and that every score is finite.
    *  [instance-thread]; [thread-safe] when the descriptor lists "reentrant" */
   gaze_status_t (*evaluate)(const gaze_component_t *component, const gaze_utility_query_t *query,
                             double *scores, uint32_t score_capacity, uint32_t *score_count,
                             gaze_message_t *message);
} gaze_utility_t;

#ifdef __cplusplus
}
#endif

#endif
