/* gaze plugin ABI: host service "gaze.host.world/1", read-only queries of the world model.
 *
 * The world model (occupancy map Λ, object cloud Γ, hand model) lives in the host; components read
 * it through these functions and never link the map library. A world is named by the opaque
 * `gaze_world_ref_t` the host puts into each query (utility, grasp synthesizer). A host without a
 * world model, or a query whose world is NULL, answers GAZE_ERROR_NOT_AVAILABLE.
 *
 * Thread rules: all functions are [thread-safe] while the host does not change the world, and the
 * host never changes a world during a call that received it. Outputs handed to a sink are owned by
 * the host and valid only during that sink call: copy what you keep. */
#ifndef GAZE_HOST_WORLD_H
#define GAZE_HOST_WORLD_H

#include "../host.h"
#include "../status.h"
#include "../types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GAZE_HOST_WORLD_ID "gaze.host.world/1"

/** Opaque handle of a world model inside the host. */
typedef struct gaze_world_ref gaze_world_ref_t;

typedef int32_t gaze_voxel_class_t;
enum {
   GAZE_VOXEL_UNKNOWN = 0,  /**< never observed: p = 0.5 */
   GAZE_VOXEL_FREE = 1,     /**< p below the map's occupancy threshold */
   GAZE_VOXEL_OCCUPIED = 2  /**< p at or above it */
};

/** One voxel of the map, as a query reports it. */
typedef struct gaze_voxel {
   gaze_vec3_t centre;
   float log_odds;              /**< L(s | o_1:t); 0 for unknown voxels */
   gaze_voxel_class_t voxel_class;
} gaze_voxel_t;

typedef struct gaze_world_info {
   double resolution;               /**< voxel edge, metres */
   gaze_vec3_t workspace_min, workspace_max;
   gaze_vec3_t object_box_min, object_box_max; /**< padded bounding box of Γ (Λ_object); empty when Γ is */
   uint64_t object_point_count;     /**< |Γ| */
   uint32_t frames_integrated;
   uint32_t reserved;
   double log_odds_hit, log_odds_miss;          /**< L_occ, L_miss of Eq. 9 */
   double clamp_min, clamp_max;                 /**< log-odds clamping of the map */
   double occupancy_threshold;                  /**< probability */
} gaze_world_info_t;

typedef int32_t gaze_region_kind_t;
enum {
   GAZE_REGION_OBJECT_BOX = 0,  /**< Λ_object: the padded bounding box of Γ */
   GAZE_REGION_BOX = 1,         /**< the voxels inside [box_min, box_max] */
   GAZE_REGION_VOXELS = 2       /**< an explicit voxel set such as Λ_c, by centre */
};

typedef int32_t gaze_outside_occluders_t;
enum {
   GAZE_OCCLUDERS_NON_FREE = 0,  /**< SPEC.md: every non-free voxel of the map occludes, unknown included */
   GAZE_OCCLUDERS_OCCUPIED = 1,  /**< outside the region only occupied voxels occlude */
   GAZE_OCCLUDERS_NONE = 2       /**< only the region's own voxels occlude */
};

typedef int32_t gaze_visibility_method_t;
enum {
   GAZE_VISIBILITY_RAY_CAST = 0,   /**< exact 3D DDA per ray (the reference rule of SPEC.md) */
   GAZE_VISIBILITY_PROJECTION = 1  /**< the paper's projection with a z-buffer */
};

/** Which voxels to test, from which views, at which ray-image resolution. */
typedef struct gaze_visibility_query {
   const gaze_view_t *views;
   uint32_t view_count;
   uint32_t ray_width, ray_height;   /**< ray image; the frustum is `intrinsics` scaled to it */
   gaze_intrinsics_t intrinsics;     /**< the camera whose frustum is used (range limits apply) */
   gaze_region_kind_t region;
   gaze_visibility_method_t method;
   gaze_vec3_t box_min, box_max;      /**< for GAZE_REGION_BOX */
   const gaze_vec3_t *voxel_centres;  /**< for GAZE_REGION_VOXELS */
   uint64_t voxel_count;
   int32_t clamp_predicted_update;    /**< 1: Eq. 8 with the map's clamping (default); 0: unclamped */
   gaze_outside_occluders_t outside_occluders;  /**< which voxels outside the region occlude (ray cast only) */
} gaze_visibility_query_t;

/** Per view: the sums a utility needs (Eqs. 7–13). */
typedef struct gaze_visibility_summary {
   uint64_t visible_count;    /**< D */
   uint64_t unknown_count, free_count, occupied_count;
   double entropy_sum;        /**< Σ H(s) over the visible voxels */
   double information_sum;    /**< Σ I(ξ, s) over the visible voxels; u₂ = information_sum / D */
} gaze_visibility_summary_t;

/** Receives the visible voxels of one view (each voxel once). Returning anything but GAZE_OK stops
 *  the query, which then returns that status. [thread-safe]: the host may call it from several
 *  threads at once, for different views. */
