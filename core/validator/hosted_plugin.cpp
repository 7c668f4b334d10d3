#include "core/validator/hosted_plugin.h"

#include "core/common/error.h"
#include "core/validator/check.h"

#include <cstring>

namespace gaze::validator {

namespace {
void drop(void *, gaze_log_severity_t, const char *, const char *) {}
} // namespace

std::shared_ptr<Logger> silent_logger() {
   auto logger = std::make_shared<Logger>();
   logger->set_destination(&drop, nullptr, GAZE_LOG_DEBUG);
   return logger;
}

HostedPlugin::HostedPlugin(const std::string &path) : host_(std::make_unique<PluginHost>(silent_logger())) {
   try {
      host_->load(path);
   } catch (const Error &) {
      skip_check("the host refuses this plugin, see `loads`");
   }
}

std::vector<const ComponentRecord *> HostedPlugin::of_kind(gaze_component_kind_t kind) const {
   std::vector<const ComponentRecord *> records;
   for (const ComponentRecord &record : components())
      if (record.descriptor->kind == kind) records.push_back(&record);
   return records;
}

const PluginFile *HostedPlugin::file() const noexcept {
   return components().empty() ? nullptr : components().front().plugin;
}

bool has_feature(const gaze_component_descriptor_t &descriptor, const char *feature) noexcept {
   for (size_t i = 0; descriptor.features && descriptor.features[i]; ++i)
      if (std::strcmp(descriptor.features[i], feature) == 0) return true;
   return false;
}

} // namespace gaze::validator
