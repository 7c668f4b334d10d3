#include "core/plugin/plugin_host.h"

#include "core/common/error.h"
#include "core/plugin/config_schema.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>

namespace gaze {

namespace fs = std::filesystem;

namespace {

/// The canonical path, so that two spellings of one file are one plugin.
std::string file_key(const std::string &path) {
   std::error_code ec;
   const fs::path canonical = fs::weakly_canonical(path, ec);
   return ec ? path : canonical.string();
}

/// The process's loaded plugin files, shared by every host: init once, deinit with the last user.
std::shared_ptr<const PluginFile> acquire_plugin_file(const std::string &key, const std::string &path) {
   static std::mutex mutex;
   static std::map<std::string, std::weak_ptr<const PluginFile>> files;
   std::lock_guard<std::mutex> lock(mutex);
   if (auto it = files.find(key); it != files.end())
      if (auto shared = it->second.lock()) return shared;
   auto plugin = std::make_shared<const PluginFile>(path);
   files[key] = plugin;
   return plugin;
}

/// Collects refusals so that one bad file does not hide the others; throws them together at the end.
class Refusals {
public:
   template <class Load>
   size_t attempt(Logger &logger, Load &&load) {
      try {
         return load();
      } catch (const Error &e) {
         if (status_ == GAZE_OK) status_ = e.status();
         messages_ += std::string(messages_.empty() ? "" : "\n") + e.what();
         logger.log(GAZE_LOG_WARNING, "gaze", e.what());
         return 0;
      }
   }
   void throw_if_any() const {
      if (status_ != GAZE_OK) fail(status_, messages_);
   }

private:
   gaze_status_t status_ = GAZE_OK;
   std::string messages_;
};

} // namespace

PluginHost::PluginHost(std::shared_ptr<Logger> logger) : logger_(std::move(logger)) {}

PluginHost::~PluginHost() {
   components_.clear();
   while (!plugins_.empty()) plugins_.pop_back();
}

const ComponentRecord *PluginHost::find(const std::string &id) const noexcept {
   for (const ComponentRecord &record : components_)
      if (id == record.descriptor->id) return &record;
   return nullptr;
}

size_t PluginHost::load(const std::string &path) {
   std::error_code ec;
   if (path.empty()) fail(GAZE_ERROR_INVALID_ARGUMENT, "plugin path is empty");
   if (!fs::is_directory(path, ec)) return load_file(path);

   std::vector<std::string> files;
   for (const fs::directory_entry &entry : fs::directory_iterator(path, ec))
      if (entry.path().extension() == ".so" && !fs::is_directory(entry.path(), ec)) files.push_back(entry.path().string());
   if (ec) fail(GAZE_ERROR_IO, "plugin directory " + path + " cannot be read: " + ec.message());
   std::sort(files.begin(), files.end());

   size_t added = 0;
   Refusals refusals;
   for (const std::string &file : files) added += refusals.attempt(*logger_, [&] { return load_file(file); });
   refusals.throw_if_any();
   return added;
}

size_t PluginHost::load_directories(const std::vector<std::string> &directories) {
   size_t added = 0;
   Refusals refusals;
   std::error_code ec;
   for (const std::string &dir : directories)
      if (fs::is_directory(dir, ec)) added += refusals.attempt(*logger_, [&] { return load(dir); });
   refusals.throw_if_any();
   return added;
}

size_t PluginHost::load_file(const std::string &path) {
   const std::string key = file_key(path);
   for (const auto &plugin : plugins_)
      if (file_key(plugin->path()) == key) return 0;

   std::shared_ptr<const PluginFile> plugin = acquire_plugin_file(key, path);
   for (const gaze_component_descriptor_t *d : plugin->descriptors())
      if (const ComponentRecord *existing = find(d->id))
         fail(GAZE_ERROR_LOAD, std::string("plugin ") + path + ": component id \"" + d->id +
                                   "\" is already provided by " + existing->plugin->path() +
                                   "; remove one of the two files from the plugin path or give the component a new id");
   for (const gaze_component_descriptor_t *d : plugin->descriptors()) {
      std::string features;
      for (size_t i = 0; d->features[i]; ++i) features += std::string(features.empty() ? "" : " ") + d->features[i];
      components_.push_back({d, plugin.get(), features, params_as_json(*d).dump()});
   }
   const size_t added = plugin->descriptors().size();
   logger_->log(GAZE_LOG_DEBUG, "gaze", "loaded " + path + " (" + std::to_string(added) + " components)");
   plugins_.push_back(std::move(plugin));
   return added;
}

std::unique_ptr<ComponentInstance> PluginHost::create(const std::string &id, const char *config_json) const {
   const ComponentRecord *record = find(id);
   if (!record) {
      std::string known;
      for (const ComponentRecord &r : components_) known += std::string(known.empty() ? "" : ", ") + r.descriptor->id;
      fail(GAZE_ERROR_NOT_FOUND, "no component \"" + id + "\" is loaded (loaded: " + (known.empty() ? "none" : known) +
                                     "); load its plugin first or check GAZE_PLUGIN_PATH");
   }
   return std::make_unique<ComponentInstance>(*record->plugin, *record->descriptor,
                                              effective_config(*record->descriptor, config_json), logger_);
}

} // namespace gaze
