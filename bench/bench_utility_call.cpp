// What the host's checks cost: scoring 34 views with gaze.utility.random through the C API
// (argument checks, NaN prefill, count and finiteness checks, call guard) against calling the
// plugin's evaluate directly through dlopen with no checks. ratio < 1 is the overhead.
#include "bench_timer.h"

#include <gaze/gaze.h>
#include <gaze/gaze_plugin.h>

#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

std::vector<gaze_view_t> views_on_circle(uint32_t count) {
   std::vector<gaze_view_t> views(count);
   for (uint32_t i = 0; i < count; ++i) {
      const double a = 2 * M_PI * i / count;
      views[i].index = i;
      views[i].pose.position = {0.5 * std::cos(a), 0.5 * std::sin(a), 0.4};
      views[i].pose.orientation = {0, 0, std::sin(a / 2), std::cos(a / 2)};
   }
   return views;
}

int fail(const char *what) {
   std::fprintf(stderr, "bench_utility_call: %s: %s\n", what, gaze_last_error());
   return 1;
}

} // namespace

int main() {
   const std::vector<gaze_view_t> views = views_on_circle(34);
   std::vector<double> scores(views.size());

   gaze_context_t *context = nullptr;
   gaze_instance_t *instance = nullptr;
   if (gaze_context_create(&context) != GAZE_OK) return fail("context");
   if (gaze_context_load_plugins(context, GAZE_BENCH_PLUGIN, nullptr) != GAZE_OK) return fail("load");
   if (gaze_instance_create(context, "gaze.utility.random", nullptr, &instance) != GAZE_OK) return fail("create");
   gaze_utility_request_t request{};
   request.views = views.data();
   request.view_count = static_cast<uint32_t>(views.size());
   const double ours = gaze::bench::median_ms(15, 2000, [&] {
      gaze_utility_evaluate(instance, &request, scores.data(), static_cast<uint32_t>(scores.size()));
   });

   // Baseline: the same plugin, its table called directly.
   void *library = dlopen(GAZE_BENCH_PLUGIN, RTLD_NOW | RTLD_LOCAL);
   const auto *entry = library ? static_cast<const gaze_plugin_entry_t *>(dlsym(library, "gaze_plugin_entry")) : nullptr;
   if (!entry) return fail("dlopen baseline");
   const auto *factory = static_cast<const gaze_plugin_factory_t *>(entry->get_factory(GAZE_PLUGIN_FACTORY_ID));
   const gaze_component_t *component = nullptr;
   gaze_host_t host{};
   host.abi_version = gaze_version_t GAZE_ABI_VERSION_INIT;
   if (factory->create_component(factory, &host, "gaze.utility.random", "{\"seed\":0}", &component, nullptr) != GAZE_OK ||
       component->init(component, nullptr) != GAZE_OK)
      return fail("create baseline");
   const auto *table = static_cast<const gaze_utility_t *>(component->get_interface(component, GAZE_UTILITY_ID));
   gaze_utility_query_t query{};
   query.views = views.data();
   query.view_count = request.view_count;
   uint32_t count = 0;
   const double baseline = gaze::bench::median_ms(15, 2000, [&] {
      table->evaluate(component, &query, scores.data(), static_cast<uint32_t>(scores.size()), &count, nullptr);
   });
   component->destroy(component);

   gaze_instance_destroy(instance);
   gaze_context_destroy(context);
   gaze::bench::print_bench("utility-evaluate-34-views-host-vs-direct", ours, baseline);
   return 0;
}
