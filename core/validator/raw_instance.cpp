#include "core/validator/raw_instance.h"

#include "core/common/error.h"
#include "core/plugin/plugin_call.h"
#include "core/validator/check.h"
#include "core/validator/guarded_message.h"

namespace gaze::validator {

RawInstance::RawInstance(const gaze_plugin_factory_t &factory, const gaze_component_descriptor_t &descriptor,
                         const std::string &config_json)
    : who_(std::string("component ") + descriptor.id), host_(std::make_unique<StrictHost>(descriptor.id)) {
   GuardedMessage message;
   const gaze_status_t status = call_plugin(who_, "create_component", [&] {
      return factory.create_component(&factory, host_->table(), descriptor.id, config_json.c_str(), &component_,
                                      message.get());
   });
   if (status != GAZE_OK) {
      const std::string leaked = component_ ? " (and set the out pointer although it failed)" : "";
      component_ = nullptr;
      fail_check(who_ + ": create_component with config " + config_json + " failed with " + status_name(status) + ": " +
                 (message.text().empty() ? "(no message)" : message.text()) + leaked);
   }
   if (!component_) fail_check(who_ + ": create_component returned GAZE_OK and no instance");
   if (!component_->destroy) {
      component_ = nullptr;
      fail_check(who_ + ": the instance has a NULL destroy, so it can never be freed");
   }
   std::string problem;
   if (!message.untouched()) problem = "create_component wrote the message buffer although it succeeded";
   else if (!gaze_version_is_compatible(component_->abi_version))
      problem = "the instance is stamped with ABI " + version_text(component_->abi_version) + ", the host implements " +
                version_text(gaze_version_t GAZE_ABI_VERSION_INIT);
   else if (component_->descriptor != &descriptor)
      problem = "the instance points to another descriptor than the one it was created from";
   else if (!component_->init) problem = "the instance has a NULL init";
   else if (!component_->get_interface) problem = "the instance has a NULL get_interface";
   if (!problem.empty()) {
      destroy_instance();
      fail_check(who_ + ": " + problem);
   }
}

RawInstance::~RawInstance() {
   try {
      destroy_instance();
   } catch (...) {
      // Unwinding already carries the verdict.
   }
}

void RawInstance::init() {
   GuardedMessage message;
   const gaze_status_t status = call_plugin(who_, "init", [&] { return component_->init(component_, message.get()); });
   if (status != GAZE_OK)
      fail_check(who_ + ": init failed with " + status_name(status) + ": " +
                 (message.text().empty() ? "(no message)" : message.text()));
   if (!message.untouched()) fail_check(who_ + ": init wrote the message buffer although it succeeded");
}

const void *RawInstance::get_interface(const char *interface_id) const {
   return call_plugin(who_, "get_interface", [&] { return component_->get_interface(component_, interface_id); });
}

void RawInstance::destroy_instance() {
   if (!component_) return;
   const gaze_component_t *component = component_;
   component_ = nullptr;
   call_plugin(who_, "destroy", [&] { component->destroy(component); });
}

void RawInstance::destroy() {
   destroy_instance();
   require_no_host_problems(*host_);
}

} // namespace gaze::validator
