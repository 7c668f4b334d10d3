#include "core/validator/report.h"

#include "core/plugin/plugin_call.h"

#include <gaze/version.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace gaze::validator {

namespace {

/// A report line is one line: a multi-line host message (a directory of refusals) is joined.
std::string one_line(const std::string &text) {
   std::string line;
   for (char c : text) {
      if (c == '\n') line += " | ";
      else if (c != '\r') line += c;
   }
   return line;
}

} // namespace

Summary summarize(const std::vector<NamedResult> &results) noexcept {
   Summary s;
   for (const NamedResult &r : results) {
      switch (r.result.status) {
      case CheckStatus::passed: ++s.passed; break;
      case CheckStatus::failed: ++s.failed; break;
      case CheckStatus::skipped: ++s.skipped; break;
      case CheckStatus::crashed: ++s.crashed; break;
      }
   }
   return s;
}

std::string summary_line(const Summary &s) {
   return std::to_string(s.passed) + " passed, " + std::to_string(s.failed) + " failed, " + std::to_string(s.skipped) +
          " skipped, " + std::to_string(s.crashed) + " crashed";
}

std::string text_line(const NamedResult &r, size_t name_width) {
   std::ostringstream line;
   line << std::left << std::setw(9) << check_status_name(r.result.status)
        << std::setw(static_cast<int>(name_width + 2)) << r.name << one_line(r.result.message);
   return line.str();
}

void print_text(std::ostream &out, const std::vector<NamedResult> &results) {
   size_t width = 0;
   for (const NamedResult &r : results) width = std::max(width, r.name.size());
   for (const NamedResult &r : results) out << text_line(r, width) << '\n';
   out << summary_line(summarize(results)) << '\n';
}

nlohmann::ordered_json report_json(const std::string &plugin_path, const std::vector<NamedResult> &results) {
   // Ordered: the document reads plugin, abi, checks, summary, as documented.
   nlohmann::ordered_json checks = nlohmann::ordered_json::array();
   for (const NamedResult &r : results)
      checks.push_back(nlohmann::ordered_json{{"name", r.name},
                        {"status", check_status_name(r.result.status)},
                        {"message", r.result.message},
                        {"duration_ms", r.result.duration_ms}});
   const Summary s = summarize(results);
   return nlohmann::ordered_json{{"plugin", plugin_path},
           {"abi", version_text(gaze_version_t GAZE_ABI_VERSION_INIT)},
           {"validator", GAZE_VALIDATOR_VERSION},
           {"checks", checks},
           {"summary", nlohmann::ordered_json{{"passed", s.passed}, {"failed", s.failed}, {"skipped", s.skipped},
                                              {"crashed", s.crashed}}}};
}

} // namespace gaze::validator
