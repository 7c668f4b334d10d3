#include "core/plugin/component_instance.h"

#include "core/common/message.h"
#include "core/plugin/plugin_call.h"
#include "core/plugin/plugin_file.h"

#include <gaze/ext/camera.h>
#include <gaze/ext/grasp_synthesizer.h>
#include <gaze/ext/robot.h>
#include <gaze/ext/utility.h>

#include <cstring>

namespace gaze {

void check_interface_table(gaze_component_kind_t kind, const void *table, const std::string &who) {
   const char *interface_id = kind_interface_id(kind);
   if (!table) fail(GAZE_ERROR_PLUGIN_FAULT, who + ": get_interface(\"" + interface_id + "\") returned NULL for a " +
                                             kind_name(kind) + " component");
   const char *missing = nullptr;
   switch (kind) {
   case GAZE_KIND_UTILITY:
      if (!static_cast<const gaze_utility_t *>(table)->evaluate) missing = "evaluate";
      break;
   case GAZE_KIND_GRASP_SYNTHESIZER:
      if (!static_cast<const gaze_grasp_synthesizer_t *>(table)->plan) missing = "plan";
      break;
   case GAZE_KIND_CAMERA: {
      const auto *camera = static_cast<const gaze_camera_t *>(table);
      missing = !camera->get_intrinsics ? "get_intrinsics" : !camera->capture ? "capture" : nullptr;
      break;
   }
   case GAZE_KIND_ROBOT: {
      const auto *robot = static_cast<const gaze_robot_t *>(table);
      missing = !robot->is_reachable ? "is_reachable" : !robot->execute_grasp ? "execute_grasp" : nullptr;
      break;
   }
   default: break;
   }
   if (missing) fail(GAZE_ERROR_PLUGIN_FAULT, who + ": interface \"" + interface_id + "\" has NULL function " + missing);
}

ComponentInstance::ComponentInstance(const PluginFile &plugin, const gaze_component_descriptor_t &descriptor,
                                     nlohmann::json config, std::shared_ptr<const Logger> logger)
    : plugin_(plugin), descriptor_(descriptor), host_data_{descriptor.id, std::move(logger)},
      host_(make_host_table(&host_data_)), config_json_(config.dump()) {
   const std::string who = "component " + id() + " (" + plugin.path() + ")";
   for (size_t i = 0; descriptor.features[i]; ++i)
      if (std::strcmp(descriptor.features[i], GAZE_FEATURE_REENTRANT) == 0) reentrant_ = true;

   MessageBuffer message;
   const gaze_plugin_factory_t &factory = plugin.factory();
   const gaze_status_t status = call_plugin(who, "create_component", [&] {
      return factory.create_component(&factory, &host_, descriptor.id, config_json_.c_str(), &component_, message.get());
   });
   if (status != GAZE_OK) {
      if (component_) fail(GAZE_ERROR_PLUGIN_FAULT, who + ": create_component failed but returned an instance");
      fail(known_error(status), id() + ": " + message.text_or(std::string("create failed with ") + status_name(status)));
   }
   if (!component_) fail(GAZE_ERROR_PLUGIN_FAULT, who + ": create_component returned GAZE_OK and no instance");
   if (!component_->destroy) fail(GAZE_ERROR_PLUGIN_FAULT, who + ": instance has NULL destroy (instance leaked)");
   try {
      if (!gaze_version_is_compatible(component_->abi_version))
         fail(GAZE_ERROR_ABI_MISMATCH, who + ": instance is stamped with ABI " + version_text(component_->abi_version) +
                                           ", the host implements " + version_text(gaze_version_t GAZE_ABI_VERSION_INIT));
      if (!component_->init || !component_->get_interface)
         fail(GAZE_ERROR_PLUGIN_FAULT, who + ": instance has NULL " + (!component_->init ? "init" : "get_interface"));
      if (component_->descriptor != &descriptor)
         fail(GAZE_ERROR_PLUGIN_FAULT, who + ": instance points to another descriptor than the one it was created from");
      const gaze_status_t init_status = call_plugin(who, "init", [&] { return component_->init(component_, message.get()); });
      if (init_status != GAZE_OK)
         fail(known_error(init_status), id() + ": init failed: " + message.text_or(status_name(init_status)));
      interface_ = call_plugin(who, "get_interface", [&] {
         return component_->get_interface(component_, kind_interface_id(descriptor.kind));
      });
      check_interface_table(descriptor.kind, interface_, who);
   } catch (...) {
      try {
         call_plugin(who, "destroy", [&] { component_->destroy(component_); });
      } catch (...) {
      }
      throw;
   }
}

ComponentInstance::~ComponentInstance() {
   try {
      call_plugin("component " + id(), "destroy", [&] { component_->destroy(component_); });
   } catch (const std::exception &e) {
      host_data_.logger->log(GAZE_LOG_ERROR, "gaze", e.what());
   }
}

const std::string &ComponentInstance::plugin_path() const noexcept { return plugin_.path(); }

bool ComponentInstance::has_feature(const char *feature) const noexcept {
   for (size_t i = 0; descriptor_.features[i]; ++i)
      if (std::strcmp(descriptor_.features[i], feature) == 0) return true;
   return false;
}

std::unique_lock<std::mutex> ComponentInstance::call_guard() const {
   return reentrant_ ? std::unique_lock<std::mutex>() : std::unique_lock<std::mutex>(call_mutex_);
}

} // namespace gaze
