#include "core/validator/check.h"

#include "core/common/error.h"

#include <chrono>

namespace gaze::validator {

const char *check_status_name(CheckStatus status) noexcept {
   switch (status) {
   case CheckStatus::passed: return "passed";
   case CheckStatus::failed: return "failed";
   case CheckStatus::skipped: return "skipped";
   case CheckStatus::crashed: return "crashed";
   }
   return "failed";
}

void skip_check(const std::string &reason) { throw CheckSkipped(reason); }

void fail_check(const std::string &what) { throw CheckFailed(what); }

std::string count_of(size_t count, const char *one, const char *many) {
   return std::to_string(count) + " " + (count == 1 ? one : many);
}

const Check *find_check(const std::string &name) noexcept {
   for (const Check &check : all_checks())
      if (name == check.name) return &check;
   return nullptr;
}

CheckResult run_check_here(const Check &check, const std::string &plugin_path) {
   const auto start = std::chrono::steady_clock::now();
   CheckResult result;
   try {
      result.message = check.run(plugin_path);
      result.status = CheckStatus::passed;
   } catch (const CheckSkipped &e) {
      result = {CheckStatus::skipped, e.what()};
   } catch (const CheckFailed &e) {
      result = {CheckStatus::failed, e.what()};
   } catch (const Error &e) {
      // The host's own refusals and fault reports already name the plugin, the rule and the fix.
      result = {CheckStatus::failed, std::string(e.what()) + " [" + status_name(e.status()) + "]"};
   } catch (const std::exception &e) {
      result = {CheckStatus::failed, std::string("unexpected exception in the check: ") + e.what()};
   } catch (...) {
      result = {CheckStatus::failed, "unexpected non-standard exception in the check"};
   }
   result.duration_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
   return result;
}

} // namespace gaze::validator
