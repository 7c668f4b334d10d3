/* Drives an installed gaze from C: compiled against the installed gaze.h (flags from `pkg-config
 * gaze`) and linked with the installed libgaze.so. Loads the third-party example plugin, creates
 * org.example.utility.height with both preferences, scores three views and checks the scores; then
 * checks that the host refuses a bad config, and that the default search path finds the plugins
 * installed beside libgaze.so.
 *
 * usage: load_example PLUGIN.so EXPECTED_LIBRARY_VERSION */
#include <gaze/gaze.h>

#include <stdio.h>
#include <string.h>

static int failures = 0;

#define EXPECT(cond, what)                                                                        \
   do {                                                                                           \
      if (!(cond)) {                                                                              \
         fprintf(stderr, "FAILED: %s (%s:%d): %s; gaze_last_error: %s\n", what, __FILE__, __LINE__, \
                 #cond, gaze_last_error());                                                       \
         ++failures;                                                                              \
      }                                                                                           \
   } while (0)

static void make_view(gaze_view_t *view, uint32_t index, double x, double y, double z) {
   memset(view, 0, sizeof *view);
   view->index = index;
   view->pose.position.x = x;
   view->pose.position.y = y;
   view->pose.position.z = z;
   view->pose.orientation.x = 1.0; /* optical axis pointing down: 180 degrees about x */
   view->pose.orientation.w = 0.0;
}

/* Scores the three views with `config`; returns 1 when the scores are `sign` times the heights. */
static int score_views(gaze_context_t *context, const char *config, double sign) {
   const double heights[3] = {0.30, 0.55, 0.42};
   gaze_view_t views[3];
   double scores[3] = {0.0, 0.0, 0.0};
   gaze_utility_request_t request;
   gaze_instance_t *instance = NULL;
   gaze_status_t status;
   uint32_t i;
   int ok = 1;

   for (i = 0; i < 3; ++i) make_view(&views[i], i, 0.1 * i, -0.05, heights[i]);
   memset(&request, 0, sizeof request);
   request.views = views;
   request.view_count = 3;
   request.seed = 7; /* intrinsics left zero: the library's default camera */

   status = gaze_instance_create(context, "org.example.utility.height", config, &instance);
   EXPECT(status == GAZE_OK && instance != NULL, "create org.example.utility.height");
   if (status != GAZE_OK) return 0;
   printf("config %s -> effective %s\n", config, gaze_instance_config(instance));
   status = gaze_utility_evaluate(instance, &request, scores, 3);
   EXPECT(status == GAZE_OK, "evaluate three views");
   printf("scores:");
   for (i = 0; i < 3; ++i) {
      printf(" %.6f", scores[i]);
      if (!(scores[i] == sign * heights[i])) ok = 0;
   }
   printf("\n");
   EXPECT(ok, "scores equal the camera heights (times -1 for prefer = low)");
   gaze_instance_destroy(instance);
   return ok;
}

int main(int argc, char **argv) {
   gaze_context_t *context = NULL;
   gaze_instance_t *instance = NULL;
   gaze_component_info_t info;
   gaze_version_t abi;
   uint32_t count = 0;
   uint32_t i;
   int found_random = 0;

   if (argc != 3) {
      fprintf(stderr, "usage: %s PLUGIN.so EXPECTED_LIBRARY_VERSION\n", argv[0]);
      return 2;
   }
   abi = gaze_abi_version();
   printf("libgaze %s, plugin ABI %u.%u.%u\n", gaze_library_version(), (unsigned)abi.major, (unsigned)abi.minor,
          (unsigned)abi.patch);
   EXPECT(strcmp(gaze_library_version(), argv[2]) == 0, "library version is the project version");
   EXPECT(abi.major == GAZE_ABI_VERSION_MAJOR && abi.minor == GAZE_ABI_VERSION_MINOR,
          "the library implements the ABI of the installed headers");

   EXPECT(gaze_context_create(&context) == GAZE_OK, "create a context");
   if (!context) return 1;
   EXPECT(gaze_context_load_plugins(context, argv[1], &count) == GAZE_OK, "load the example plugin");
   EXPECT(count == 1, "the example plugin registers one component");
   EXPECT(gaze_context_component_info(context, 0, &info) == GAZE_OK, "component info");
   if (failures == 0) {
      printf("component %s \"%s\" %s by %s, features \"%s\", params %s\n", info.id, info.name, info.version,
             info.vendor, info.features, info.params_json);
      EXPECT(strcmp(info.id, "org.example.utility.height") == 0 && info.kind == GAZE_KIND_UTILITY, "its id and kind");
   }

   score_views(context, "{\"prefer\": \"high\"}", 1.0);
   score_views(context, "{\"prefer\": \"low\"}", -1.0);
   score_views(context, "{}", 1.0);

   /* The host validates the config against the plugin's declared params before the plugin sees it. */
   EXPECT(gaze_instance_create(context, "org.example.utility.height", "{\"prefer\": \"sideways\"}", &instance) ==
             GAZE_ERROR_CONFIG,
          "a value outside the choices is GAZE_ERROR_CONFIG");
   EXPECT(instance == NULL && strstr(gaze_last_error(), "prefer") != NULL, "the message names the key");
   printf("bad config refused: %s\n", gaze_last_error());
   gaze_context_destroy(context);

   /* An install is self-contained: the default search path has <libdir>/gaze/plugins beside libgaze.so. */
   context = NULL;
   EXPECT(gaze_context_create(&context) == GAZE_OK, "create a second context");
   if (!context) return 1;
   printf("plugin search path: %s\n", gaze_context_plugin_search_path(context));
   count = 0;
   EXPECT(gaze_context_load_default_plugins(context, &count) == GAZE_OK, "load the default plugins");
   for (i = 0; i < gaze_context_component_count(context); ++i)
      if (gaze_context_component_info(context, i, &info) == GAZE_OK && strcmp(info.id, "gaze.utility.random") == 0)
         found_random = 1;
   EXPECT(found_random, "the installed gaze.utility.random is on the default search path");
   gaze_context_destroy(context);

   if (failures) {
      fprintf(stderr, "%d check(s) failed\n", failures);
      return 1;
   }
   printf("load_example: all checks passed\n");
   return 0;
}