typedef struct gaze_voxel_sink {
   void *context;
   gaze_status_t (*push)(const struct gaze_voxel_sink *sink, uint32_t view_position,
                         const gaze_voxel_t *voxels, uint64_t count);
} gaze_voxel_sink_t;

/** Receives a point cloud owned by the host, valid during the call. */
typedef struct gaze_cloud_sink {
   void *context;
   gaze_status_t (*push)(const struct gaze_cloud_sink *sink, const gaze_cloud_t *cloud);
} gaze_cloud_sink_t;

/** Receives the hand's collision primitives, valid during the call. */
typedef struct gaze_primitive_sink {
   void *context;
   gaze_status_t (*push)(const struct gaze_primitive_sink *sink, const gaze_primitive_t *primitives,
                         uint32_t count);
} gaze_primitive_sink_t;

typedef struct gaze_hand_info {
   uint32_t joint_count;   /**< length of a joint vector */
   uint32_t link_count;    /**< links that contacts and primitives refer to */
   const char *name;       /**< owned by the host, valid as long as the host */
} gaze_hand_info_t;

/** Λ_c of a trajectory and the collision estimate of Eqs. 15–16 under both collision models. */
typedef struct gaze_collision_estimate {
   uint64_t swept_count;                /**< |Λ_c| */
   uint64_t unknown_count, free_count, occupied_count;
   double kappa_literal;                /**< κ = Σ ln(1 − p_s) with each voxel's p */
   double kappa_classified;             /**< the same with p_free / p_unknown by class (SPEC.md gap 8) */
   double p_collision_literal;          /**< 1 − exp(κ_literal) */
   double p_collision_classified;
} gaze_collision_estimate_t;

typedef struct gaze_swept_volume_query {
   const gaze_trajectory_t *trajectory;
   const gaze_contact_t *contacts;      /**< voxels within `contact_radius` of these, at the last waypoint, are excluded */
   uint32_t contact_count;
   uint32_t reserved;
   double contact_radius;               /**< metres; negative: the world's (config collision.contact_radius) */
   double p_free, p_unknown;            /**< for the classified model; negative: the world's (config collision) */
} gaze_swept_volume_query_t;

typedef struct gaze_host_world {
   /** Fills `info`. [thread-safe] */
   gaze_status_t (*get_info)(const gaze_host_t *host, const gaze_world_ref_t *world,
                             gaze_world_info_t *info, gaze_message_t *message);

   /** For each of `query->view_count` views: pushes its visible voxels to `sink` (when not NULL) and
    *  writes `summaries[i]` (caller-owned, `query->view_count` entries, when not NULL).
    *  [thread-safe] */
   gaze_status_t (*visible_set)(const gaze_host_t *host, const gaze_world_ref_t *world,
                                const gaze_visibility_query_t *query, const gaze_voxel_sink_t *sink,
                                gaze_visibility_summary_t *summaries, gaze_message_t *message);

   /** Writes the log-odds and class of the voxel holding each of `count` points into the
    *  caller-owned arrays (either may be NULL). [thread-safe] */
   gaze_status_t (*occupancy)(const gaze_host_t *host, const gaze_world_ref_t *world,
                              const gaze_vec3_t *points, uint64_t count, float *log_odds,
                              gaze_voxel_class_t *classes, gaze_message_t *message);

   /** Pushes Γ (positions, normals, curvatures) once to `sink`. [thread-safe] */
   gaze_status_t (*object_cloud)(const gaze_host_t *host, const gaze_world_ref_t *world,
                                 const gaze_cloud_sink_t *sink, gaze_message_t *message);

   /** Fills `info` about the world's hand model (the "hand" of its config); NOT_AVAILABLE when
    *  the world has none. [thread-safe] */
   gaze_status_t (*hand_info)(const gaze_host_t *host, const gaze_world_ref_t *world,
                              gaze_hand_info_t *info, gaze_message_t *message);

   /** Forward kinematics of the world's hand: pushes its collision primitives at `wrist` with
    *  `joints` (`joint_count` must equal hand_info's, values within the joint limits) to `sink`.
    *  [thread-safe] */
   gaze_status_t (*hand_primitives)(const gaze_host_t *host, const gaze_world_ref_t *world,
                                    const gaze_pose_t *wrist, const double *joints, uint32_t joint_count,
                                    const gaze_primitive_sink_t *sink, gaze_message_t *message);

   /** Λ_c of `query->trajectory` (swept by the hand's primitives, minus the contact neighbourhood):
    *  pushes its voxels to `sink` (when not NULL, as view_position 0) and fills `estimate`.
    *  [thread-safe] */
   gaze_status_t (*swept_volume)(const gaze_host_t *host, const gaze_world_ref_t *world,
                                 const gaze_swept_volume_query_t *query, const gaze_voxel_sink_t *sink,
                                 gaze_collision_estimate_t *estimate, gaze_message_t *message);
} gaze_host_world_t;

#ifdef __cplusplus
}
#endif

#endif
