/* gaze plugin ABI: interface "gaze.camera/1", a depth camera that can be placed at a pose. */
#ifndef GAZE_EXT_CAMERA_H
#define GAZE_EXT_CAMERA_H

#include "../component.h"
#include "../types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GAZE_CAMERA_ID "gaze.camera/1"

/** Receives what a capture produced, owned by the camera and valid during the call. A camera pushes
 *  a depth frame, or a cloud with its sensor origin (recorded clouds), once per capture. [instance-thread] */
typedef struct gaze_frame_sink {
   void *context;
   gaze_status_t (*push_depth)(const struct gaze_frame_sink *sink, const gaze_depth_frame_t *frame);
   gaze_status_t (*push_cloud)(const struct gaze_frame_sink *sink, const gaze_cloud_t *cloud);
} gaze_frame_sink_t;

typedef struct gaze_camera {
   /** Fills the camera's intrinsics. [thread-safe] */
   gaze_status_t (*get_intrinsics)(const gaze_component_t *component, gaze_intrinsics_t *intrinsics,
                                   gaze_message_t *message);

   /** Captures one frame with the optical frame at `camera_pose` (world) and pushes it to `sink`.
    *  `seed` drives the sensor noise: the same pose and seed give the same frame.
    *  [instance-thread] */
   gaze_status_t (*capture)(const gaze_component_t *component, const gaze_pose_t *camera_pose,
                            uint64_t seed, const gaze_frame_sink_t *sink, gaze_message_t *message);
} gaze_camera_t;

#ifdef __cplusplus
}
#endif

#endif
