#pragma once
/// @file check.h
/// @brief One conformance check of gaze-validate: its name, what it verifies, and what it found.

#include <stdexcept>
#include <string>
#include <vector>

namespace gaze::validator {

/// @brief How a check ended. `crashed` is decided by the parent: the check's process died or hung.
enum class CheckStatus { passed, failed, skipped, crashed };

/// @brief "passed", "failed", "skipped", "crashed".
const char *check_status_name(CheckStatus status) noexcept;

/// @brief The outcome of one check, as printed and as sent from the check's process to the parent.
struct CheckResult {
   CheckStatus status = CheckStatus::failed;
   std::string message;
   double duration_ms = 0.0;
};

/// @brief Thrown by a check body to end it as `skipped`; the message is the reason.
class CheckSkipped : public std::runtime_error {
public:
   using std::runtime_error::runtime_error;
};

/// @brief Thrown by a check body to end it as `failed`; the message says which rule broke and how.
class CheckFailed : public std::runtime_error {
public:
   using std::runtime_error::runtime_error;
};

/// @brief Ends the running check as skipped.
[[noreturn]] void skip_check(const std::string &reason);

/// @brief Ends the running check as failed.
[[noreturn]] void fail_check(const std::string &what);

/// @brief A named conformance rule and the code that verifies it.
struct Check {
   const char *name;         ///< kebab-case, what `--check` takes
   const char *description;  ///< one sentence, what `--list` prints
   /// Loads the plugin itself (fresh, so every check sees a just-loaded plugin) and returns the
   /// `passed` message; ends otherwise by throwing CheckSkipped, CheckFailed or gaze::Error.
   std::string (*run)(const std::string &plugin_path);
};

/// @brief Every check, in the order they run.
const std::vector<Check> &all_checks();

/// @brief The check called `name`, or nullptr.
const Check *find_check(const std::string &name) noexcept;

/// @brief "1 view", "34 views": `count` with the noun that fits it.
std::string count_of(size_t count, const char *one, const char *many);

/// @brief Runs `check` in this process and turns whatever it throws into a result; only a crash
/// or a hang of the plugin escapes (that is what isolation.h is for).
CheckResult run_check_here(const Check &check, const std::string &plugin_path);

} // namespace gaze::validator
