/* gaze plugin ABI: the plain data the host and plugins exchange.
 *
 * Units are SI (metres, radians, seconds, kilograms). All poses are in the world frame, whose z axis
 * points up from the table. Every pointer inside these structs is borrowed: the struct does not own
 * what it points to, and the function that hands it over says how long it stays valid. */
#ifndef GAZE_TYPES_H
#define GAZE_TYPES_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gaze_vec3 {
   double x, y, z;
} gaze_vec3_t;

/** A unit quaternion, stored x, y, z, w (the order of Eigen's coefficients and of ROS messages).
 *  Producers keep |q| within 1e-6 of 1; the host rejects |q| further than 1e-3 from 1. */
typedef struct gaze_quat {
   double x, y, z, w;
} gaze_quat_t;

/** A rigid transform child → world: p_world = R(orientation) · p_child + position.
 *  For a camera the child frame is the optical frame: z forward, x right, y down. */
typedef struct gaze_pose {
   gaze_vec3_t position;
   gaze_quat_t orientation;
} gaze_pose_t;

/** One candidate camera pose of a view set Ξ. `index` is its position in the set: ties between
 *  equal utilities go to the lower index (SPEC.md, Eq. 6). */
typedef struct gaze_view {
   uint32_t index;
   uint32_t reserved; /**< zero */
   gaze_pose_t pose;
} gaze_view_t;

/** Pinhole intrinsics of a depth image (pixel centres at integer coordinates). */
typedef struct gaze_intrinsics {
   uint32_t width, height;
   double fx, fy, cx, cy;
   double min_range, max_range; /**< valid depth interval along the optical axis, metres */
} gaze_intrinsics_t;

/** A depth image: `depth[row * row_stride / sizeof(float) + col]` metres along the optical axis;
 *  0, NaN or a value outside [min_range, max_range] marks an invalid pixel. */
typedef struct gaze_depth_frame {
   gaze_intrinsics_t intrinsics;
   gaze_pose_t camera_pose;   /**< optical frame → world */
   const float *depth;
   uint64_t row_stride;       /**< bytes between rows, ≥ width · sizeof(float) */
} gaze_depth_frame_t;

/** A point cloud in the world frame. Point i's position is the 3 floats at
 *  `(const char *)positions + i * stride`; normals and curvatures, when not NULL, use the same stride.
 *  Non-finite points are allowed (sensor data) and are dropped and counted by the host. */
typedef struct gaze_cloud {
   uint64_t count;
   uint64_t stride;            /**< bytes between consecutive points, ≥ 3 · sizeof(float) */
   const float *positions;     /**< x y z */
   const float *normals;       /**< nx ny nz, unit length, oriented toward the sensor; or NULL */
   const float *curvatures;    /**< k1 k2 (k1 ≥ k2) then the k1 direction (3 floats); or NULL */
   gaze_vec3_t sensor_origin;  /**< where the rays came from */
} gaze_cloud_t;

/** A planned contact c_i = (w_i, p_i, n_i) of SPEC.md, with the hand link that makes it. */
typedef struct gaze_contact {
   double weight;         /**< w_i ≥ 0; the weights of one grasp sum to 1 */
   gaze_vec3_t position;  /**< p_i, world frame */
   gaze_vec3_t normal;    /**< n_i, unit, oriented toward the finger (SPEC.md gap 6) */
   uint32_t link;         /**< index into the hand description's links */
   uint32_t reserved;     /**< zero */
} gaze_contact_t;

typedef int32_t gaze_primitive_shape_t;
enum {
   GAZE_PRIMITIVE_SPHERE = 0,  /**< size[0] = radius */
   GAZE_PRIMITIVE_CAPSULE = 1, /**< size[0] = radius, size[1] = half-length along the local z axis */
   GAZE_PRIMITIVE_BOX = 2      /**< size[0..2] = half-extents along local x, y, z */
};

/** One collision primitive of the hand, posed in the world frame. */
typedef struct gaze_primitive {
   gaze_primitive_shape_t shape;
   uint32_t link;          /**< the hand link it belongs to */
   gaze_pose_t pose;       /**< primitive frame → world */
   double size[3];
} gaze_primitive_t;

/** One waypoint of a reach-to-grasp trajectory τ: the wrist pose and the joint vector. When the
 *  producer knows the hand's collision primitives at this waypoint it may attach them; otherwise the
 *  host computes them from its hand model (forward kinematics). */
typedef struct gaze_waypoint {
   gaze_pose_t wrist;
   const double *joints;              /**< `joint_count` values, radians */
   uint32_t joint_count;
   uint32_t primitive_count;
   const gaze_primitive_t *primitives; /**< or NULL with primitive_count 0 */
} gaze_waypoint_t;

/** A reach-to-grasp trajectory τ: from an open pre-grasp, clear of the object, to the grasp. */
typedef struct gaze_trajectory {
   const gaze_waypoint_t *waypoints;
   uint32_t waypoint_count;           /**< ≥ 1; the last one is the grasp pose */
   uint32_t squeeze_joint_count;      /**< 0 or the joint count */
   const double *squeeze_joints;      /**< target beyond the grasp configuration to squeeze; or NULL */
} gaze_trajectory_t;

/** One planned grasp, as a synthesizer hands it to the host. */
typedef struct gaze_grasp {
   const char *grasp_type;            /**< e.g. "power", "pinch"; NUL-terminated */
   gaze_trajectory_t trajectory;      /**< τ; its last waypoint is the grasp */
   double log_likelihood;             /**< the synthesizer's ranking score; higher is better */
   double quality;                    /**< Ferrari–Canny ε (L1), or NaN when not computed */
   double clearance;                  /**< signed distance of the hand to Γ: < 0 penetrates; NaN if unknown */
   const gaze_contact_t *contacts;    /**< C: the contacts of the involved links */
   uint32_t contact_count;
   uint32_t link_normal_count;
   const gaze_vec3_t *link_normals;   /**< F_τ: normals of the involved links at the last waypoint */
} gaze_grasp_t;

typedef int32_t gaze_grasp_result_t;
enum {
   GAZE_GRASP_LIFTED = 0,         /**< lifted without falling or slipping */
   GAZE_GRASP_DROPPED = 1,        /**< the object fell or was not raised enough */
   GAZE_GRASP_SLIPPED = 2,        /**< raised, but moved in the hand beyond the limits */
   GAZE_GRASP_UNREACHABLE = 3,    /**< the robot cannot reach τ */
   GAZE_GRASP_ERROR = 4           /**< the execution failed (physics error, hardware fault) */
};

/** What executing a grasp did. `reason` is a NUL-terminated sentence. */
typedef struct gaze_grasp_outcome {
   gaze_grasp_result_t result;
   int32_t clean;                       /**< 1: lifted with no hand–object contact before closure */
   double lifted_height;                /**< metres the object rose */
   double slip_translation;             /**< metres the object moved relative to the hand during the lift */
   double slip_rotation;                /**< radians, likewise */
   double displacement_before_closure;  /**< metres the object moved before the fingers closed */
   uint32_t contacts_before_closure;    /**< hand–object contacts seen before closure */
   uint32_t reserved;                   /**< zero */
   char reason[256];
} gaze_grasp_outcome_t;

#ifdef __cplusplus
}
#endif

#endif
