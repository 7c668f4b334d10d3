/* gaze plugin ABI: interface "gaze.robot/1", an arm with a hand and a wrist camera. */
#ifndef GAZE_EXT_ROBOT_H
#define GAZE_EXT_ROBOT_H

#include "../component.h"
#include "../types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GAZE_ROBOT_ID "gaze.robot/1"

typedef struct gaze_robot {
   /** Sets `*reachable` to 1 when the arm can put the camera's optical frame at `camera_pose`,
    *  else 0. [thread-safe] */
   gaze_status_t (*is_reachable)(const gaze_component_t *component, const gaze_pose_t *camera_pose,
                                 int32_t *reachable, gaze_message_t *message);

   /** Executes `grasp` (approach along its trajectory, close, squeeze, lift) and fills `outcome`
    *  (caller-owned). A grasp that fails is GAZE_OK with outcome->result saying how; an error status
    *  means the execution itself could not run (bad grasp, physics error).
    *  [instance-thread] */
   gaze_status_t (*execute_grasp)(const gaze_component_t *component, const gaze_grasp_t *grasp,
                                  uint64_t seed, gaze_grasp_outcome_t *outcome,
                                  gaze_message_t *message);
} gaze_robot_t;

#ifdef __cplusplus
}
#endif

#endif
