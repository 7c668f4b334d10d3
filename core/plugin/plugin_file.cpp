#include "core/plugin/plugin_file.h"

#include "core/common/message.h"
#include "core/plugin/config_schema.h"
#include "core/plugin/plugin_call.h"

#include <gaze/ext/camera.h>
#include <gaze/ext/grasp_synthesizer.h>
#include <gaze/ext/robot.h>
#include <gaze/ext/utility.h>

#include <cctype>
#include <set>

namespace gaze {

const char *kind_name(gaze_component_kind_t kind) noexcept {
   switch (kind) {
   case GAZE_KIND_UTILITY: return "utility";
   case GAZE_KIND_GRASP_SYNTHESIZER: return "grasp-synthesizer";
   case GAZE_KIND_CAMERA: return "camera";
   case GAZE_KIND_ROBOT: return "robot";
   default: return "invalid";
   }
}

const char *kind_interface_id(gaze_component_kind_t kind) noexcept {
   switch (kind) {
   case GAZE_KIND_UTILITY: return GAZE_UTILITY_ID;
   case GAZE_KIND_GRASP_SYNTHESIZER: return GAZE_GRASP_SYNTHESIZER_ID;
   case GAZE_KIND_CAMERA: return GAZE_CAMERA_ID;
   case GAZE_KIND_ROBOT: return GAZE_ROBOT_ID;
   default: return nullptr;
   }
}

namespace {

/// Reverse-DNS: at least two dot-separated labels of [a-z0-9_-], starting with a letter or digit.
bool is_reverse_dns(const std::string &id) {
   if (id.empty() || id.size() > 200) return false;
   size_t labels = 0;
   size_t start = 0;
   while (start <= id.size()) {
      size_t end = id.find('.', start);
      if (end == std::string::npos) end = id.size();
      if (end == start) return false;
      if (!std::isalnum(static_cast<unsigned char>(id[start]))) return false;
      for (size_t i = start; i < end; ++i) {
         const unsigned char c = static_cast<unsigned char>(id[i]);
         if (!(std::islower(c) || std::isdigit(c) || c == '-' || c == '_')) return false;
      }
      ++labels;
      start = end + 1;
   }
   return labels >= 2;
}

bool has_text(const char *s) { return s && *s; }

} // namespace

void check_descriptor(const gaze_component_descriptor_t *d, const std::string &path, uint32_t index) {
   const std::string where = "plugin " + path + ": component descriptor " + std::to_string(index);
   if (!d) fail(GAZE_ERROR_PLUGIN_FAULT, where + " is NULL although the factory counts it");
   if (!gaze_version_is_compatible(d->abi_version))
      fail(GAZE_ERROR_ABI_MISMATCH, where + " is stamped with ABI " + version_text(d->abi_version) +
                                        ", the host implements " + version_text(gaze_version_t GAZE_ABI_VERSION_INIT) +
                                        "; rebuild the plugin against this gaze");
   if (!has_text(d->id)) fail(GAZE_ERROR_PLUGIN_FAULT, where + " has no id");
   const std::string named = "plugin " + path + ": component \"" + d->id + "\"";
   if (!is_reverse_dns(d->id))
      fail(GAZE_ERROR_PLUGIN_FAULT, named + ": id must be reverse-DNS in lower case, like \"org.example.utility.name\"");
   if (!kind_interface_id(d->kind))
      fail(GAZE_ERROR_PLUGIN_FAULT, named + ": invalid kind " + std::to_string(d->kind));
   if (!has_text(d->name)) fail(GAZE_ERROR_PLUGIN_FAULT, named + ": descriptor has no name");
   if (!has_text(d->version)) fail(GAZE_ERROR_PLUGIN_FAULT, named + ": descriptor has no version");
   if (!d->description) fail(GAZE_ERROR_PLUGIN_FAULT, named + ": descriptor has no description");
   if (!d->features) fail(GAZE_ERROR_PLUGIN_FAULT, named + ": features is NULL; use a list holding only NULL");
   for (size_t i = 0; d->features[i]; ++i)
      if (i > 64) fail(GAZE_ERROR_PLUGIN_FAULT, named + ": features list has no NULL terminator within 64 entries");
   try {
      check_param_descriptors(*d);
   } catch (const Error &e) {
      fail(e.status(), "plugin " + path + ": " + e.what());
   }
}

PluginFile::PluginFile(const std::string &path) : library_(path) {
   check_entry();
   MessageBuffer message;
   const gaze_status_t status =
      call_plugin("plugin " + path, "init", [&] { return entry_->init(path.c_str(), message.get()); });
   if (status != GAZE_OK)
      fail(GAZE_ERROR_LOAD, "plugin " + path + ": init failed with " + status_name(status) + ": " +
                                message.text_or("(no message)"));
   try {
      load_descriptors();
   } catch (...) {
      call_plugin("plugin " + path, "deinit", [&] { entry_->deinit(); });
      throw;
   }
}

PluginFile::~PluginFile() {
   try {
      call_plugin("plugin " + path(), "deinit", [&] { entry_->deinit(); });
   } catch (...) {
      // A plugin failing while it is unloaded has nothing left to affect.
   }
}

void PluginFile::check_entry() {
   const std::string &file = library_.path();
   entry_ = static_cast<const gaze_plugin_entry_t *>(library_.symbol(GAZE_PLUGIN_ENTRY_SYMBOL));
   if (!entry_)
      fail(GAZE_ERROR_LOAD, "plugin " + file + " does not export the symbol \"" GAZE_PLUGIN_ENTRY_SYMBOL
                            "\"; define `GAZE_PLUGIN_EXPORT const gaze_plugin_entry_t gaze_plugin_entry` "
                            "(or use GAZE_SDK_PLUGIN from plugins/sdk)");
   if (!gaze_version_is_compatible(entry_->abi_version))
      fail(GAZE_ERROR_ABI_MISMATCH, "plugin " + file + " was built for gaze plugin ABI " +
                                        version_text(entry_->abi_version) + ", but this host implements ABI " +
                                        version_text(gaze_version_t GAZE_ABI_VERSION_INIT) +
                                        "; rebuild the plugin against this gaze's headers");
   const char *missing = !entry_->init ? "init" : !entry_->deinit ? "deinit" : !entry_->get_factory ? "get_factory" : nullptr;
   if (missing)
      fail(GAZE_ERROR_PLUGIN_FAULT, "plugin " + file + ": gaze_plugin_entry." + missing +
                                        " is NULL; every entry function must be set");
}

void PluginFile::load_descriptors() {
   const std::string &file = library_.path();
   factory_ = static_cast<const gaze_plugin_factory_t *>(
      call_plugin("plugin " + file, "get_factory", [&] { return entry_->get_factory(GAZE_PLUGIN_FACTORY_ID); }));
   if (!factory_)
      fail(GAZE_ERROR_PLUGIN_FAULT, "plugin " + file + ": get_factory(\"" GAZE_PLUGIN_FACTORY_ID "\") returned NULL");
   const char *missing = !factory_->get_component_count        ? "get_component_count"
                         : !factory_->get_component_descriptor ? "get_component_descriptor"
                         : !factory_->create_component         ? "create_component"
                                                               : nullptr;
   if (missing)
      fail(GAZE_ERROR_PLUGIN_FAULT, "plugin " + file + ": factory function " + missing + " is NULL");
   const uint32_t count =
      call_plugin("plugin " + file, "get_component_count", [&] { return factory_->get_component_count(factory_); });
   if (count > 4096) fail(GAZE_ERROR_PLUGIN_FAULT, "plugin " + file + " claims " + std::to_string(count) + " components");
   std::set<std::string> ids;
   for (uint32_t i = 0; i < count; ++i) {
      const gaze_component_descriptor_t *d = call_plugin(
         "plugin " + file, "get_component_descriptor", [&] { return factory_->get_component_descriptor(factory_, i); });
      check_descriptor(d, file, i);
      if (!ids.insert(d->id).second)
         fail(GAZE_ERROR_PLUGIN_FAULT, "plugin " + file + " lists component \"" + d->id + "\" twice");
      descriptors_.push_back(d);
   }
}

} // namespace gaze
