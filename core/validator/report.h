#pragma once
/// @file report.h
/// @brief What gaze-validate prints: one line per check and a summary, or a JSON document.

#include "core/validator/check.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace gaze::validator {

/// @brief One check's name with its result.
struct NamedResult {
   std::string name;
   CheckResult result;
};

/// @brief How many results have each status.
struct Summary {
   size_t passed = 0, failed = 0, skipped = 0, crashed = 0;
};

Summary summarize(const std::vector<NamedResult> &results) noexcept;

/// @brief "9 passed, 0 failed, 3 skipped, 0 crashed".
std::string summary_line(const Summary &summary);

/// @brief The line `status  name  message` with names padded to `name_width`.
std::string text_line(const NamedResult &result, size_t name_width);

/// @brief Every text_line, then the summary line.
void print_text(std::ostream &out, const std::vector<NamedResult> &results);

/// @brief {plugin, abi, validator, checks: [{name, status, message, duration_ms}], summary: {...}}.
nlohmann::ordered_json report_json(const std::string &plugin_path, const std::vector<NamedResult> &results);

} // namespace gaze::validator
