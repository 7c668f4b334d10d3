#include "core/validator/strict_host.h"

#include "core/common/log.h"
#include "core/plugin/host_services.h"
#include "core/validator/check.h"

#include <gaze/host/log.h>
#include <gaze/host/world.h>

#include <algorithm>
#include <cstring>

namespace gaze::validator {

namespace {

std::mutex g_registry_mutex;
std::vector<const StrictHost *> g_live_hosts;
std::vector<std::string> g_orphan_problems;

void record_orphan(const std::string &problem) {
   std::lock_guard<std::mutex> lock(g_registry_mutex);
   if (g_orphan_problems.size() < 32) g_orphan_problems.push_back(problem);
}

/// A log message must be text a person can read: UTF-8, which the ABI promises.
bool is_utf8(const char *text) {
   const auto *s = reinterpret_cast<const unsigned char *>(text);
   while (*s) {
      int follow = 0;
      if (*s < 0x80) follow = 0;
      else if ((*s & 0xe0) == 0xc0 && *s >= 0xc2) follow = 1;
      else if ((*s & 0xf0) == 0xe0) follow = 2;
      else if ((*s & 0xf8) == 0xf0 && *s <= 0xf4) follow = 3;
      else return false;
      ++s;
      for (int i = 0; i < follow; ++i, ++s)
         if ((*s & 0xc0) != 0x80) return false;
   }
   return true;
}

const StrictHost *checked_owner(const gaze_host_t *host, const char *function) {
   if (!host) {
      record_orphan(std::string(function) + " was called with a NULL host pointer");
      return nullptr;
   }
   const StrictHost *owner = StrictHost::owner_of(host);
   if (!owner) record_orphan(std::string(function) + " was called with a host pointer that is no live host table");
   else if (owner->table() != host)
      owner->record(std::string(function) + " was called with a copy of the host table, not the table itself");
   return owner;
}

void strict_log(const gaze_host_t *host, gaze_log_severity_t severity, const char *message) {
   const StrictHost *owner = checked_owner(host, "log()");
   if (!owner) return;
   if (severity < GAZE_LOG_DEBUG || severity > GAZE_LOG_ERROR)
      owner->record("log() was called with severity " + std::to_string(severity) + ", which is no gaze_log_severity_t");
   if (!message) {
      owner->record("log() was called with a NULL message; the message must be NUL-terminated UTF-8 text");
      return;
   }
   if (!is_utf8(message)) owner->record("log() was called with a message that is not valid UTF-8");
   owner->record_log(std::string(severity_name(severity)) + ": " + message);
}

const gaze_host_log_t kStrictLog = {strict_log};

const void *strict_get_extension(const gaze_host_t *host, const char *extension_id) {
   const StrictHost *owner = checked_owner(host, "get_extension()");
   if (!extension_id) {
      if (owner) owner->record("get_extension() was called with a NULL extension id");
      return nullptr;
   }
   if (std::strcmp(extension_id, GAZE_HOST_LOG_ID) == 0) return &kStrictLog;
   // The validator has no world model: the host's own table answers GAZE_ERROR_NOT_AVAILABLE.
   return host_extension(extension_id);
}

} // namespace

StrictHost::StrictHost(std::string component_id) : component_id_(std::move(component_id)) {
   table_ = gaze_host_t{GAZE_ABI_VERSION_INIT, this, "gaze-validate", "gaze", GAZE_VALIDATOR_VERSION,
                        strict_get_extension};
   pristine_ = table_;
   std::lock_guard<std::mutex> lock(g_registry_mutex);
   g_live_hosts.push_back(this);
}

StrictHost::~StrictHost() {
   std::lock_guard<std::mutex> lock(g_registry_mutex);
   g_live_hosts.erase(std::remove(g_live_hosts.begin(), g_live_hosts.end(), this), g_live_hosts.end());
}

const StrictHost *StrictHost::owner_of(const gaze_host_t *host) noexcept {
   std::lock_guard<std::mutex> lock(g_registry_mutex);
   for (const StrictHost *h : g_live_hosts)
      if (h->table() == host) return h;
   // A copy of a table still carries host_data; only compare it with live hosts, never dereference it.
   for (const StrictHost *h : g_live_hosts)
      if (host->host_data == h) return h;
   return nullptr;
}

void StrictHost::record(const std::string &problem) const {
   std::lock_guard<std::mutex> lock(mutex_);
   if (std::find(problems_.begin(), problems_.end(), problem) == problems_.end() && problems_.size() < 32)
      problems_.push_back(problem);
}

void StrictHost::record_log(const std::string &line) const {
   std::lock_guard<std::mutex> lock(mutex_);
   if (log_lines_.size() < 1000) log_lines_.push_back(line);
}

std::vector<std::string> StrictHost::problems() const {
   std::vector<std::string> all;
   {
      std::lock_guard<std::mutex> lock(mutex_);
      all = problems_;
   }
   // The table is const to the component; comparing field by field sees a component that cast that away.
   if (magic_ != kMagic) all.push_back("the host's memory next to the host table was overwritten");
   if (table_.host_data != pristine_.host_data)
      all.push_back("the component changed host_data of its host table; host_data is reserved for the host");
   if (std::memcmp(&table_.abi_version, &pristine_.abi_version, sizeof table_.abi_version) != 0 ||
       table_.name != pristine_.name || table_.vendor != pristine_.vendor || table_.version != pristine_.version ||
       table_.get_extension != pristine_.get_extension)
      all.push_back("the component wrote to its host table; components must not write to it");
   for (std::string &p : all) p = component_id_ + ": " + p;
   return all;
}

std::vector<std::string> StrictHost::log_lines() const {
   std::lock_guard<std::mutex> lock(mutex_);
   return log_lines_;
}

std::vector<std::string> StrictHost::orphan_problems() {
   std::lock_guard<std::mutex> lock(g_registry_mutex);
   return g_orphan_problems;
}

void require_no_host_problems(const StrictHost &host) {
   std::vector<std::string> problems = host.problems();
   for (const std::string &p : StrictHost::orphan_problems()) problems.push_back(p);
   if (problems.empty()) return;
   std::string text = "the strict host saw the component misuse it: ";
   for (size_t i = 0; i < problems.size(); ++i) text += (i ? "; " : "") + problems[i];
   fail_check(text);
}

} // namespace gaze::validator
