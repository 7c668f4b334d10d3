#pragma once
/// @file strict_host.h
/// @brief The host table gaze-validate hands a component: it answers like the real host and writes
/// down every way the component misuses it (like clap-validator's host).

#include <gaze/host.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace gaze::validator {

/// @brief One component instance's own gaze_host_t, checking the calls the component makes into it:
/// a NULL or non-UTF-8 log message, an unknown severity, a NULL extension id, a host pointer that is
/// not the table it was given, and a table (host_data included) changed behind the host's back.
/// The table lives at a fixed address, so a StrictHost is neither copied nor moved. [thread-safe]
class StrictHost {
public:
   /// @brief `component_id` names the instance in the problems recorded.
   explicit StrictHost(std::string component_id);
   ~StrictHost();
   StrictHost(const StrictHost &) = delete;
   StrictHost &operator=(const StrictHost &) = delete;

   /// @brief What to pass to create_component.
   const gaze_host_t *table() const noexcept { return &table_; }

   /// @brief Every misuse seen so far, and whether the table still holds what the host put there.
   std::vector<std::string> problems() const;

   /// @brief The log messages the component sent, "severity: text".
   std::vector<std::string> log_lines() const;

   /// @brief Misuses of host tables that belong to no live StrictHost (a stale or forged pointer).
   static std::vector<std::string> orphan_problems();

   /// @brief Called by the table's callbacks.
   void record(const std::string &problem) const;
   void record_log(const std::string &line) const;
   /// @brief The StrictHost whose table is `host`, or whose table `host` copies; nullptr if none.
   static const StrictHost *owner_of(const gaze_host_t *host) noexcept;

private:
   /// Marks host_data as ours, so a plugin scribbling over it is seen.
   static constexpr uint64_t kMagic = 0x67617a652d76616cULL; // "gaze-val"

   uint64_t magic_ = kMagic;
   std::string component_id_;
   gaze_host_t table_{};
   gaze_host_t pristine_{};
   mutable std::mutex mutex_;
   mutable std::vector<std::string> problems_;
   mutable std::vector<std::string> log_lines_;
};

/// @brief Throws CheckFailed listing the problems of `host` and the orphan problems, if any.
void require_no_host_problems(const StrictHost &host);

} // namespace gaze::validator
