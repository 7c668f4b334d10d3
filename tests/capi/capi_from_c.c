/* The C API from a C program: load the random utility, list it, score views, check errors. */
#include <gaze/gaze.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define CHECK(cond)                                                                                \
   do {                                                                                            \
      if (!(cond)) {                                                                               \
         fprintf(stderr, "capi_from_c:%d: check failed: %s (last error: %s)\n", __LINE__, #cond, \
                 gaze_last_error());                                                               \
         return 1;                                                                                 \
      }                                                                                            \
   } while (0)

int main(int argc, char **argv) {
   gaze_context_t *context = NULL;
   gaze_instance_t *instance = NULL;
   gaze_component_info_t info;
   gaze_view_t views[3];
   double scores[3], again[3];
   uint32_t count = 0, i;
   gaze_utility_request_t request;
   CHECK(argc == 2);

   CHECK(gaze_abi_version().major == GAZE_ABI_VERSION_MAJOR && gaze_abi_version().minor == GAZE_ABI_VERSION_MINOR);
   CHECK(gaze_context_create(&context) == GAZE_OK);
   CHECK(gaze_context_load_plugins(context, argv[1], &count) == GAZE_OK && count == 1);
   CHECK(gaze_context_component_count(context) == 1);
   CHECK(gaze_context_component_info(context, 0, &info) == GAZE_OK);
   CHECK(strcmp(info.id, "gaze.utility.random") == 0 && info.kind == GAZE_KIND_UTILITY);
   CHECK(gaze_context_component_info(context, 1, &info) == GAZE_ERROR_INVALID_ARGUMENT);
   CHECK(strstr(gaze_last_error(), "out of range") != NULL);

   CHECK(gaze_instance_create(context, "gaze.utility.random", "{\"bogus\": 1}", &instance) == GAZE_ERROR_CONFIG);
   CHECK(instance == NULL && strstr(gaze_last_error(), "\"bogus\"") != NULL);
   CHECK(gaze_instance_create(context, "gaze.utility.random", "{\"seed\": 4}", &instance) == GAZE_OK);
   CHECK(strcmp(gaze_instance_config(instance), "{\"seed\":4}") == 0);

   memset(views, 0, sizeof views);
   for (i = 0; i < 3; ++i) {
      views[i].index = i;
      views[i].pose.position.x = 0.1 * i;
      views[i].pose.position.z = 0.5;
      views[i].pose.orientation.w = 1.0;
   }
   memset(&request, 0, sizeof request);
   request.views = views;
   request.view_count = 3;
   request.seed = 9;
   CHECK(gaze_utility_evaluate(instance, &request, scores, 3) == GAZE_OK);
   CHECK(gaze_utility_evaluate(instance, &request, again, 3) == GAZE_OK);
   for (i = 0; i < 3; ++i) {
      CHECK(scores[i] >= 0.0 && scores[i] < 1.0 && scores[i] == again[i]);
      printf("view %u: %.6f\n", i, scores[i]);
   }
   CHECK(gaze_utility_evaluate(instance, &request, scores, 2) == GAZE_ERROR_INVALID_ARGUMENT);
   views[1].pose.orientation.w = NAN;
   CHECK(gaze_utility_evaluate(instance, &request, scores, 3) == GAZE_ERROR_INVALID_ARGUMENT);
   CHECK(strstr(gaze_last_error(), "views[1].pose") != NULL);
   CHECK(gaze_utility_evaluate(NULL, &request, scores, 3) == GAZE_ERROR_INVALID_ARGUMENT);
   CHECK(strcmp(gaze_status_name(GAZE_ERROR_CONFIG), "GAZE_ERROR_CONFIG") == 0);

   gaze_instance_destroy(instance);
   gaze_context_destroy(context);
   gaze_context_destroy(NULL);
   gaze_instance_destroy(NULL);
   printf("ok\n");
   return 0;
}
