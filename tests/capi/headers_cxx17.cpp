// Compiled as strict C++17: the same headers, included from C++.
#include <gaze/gaze.h>
#include <gaze/gaze_plugin.h>

#include <cstdio>
#include <type_traits>

static_assert(std::is_standard_layout<gaze_grasp_t>::value, "ABI structs are plain C structs");
static_assert(std::is_trivially_copyable<gaze_utility_query_t>::value, "ABI structs are plain C structs");
static_assert(sizeof(gaze_pose_t) == 56, "pose layout changed");
static_assert(sizeof(gaze_view_t) == 64, "view layout changed");

int main() {
   constexpr gaze_version_t v = GAZE_ABI_VERSION_INIT;
   std::printf("ABI %u.%u.%u\n", v.major, v.minor, v.patch);
   return gaze_version_is_compatible(v) ? 0 : 1;
}
