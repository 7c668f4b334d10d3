/* Compiled as strict C11: every public header must be valid C. Prints the struct layout so a
 * change in size is visible in the test log. */
#include <gaze/gaze.h>
#include <gaze/gaze_plugin.h>

#include <stdio.h>

int main(void) {
   gaze_version_t v = GAZE_ABI_VERSION_INIT;
   if (!gaze_version_is_compatible(v)) return 1;
   printf("gaze_pose_t %zu, gaze_view_t %zu, gaze_grasp_t %zu, gaze_component_descriptor_t %zu, gaze_utility_query_t %zu\n",
          sizeof(gaze_pose_t), sizeof(gaze_view_t), sizeof(gaze_grasp_t), sizeof(gaze_component_descriptor_t),
          sizeof(gaze_utility_query_t));
   /* Fixed-width fields keep these sizes the same across compilers. */
   return sizeof(gaze_pose_t) == 56 && sizeof(gaze_view_t) == 64 && sizeof(gaze_version_t) == 12 ? 0 : 2;
}
