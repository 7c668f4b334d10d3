// Checks of the plugin file, its entry, its factory and its descriptors: what the host looks at
// when it loads a plugin, examined one rule at a time.
#include "core/validator/checks.h"

#include "core/common/error.h"
#include "core/plugin/plugin_call.h"
#include "core/plugin/plugin_host.h"
#include "core/validator/check.h"
#include "core/validator/hosted_plugin.h"
#include "core/validator/raw_plugin.h"

#include <set>

namespace gaze::validator {

namespace {

std::string joined(const std::vector<std::string> &parts, const char *separator) {
   std::string text;
   for (size_t i = 0; i < parts.size(); ++i) text += (i ? separator : "") + parts[i];
   return text;
}

std::string component_list(size_t count) { return count_of(count, "component", "components"); }

} // namespace

std::string check_loads(const std::string &path) {
   PluginHost host(silent_logger());
   try {
      host.load(path);
   } catch (const Error &e) {
      // The host's own words: they name the file and the fix, which is what a user will see in a run.
      fail_check(std::string(e.what()) + " [" + status_name(e.status()) + "]");
   }
   std::vector<std::string> ids;
   for (const ComponentRecord &record : host.components()) ids.push_back(record.descriptor->id);
   return "gaze::PluginHost loads it (dlopen RTLD_NOW | RTLD_LOCAL, ABI " +
          version_text(gaze_version_t GAZE_ABI_VERSION_INIT) + ", init, descriptors) and unloads it; " +
          component_list(ids.size()) + (ids.empty() ? "" : ": " + joined(ids, ", "));
}

std::string check_entry_functions(const std::string &path) {
   RawPlugin raw(path);
   const gaze_plugin_entry_t &entry = raw.entry();
   std::vector<std::string> missing;
   if (!entry.init) missing.push_back("init");
   if (!entry.deinit) missing.push_back("deinit");
   if (!entry.get_factory) missing.push_back("get_factory");
   if (!missing.empty())
      fail_check(raw.who() + ": gaze_plugin_entry." + joined(missing, ", .") +
                 (missing.size() == 1 ? " is" : " are") + " NULL; every entry function must be set");
   raw.init();
   const void *factory =
      call_plugin(raw.who(), "get_factory", [&] { return entry.get_factory(GAZE_PLUGIN_FACTORY_ID); });
   if (!factory)
      fail_check(raw.who() + ": get_factory(\"" GAZE_PLUGIN_FACTORY_ID "\") returns NULL; a plugin must offer its factory");
   for (const char *unknown : {"gaze.validator.no-such-factory/1", "gaze.plugin-factory/999", ""}) {
      const void *other = call_plugin(raw.who(), "get_factory", [&] { return entry.get_factory(unknown); });
      if (other)
         fail_check(raw.who() + ": get_factory(\"" + unknown +
                    "\") returns a table; an unknown factory id must give NULL, or the host would misread it");
   }
   return "init, deinit and get_factory are set; get_factory gives the plugin factory and NULL for unknown ids";
}

std::string check_factory_consistency(const std::string &path) {
   RawPlugin raw(path);
   raw.init();
   if (!raw.entry().get_factory) skip_check("gaze_plugin_entry.get_factory is NULL, see `entry-functions`");
   const auto *factory = static_cast<const gaze_plugin_factory_t *>(
      call_plugin(raw.who(), "get_factory", [&] { return raw.entry().get_factory(GAZE_PLUGIN_FACTORY_ID); }));
   if (!factory) skip_check("the plugin offers no factory, see `entry-functions`");
   std::vector<std::string> missing;
   if (!factory->get_component_count) missing.push_back("get_component_count");
   if (!factory->get_component_descriptor) missing.push_back("get_component_descriptor");
   if (!factory->create_component) missing.push_back("create_component");
   if (!missing.empty())
      fail_check(raw.who() + ": factory function " + joined(missing, ", ") + (missing.size() == 1 ? " is" : " are") +
                 " NULL; every factory function must be set");

   auto count_now = [&] {
      return call_plugin(raw.who(), "get_component_count", [&] { return factory->get_component_count(factory); });
   };
   auto descriptor = [&](uint32_t index) {
      return call_plugin(raw.who(), "get_component_descriptor",
                         [&] { return factory->get_component_descriptor(factory, index); });
   };
   const uint32_t count = count_now();
   if (count > 4096) fail_check(raw.who() + ": get_component_count returns " + std::to_string(count) + ", more than 4096");
   if (count_now() != count) fail_check(raw.who() + ": get_component_count changes between calls");

   std::set<std::string> ids;
   for (uint32_t i = 0; i < count; ++i) {
      const gaze_component_descriptor_t *d = descriptor(i);
      if (!d)
         fail_check(raw.who() + ": get_component_descriptor(" + std::to_string(i) + ") returns NULL although count is " +
                    std::to_string(count));
      if (d->id && !ids.insert(d->id).second)
         fail_check(raw.who() + ": component id \"" + d->id + "\" is listed twice; ids must be unique");
   }
   for (uint32_t index : {count, count + 1, 0xffffffffu}) {
      if (index < count) continue;
      if (descriptor(index))
         fail_check(raw.who() + ": get_component_descriptor(" + std::to_string(index) + ") returns a descriptor, but count is " +
                    std::to_string(count) + "; an index out of range must give NULL");
   }
   return "the factory's functions are set; " + component_list(count) +
          ", each index below the count gives a descriptor, the count itself gives NULL, ids are unique";
}

std::string check_descriptor_fields(const std::string &path) {
   RawPlugin raw(path);
   const gaze_plugin_factory_t &factory = raw.factory();
   const uint32_t count =
      call_plugin(raw.who(), "get_component_count", [&] { return factory.get_component_count(&factory); });
   if (count > 4096) skip_check("the component count is absurd, see `factory-consistency`");
   std::vector<std::string> problems;
   for (uint32_t i = 0; i < count; ++i) {
      const gaze_component_descriptor_t *d = call_plugin(
         raw.who(), "get_component_descriptor", [&] { return factory.get_component_descriptor(&factory, i); });
      try {
         check_descriptor(d, path, i);
      } catch (const Error &e) {
         problems.push_back(e.what());
         continue;
      }
      // Beyond the host's rules: features a tool can match on.
      std::set<std::string> features;
      for (size_t f = 0; d->features[f]; ++f) {
         if (!*d->features[f]) problems.push_back(std::string("component \"") + d->id + "\": features lists an empty string");
         else if (!features.insert(d->features[f]).second)
            problems.push_back(std::string("component \"") + d->id + "\": feature \"" + d->features[f] + "\" is listed twice");
      }
   }
   if (!problems.empty()) fail_check(joined(problems, "; "));
   return component_list(count) + ": every descriptor passes the host's check_descriptor (ABI stamp, kind, "
                                  "reverse-DNS id, strings, terminated features, params with fitting defaults)";
}

} // namespace gaze::validator
