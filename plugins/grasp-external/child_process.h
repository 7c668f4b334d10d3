#pragma once
/// @file child_process.h
/// @brief Runs a program as a child process (POSIX): writes a request to its stdin, closes it, and
/// collects its stdout and stderr, within a time limit and an output limit.

#include <cstddef>
#include <string>
#include <vector>

namespace gaze::external {

/// @brief What to run and how.
struct ChildRequest {
   std::vector<std::string> argv;   ///< argv[0] is the program: a path, or a name looked up on PATH
   std::string working_directory;   ///< the child's working directory; empty: the host's
   std::string input;               ///< written to the child's stdin, which is then closed
   double time_limit = 60.0;        ///< seconds of wall time from the start
   size_t max_output_bytes = 64u << 20;  ///< more on stdout than this kills the child
};

/// @brief How the child ended.
enum class ChildEnd {
   exited,        ///< it exited; `exit_code` holds its status
   signalled,     ///< a signal ended it; `signal` holds the number
   timed_out,     ///< still running at the time limit: its process group was killed
   output_limit,  ///< it wrote more than max_output_bytes to stdout: its process group was killed
};

/// @brief What a run gave.
struct ChildResult {
   ChildEnd end = ChildEnd::exited;
   int exit_code = 0;
   int signal = 0;
   std::string output;       ///< everything read from stdout (at most max_output_bytes)
   std::string error_tail;   ///< the last kErrorTailBytes of stderr
   double seconds = 0.0;     ///< wall time from the start to the reaping of the child
};

/// @brief How much of the child's stderr is kept: its end, where the reason for a failure usually is.
constexpr size_t kErrorTailBytes = 2048;

/// @brief The file `program` names: itself when it contains a '/' (relative to `working_directory`
/// when that is set and the path is relative), else the first executable file of that name on PATH.
/// Empty when there is none.
std::string find_program(const std::string &program, const std::string &working_directory);

/// @brief Runs `request` to its end. The child gets its own process group; on the time limit or
/// the output limit, and once it has exited (to end anything it left running), the whole group is
/// killed, and the child is always reaped. Writing to a child that stopped reading never raises
/// SIGPIPE in the host: the signal is blocked for this thread during the run and a pending one
/// consumed; the process-wide disposition is untouched.
/// @throws std::runtime_error when the program cannot be found or started (the message names it
/// and the reason), or a system call of the host fails.
ChildResult run_child(const ChildRequest &request);

/// @brief "`a b c`": argv for messages, shortened to about 200 characters.
std::string command_text(const std::vector<std::string> &argv);

} // namespace gaze::external
