// Checks of component instances: creating them (with good, bad and unknown input), their interface
// tables, destroying them, and that no C++ exception leaves any of it.
#include "core/validator/checks.h"

#include "core/common/error.h"
#include "core/plugin/config_schema.h"
#include "core/plugin/plugin_call.h"
#include "core/plugin/plugin_file.h"
#include "core/plugin/utility_call.h"
#include "core/validator/check.h"
#include "core/validator/guarded_message.h"
#include "core/validator/hosted_plugin.h"
#include "core/validator/raw_instance.h"
#include "core/validator/raw_plugin.h"
#include "core/validator/view_sets.h"

#include <gaze/ext/utility.h>

#include <algorithm>
#include <set>
#include <vector>

namespace gaze::validator {

namespace {

constexpr const char *kUnknownComponentId = "gaze.validator.no-such-component";
constexpr const char *kUnknownInterfaceId = "gaze.validator.no-such-interface/1";

/// The config the host would hand create_component when the user gives none.
std::string defaults_of(const gaze_component_descriptor_t &descriptor) {
   return effective_config(descriptor, "{}").dump();
}

std::string quoted(const std::string &text) { return "'" + text + "'"; }

/// The descriptors of a raw plugin that can be read at all (factory-consistency reports the rest).
std::vector<const gaze_component_descriptor_t *> readable_descriptors(const RawPlugin &raw,
                                                                      const gaze_plugin_factory_t &factory) {
   std::vector<const gaze_component_descriptor_t *> descriptors;
   const uint32_t count =
      call_plugin(raw.who(), "get_component_count", [&] { return factory.get_component_count(&factory); });
   for (uint32_t i = 0; i < count && i < 4096; ++i) {
      const gaze_component_descriptor_t *d = call_plugin(
         raw.who(), "get_component_descriptor", [&] { return factory.get_component_descriptor(&factory, i); });
      if (d && d->id) descriptors.push_back(d);
   }
   return descriptors;
}

/// Whether a host error is call_plugin's report of an exception that left the plugin.
bool is_escaped_exception(const Error &e) {
   return e.status() == GAZE_ERROR_PLUGIN_FAULT && std::string(e.what()).find("threw a C++ exception") != std::string::npos;
}

/// A config that gives `param` a value of the wrong JSON type, or "" when every type fits it.
std::string wrong_type_config(const gaze_param_descriptor_t &param) {
   nlohmann::json config = nlohmann::json::object();
   switch (param.type) {
   case GAZE_PARAM_NUMBER:
   case GAZE_PARAM_INTEGER: config[param.name] = "not a number"; break;
   case GAZE_PARAM_BOOLEAN: config[param.name] = "yes"; break;
   case GAZE_PARAM_STRING: config[param.name] = 42; break;
   default: return {};
   }
   return config.dump();
}

} // namespace

std::string check_unknown_id_refused(const std::string &path) {
   RawPlugin raw(path);
   const gaze_plugin_factory_t &factory = raw.factory();
   // Ids next to real ones catch prefix matching (strncmp) as well as a factory that ignores the id.
   std::vector<std::string> unknown_ids = {kUnknownComponentId, ""};
   for (const gaze_component_descriptor_t *d : readable_descriptors(raw, factory)) {
      const std::string id = d->id;
      unknown_ids.push_back(id + "-unknown");
      if (id.size() > 1) unknown_ids.push_back(id.substr(0, id.size() - 1));
   }
   StrictHost host(kUnknownComponentId);
   for (const std::string &id : unknown_ids) {
      // A normal buffer, one too small for any sentence (truncation), and none at all.
      for (uint32_t capacity : {1024u, 8u, 0u}) {
         GuardedMessage message(capacity);
         gaze_message_t *buffer = capacity ? message.get() : nullptr;
         const gaze_component_t *component = nullptr;
         const gaze_status_t status = call_plugin(raw.who(), "create_component", [&] {
            return factory.create_component(&factory, host.table(), id.c_str(), "{}", &component, buffer);
         });
         const std::string call = "create_component(" + quoted(id) + ")";
         if (status == GAZE_OK) {
            if (component && component->destroy)
               call_plugin(raw.who(), "destroy", [&] { component->destroy(component); });
            fail_check(raw.who() + ": " + call + " returns GAZE_OK for an id the factory does not list; it must return "
                                              "GAZE_ERROR_NOT_FOUND");
         }
         if (component)
            fail_check(raw.who() + ": " + call + " fails but sets the out pointer; on failure it must stay NULL");
         if (status != GAZE_ERROR_NOT_FOUND)
            fail_check(raw.who() + ": " + call + " returns " + status_name(status) + " (" + std::to_string(status) +
                       "); an unknown id must give GAZE_ERROR_NOT_FOUND");
         if (!buffer) continue;
         if (!message.misuse().empty()) fail_check(raw.who() + ": " + call + " " + message.misuse());
         if (message.text().empty())
            fail_check(raw.who() + ": " + call + " fails without a message; say which id is unknown");
      }
   }
   require_no_host_problems(host);
   return std::to_string(unknown_ids.size()) +
          " unknown ids (also near misses of real ones) give GAZE_ERROR_NOT_FOUND with a message that fits the "
          "buffer (1024 and 8 bytes, or none) and a NULL out pointer";
}

std::string check_create_destroy(const std::string &path) {
   HostedPlugin plugin(path);
   if (plugin.components().empty()) skip_check("the plugin offers no component");
   const gaze_plugin_factory_t &factory = plugin.file()->factory();
   constexpr int kRounds = 25;
   for (const ComponentRecord &record : plugin.components()) {
      const gaze_component_descriptor_t &d = *record.descriptor;
      const std::string config = defaults_of(d);
      for (int round = 0; round < kRounds; ++round) {
         RawInstance instance(factory, d, config);
         instance.init();
         if (!instance.get_interface(kind_interface_id(d.kind)))
            fail_check(instance.who() + ": get_interface(\"" + kind_interface_id(d.kind) + "\") returns NULL in round " +
                       std::to_string(round + 1) + "; a " + kind_name(d.kind) + " must provide it");
         instance.destroy();
      }
      // Two live instances must be independent objects, destroyed in either order.
      auto first = std::make_unique<RawInstance>(factory, d, config);
      auto second = std::make_unique<RawInstance>(factory, d, config);
      first->init();
      second->init();
      if (&first->component() == &second->component())
         fail_check(first->who() + ": two create_component calls return the same instance");
      first->destroy();
      second->destroy();
      // And the real host, whose checks are the ones a run meets, accepts it too.
      plugin.host().create(d.id, nullptr);
   }
   return count_of(plugin.components().size(), "component", "components") + " x " + std::to_string(kRounds) +
          " cycles of create (defaults), init, get_interface, destroy with a strict host; two live instances; "
          "gaze::PluginHost::create";
}

std::string check_config_errors(const std::string &path) {
   HostedPlugin plugin(path);
   if (plugin.components().empty()) skip_check("the plugin offers no component");
   const gaze_plugin_factory_t &factory = plugin.file()->factory();
   size_t cases = 0;
   for (const ComponentRecord &record : plugin.components()) {
      const gaze_component_descriptor_t &d = *record.descriptor;
      struct Case {
         std::string config;
         std::string must_name; // a word the refusal must contain
      };
      std::vector<Case> refused = {{"{not json", "JSON"},
                                   {"[1, 2]", "object"},
                                   {R"({"gaze_validator_unknown_key": 1})", "gaze_validator_unknown_key"}};
      for (uint32_t i = 0; i < d.param_count; ++i) {
         const std::string config = wrong_type_config(d.params[i]);
         if (!config.empty()) refused.push_back({config, d.params[i].name});
      }
      for (const Case &c : refused) {
         ++cases;
         try {
            plugin.host().create(d.id, c.config.c_str());
         } catch (const Error &e) {
            const std::string what = e.what();
            if (e.status() != GAZE_ERROR_CONFIG)
               fail_check(std::string(d.id) + ": config " + quoted(c.config) + " is refused with " +
                          status_name(e.status()) + ", expected GAZE_ERROR_CONFIG: " + what);
            if (what.find(c.must_name) == std::string::npos)
               fail_check(std::string(d.id) + ": the refusal of config " + quoted(c.config) + " does not name \"" +
                          c.must_name + "\": " + what);
            continue;
         }
         fail_check(std::string(d.id) + ": the host accepts config " + quoted(c.config));
      }

      // The plugin itself, called without the host's schema check in front of it.
      ++cases;
      StrictHost host(d.id);
      GuardedMessage message;
      const gaze_component_t *component = nullptr;
      const std::string who = std::string("component ") + d.id;
      const gaze_status_t status = call_plugin(who, "create_component", [&] {
         return factory.create_component(&factory, host.table(), d.id, "{not json", &component, message.get());
      });
      if (status == GAZE_OK) {
         if (component && component->destroy) call_plugin(who, "destroy", [&] { component->destroy(component); });
         fail_check(who + ": create_component accepts the malformed config '{not json'; it must return an error "
                          "(GAZE_ERROR_CONFIG) instead of guessing");
      }
      if (known_error(status) != status)
         fail_check(who + ": create_component refuses '{not json' with status " + std::to_string(status) +
                    ", which is no gaze_status_t");
      if (component) fail_check(who + ": create_component fails on '{not json' but sets the out pointer");
      if (!message.misuse().empty()) fail_check(who + ": create_component " + message.misuse());
      if (message.text().empty())
         fail_check(who + ": create_component refuses '{not json' without a message; say what is wrong with the config");
      require_no_host_problems(host);
   }
   return std::to_string(cases) + " bad configs refused: the host answers GAZE_ERROR_CONFIG naming the key, the "
                                  "plugin refuses malformed JSON with an error and a message";
}

std::string check_interface_tables(const std::string &path) {
   HostedPlugin plugin(path);
   if (plugin.components().empty()) skip_check("the plugin offers no component");
   const gaze_plugin_factory_t &factory = plugin.file()->factory();
   std::set<std::string> kinds;
   for (const ComponentRecord &record : plugin.components()) {
      const gaze_component_descriptor_t &d = *record.descriptor;
      RawInstance instance(factory, d, defaults_of(d));
      instance.init();
      const char *interface_id = kind_interface_id(d.kind);
      check_interface_table(d.kind, instance.get_interface(interface_id), instance.who());
      const std::string newer = std::string(interface_id).substr(0, std::string(interface_id).rfind('/')) + "/999";
      for (const std::string &unknown : {std::string(kUnknownInterfaceId), newer, std::string()})
         if (instance.get_interface(unknown.c_str()))
            fail_check(instance.who() + ": get_interface(\"" + unknown +
                       "\") returns a table; an interface the component does not implement must give NULL");
      instance.destroy();
      kinds.insert(kind_name(d.kind));
   }
   std::string kind_list;
   for (const std::string &k : kinds) kind_list += (kind_list.empty() ? "" : ", ") + k;
   return count_of(plugin.components().size(), "component", "components") + " (" + kind_list +
          "): the kind's interface has every function set; unknown and newer interface ids give NULL";
}

std::string check_no_exceptions(const std::string &path) {
   std::vector<std::string> escaped; // distinct messages
   size_t escapes = 0;
   size_t calls = 0;
   // Runs one hostile call. A plugin may refuse such input with a status; only an exception, which
   // call_plugin turns into GAZE_ERROR_PLUGIN_FAULT "threw a C++ exception", counts against it here.
   auto attempt = [&](auto &&call) {
      ++calls;
      try {
         call();
      } catch (const Error &e) {
         if (!is_escaped_exception(e)) return;
         ++escapes;
         if (std::find(escaped.begin(), escaped.end(), e.what()) == escaped.end() && escaped.size() < 8)
            escaped.push_back(e.what());
      } catch (const CheckFailed &) {
         // Not an exception out of the plugin; the check for that rule reports it.
      }
   };

   {
      // The raw calls first, and unloaded (deinit) before the host loads the file: init and deinit
      // run once per load, so the two must not overlap.
      RawPlugin raw(path);
      const gaze_plugin_factory_t &factory = raw.factory();
      const gaze_plugin_entry_t &entry = raw.entry();
      for (const char *id : {"", "gaze.validator.no-such-factory/1"})
         attempt([&] { call_plugin(raw.who(), "get_factory", [&] { return entry.get_factory(id); }); });
      attempt([&] {
         call_plugin(raw.who(), "get_component_descriptor", [&] { return factory.get_component_descriptor(&factory, ~0u); });
      });
      StrictHost unknown_host(kUnknownComponentId);
      attempt([&] {
         const gaze_component_t *component = nullptr;
         call_plugin(raw.who(), "create_component", [&] {
            return factory.create_component(&factory, unknown_host.table(), kUnknownComponentId, "{}", &component, nullptr);
         });
      });

      for (const gaze_component_descriptor_t *d : readable_descriptors(raw, factory)) {
         const std::string who = std::string("component ") + d->id;
         // "{}" is how a factory is told "all defaults"; the host usually spells them out, but need not.
         for (const char *config : {"{}", "{not json"}) {
            StrictHost host(d->id);
            const gaze_component_t *component = nullptr;
            gaze_status_t status = GAZE_ERROR_FAILED;
            attempt([&] {
               status = call_plugin(who, "create_component", [&] {
                  return factory.create_component(&factory, host.table(), d->id, config, &component, nullptr);
               });
            });
            if (status != GAZE_OK || !component) continue;
            if (component->init) attempt([&] { call_plugin(who, "init", [&] { return component->init(component, nullptr); }); });
            if (component->get_interface)
               for (const char *id : {"", kUnknownInterfaceId})
                  attempt([&] { call_plugin(who, "get_interface", [&] { return component->get_interface(component, id); }); });
            if (component->destroy) attempt([&] { call_plugin(who, "destroy", [&] { component->destroy(component); }); });
         }
      }
   }

   // Utilities through the host, as a run calls them, with unkind view sets.
   std::unique_ptr<HostedPlugin> hosted;
   try {
      hosted = std::make_unique<HostedPlugin>(path);
   } catch (const CheckSkipped &) {
      // The raw calls above are all that can be made; `loads` says why the host refuses.
   }
   if (hosted) {
      const std::vector<ViewSet> sets = hostile_view_sets();
      for (const ComponentRecord *record : hosted->of_kind(GAZE_KIND_UTILITY)) {
         std::unique_ptr<ComponentInstance> utility;
         attempt([&] { utility = hosted->host().create(record->descriptor->id, nullptr); });
         if (!utility) continue;
         for (const ViewSet &set : sets) {
            const gaze_utility_query_t query = make_query(set);
            const uint32_t capacity = query.view_count + 7; // more room than views: only view_count may be written
            std::vector<double> scores(capacity);
            attempt([&] { evaluate_utility(*utility, query, scores.data(), capacity); });
            // No message buffer at all, which a caller may pass.
            const auto *table = static_cast<const gaze_utility_t *>(utility->kind_interface());
            attempt([&] {
               uint32_t count = 0;
               auto guard = utility->call_guard();
               call_plugin(utility->id(), "evaluate", [&] {
                  return table->evaluate(&utility->component(), &query, scores.data(), capacity, &count, nullptr);
               });
            });
         }
      }
   }

   if (!escaped.empty()) {
      std::string text = count_of(escapes, "call", "calls") + " of " + std::to_string(calls) +
                         " let a C++ exception out: ";
      for (size_t i = 0; i < escaped.size(); ++i) text += (i ? "; " : "") + escaped[i];
      fail_check(text);
   }
   return std::to_string(calls) + " calls with hostile but legal inputs (no message buffer, \"{}\" and malformed "
                                  "configs, unknown ids, unkind view sets); no C++ exception escaped";
}

} // namespace gaze::validator
