#pragma once
/// @file isolation.h
/// @brief Runs a check in a forked child, so a plugin that crashes, aborts or hangs yields a
/// `crashed` result instead of taking the validator down.

#include "core/validator/check.h"

#include <string>

namespace gaze::validator {

/// @brief Forks; the child loads the plugin fresh, runs `check`, sends its result through a pipe and
/// _exits. The parent waits at most `timeout_seconds`, then kills the child's process group.
/// A child killed by a signal, one that exits without a result (an ASan report, exit() in the
/// plugin) and one that times out are `crashed`, with the signal name or exit code and the last
/// words of its output. The child's stdout and stderr are captured, keeping the report clean.
CheckResult run_check_isolated(const Check &check, const std::string &plugin_path, double timeout_seconds);

/// @brief "SIGSEGV", or "signal N" for one without a common name.
std::string signal_name(int signal_number);

} // namespace gaze::validator
