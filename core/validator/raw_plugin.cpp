#include "core/validator/raw_plugin.h"

#include "core/common/error.h"
#include "core/plugin/plugin_call.h"
#include "core/validator/check.h"
#include "core/validator/guarded_message.h"

namespace gaze::validator {

RawPlugin::RawPlugin(const std::string &path) : path_(path) {
   try {
      library_ = std::make_unique<SharedLibrary>(path);
   } catch (const Error &) {
      skip_check("the file does not load, see `loads`");
   }
   entry_ = static_cast<const gaze_plugin_entry_t *>(library_->symbol(GAZE_PLUGIN_ENTRY_SYMBOL));
   if (!entry_) skip_check("the file exports no " GAZE_PLUGIN_ENTRY_SYMBOL ", see `loads`");
   if (!gaze_version_is_compatible(entry_->abi_version))
      skip_check("the entry is stamped with ABI " + version_text(entry_->abi_version) +
                 ", whose layout this validator cannot read; see `loads`");
}

RawPlugin::~RawPlugin() {
   if (!initialised_ || !entry_->deinit) return;
   try {
      call_plugin(who(), "deinit", [&] { entry_->deinit(); });
   } catch (...) {
      // The check's verdict is already made; a throwing deinit is no-exceptions' business.
   }
}

void RawPlugin::init() {
   if (initialised_) return;
   if (!entry_->init) skip_check("gaze_plugin_entry.init is NULL, see `entry-functions`");
   GuardedMessage message;
   const gaze_status_t status = call_plugin(who(), "init", [&] { return entry_->init(path_.c_str(), message.get()); });
   if (status != GAZE_OK)
      skip_check(std::string("the plugin's init fails with ") + status_name(status) + ": " +
                 (message.text().empty() ? "(no message)" : message.text()) + "; see `loads`");
   initialised_ = true;
}

const gaze_plugin_factory_t &RawPlugin::factory() {
   init();
   if (!entry_->get_factory) skip_check("gaze_plugin_entry.get_factory is NULL, see `entry-functions`");
   const auto *factory = static_cast<const gaze_plugin_factory_t *>(
      call_plugin(who(), "get_factory", [&] { return entry_->get_factory(GAZE_PLUGIN_FACTORY_ID); }));
   if (!factory) skip_check("get_factory(\"" GAZE_PLUGIN_FACTORY_ID "\") returns NULL, see `entry-functions`");
   if (!factory->get_component_count || !factory->get_component_descriptor || !factory->create_component)
      skip_check("a factory function is NULL, see `factory-consistency`");
   return *factory;
}

} // namespace gaze::validator
