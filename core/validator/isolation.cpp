#include "core/validator/isolation.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

namespace gaze::validator {

namespace {

using Clock = std::chrono::steady_clock;

/// Keeps what a crashing child printed last, bounded.
constexpr size_t kOutputLimit = 64 * 1024;

void write_all(int fd, const std::string &data) {
   size_t done = 0;
   while (done < data.size()) {
      const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return;
      done += static_cast<size_t>(n);
   }
}

enum class ReadResult { data, empty_now, closed };

/// Appends what the non-blocking `fd` has now, keeping the last `limit` bytes.
ReadResult read_some(int fd, std::string &into, size_t limit) {
   char buffer[4096];
   const ssize_t n = ::read(fd, buffer, sizeof buffer);
   if (n < 0) return errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK ? ReadResult::empty_now : ReadResult::closed;
   if (n == 0) return ReadResult::closed;
   into.append(buffer, static_cast<size_t>(n));
   if (into.size() > limit) into.erase(0, into.size() - limit);
   return ReadResult::data;
}

/// Reads what is there without waiting; returns whether the pipe is still open.
bool drain(int fd, std::string &into, size_t limit) {
   while (true) {
      const ReadResult r = read_some(fd, into, limit);
      if (r == ReadResult::closed) return false;
      if (r == ReadResult::empty_now) return true;
   }
}

[[noreturn]] void child_main(const Check &check, const std::string &plugin_path, int result_fd, int output_fd) {
   // Our own process group: on a timeout the parent kills whatever the plugin started, too.
   setpgid(0, 0);
   ::dup2(output_fd, STDOUT_FILENO);
   ::dup2(output_fd, STDERR_FILENO);
   ::close(output_fd);
   CheckResult result;
   try {
      result = run_check_here(check, plugin_path);
   } catch (...) {
      result = {CheckStatus::failed, "the check ended with an exception it could not describe"};
   }
   std::string record;
   try {
      record = nlohmann::json{{"status", check_status_name(result.status)}, {"message", result.message}}.dump(
         -1, ' ', false, nlohmann::json::error_handler_t::replace);
   } catch (...) {
      record = R"({"status":"failed","message":"the check's result could not be encoded"})";
   }
   write_all(result_fd, record);
   ::close(result_fd);
   // _exit: no atexit handlers or static destructors of a plugin the check already unloaded.
   std::fflush(nullptr);
   ::_exit(0);
}

bool parse_record(const std::string &text, CheckResult &result) {
   const nlohmann::json record = nlohmann::json::parse(text, nullptr, false);
   if (!record.is_object() || !record.contains("status") || !record.contains("message")) return false;
   const std::string status = record["status"].is_string() ? record["status"].get<std::string>() : "";
   if (status == "passed") result.status = CheckStatus::passed;
   else if (status == "failed") result.status = CheckStatus::failed;
   else if (status == "skipped") result.status = CheckStatus::skipped;
   else return false;
   result.message = record["message"].is_string() ? record["message"].get<std::string>() : "";
   return true;
}

/// The line of the child's output that says most about its death: a sanitizer's or the C++
/// runtime's verdict when there is one, else the last line.
std::string last_words(const std::string &output) {
   std::vector<std::string> lines;
   size_t start = 0;
   while (start < output.size()) {
      size_t end = output.find('\n', start);
      if (end == std::string::npos) end = output.size();
      std::string line = output.substr(start, end - start);
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
      if (!line.empty()) lines.push_back(line);
      start = end + 1;
   }
   if (lines.empty()) return {};
   std::string chosen = lines.back();
   for (const char *marker : {"ERROR: AddressSanitizer", "runtime error:", "ERROR: LeakSanitizer", "terminate called",
                              "Assertion", "SUMMARY:"}) {
      bool found = false;
      for (const std::string &line : lines)
         if (line.find(marker) != std::string::npos) {
            chosen = line;
            found = true;
            break;
         }
      if (found) break;
   }
   if (chosen.size() > 400) chosen = chosen.substr(0, 400) + "...";
   return chosen;
}

std::string with_output(const std::string &message, const std::string &output) {
   const std::string words = last_words(output);
   return words.empty() ? message : message + "; its output: " + words;
}

} // namespace

std::string signal_name(int signal_number) {
   switch (signal_number) {
   case SIGSEGV: return "SIGSEGV";
   case SIGABRT: return "SIGABRT";
   case SIGBUS: return "SIGBUS";
   case SIGFPE: return "SIGFPE";
   case SIGILL: return "SIGILL";
   case SIGKILL: return "SIGKILL";
   case SIGTERM: return "SIGTERM";
   case SIGINT: return "SIGINT";
   case SIGTRAP: return "SIGTRAP";
   case SIGSYS: return "SIGSYS";
   case SIGPIPE: return "SIGPIPE";
   case SIGHUP: return "SIGHUP";
   case SIGQUIT: return "SIGQUIT";
   case SIGXCPU: return "SIGXCPU";
   case SIGXFSZ: return "SIGXFSZ";
   default: return "signal " + std::to_string(signal_number);
   }
}

CheckResult run_check_isolated(const Check &check, const std::string &plugin_path, double timeout_seconds) {
   const auto start = Clock::now();
   auto elapsed_ms = [&] { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); };
   int result_pipe[2];
   int output_pipe[2];
   if (::pipe2(result_pipe, O_CLOEXEC) != 0) return {CheckStatus::crashed, std::string("pipe: ") + std::strerror(errno)};
   if (::pipe2(output_pipe, O_CLOEXEC) != 0) {
      ::close(result_pipe[0]);
      ::close(result_pipe[1]);
      return {CheckStatus::crashed, std::string("pipe: ") + std::strerror(errno)};
   }
   // Buffered report lines would otherwise be printed a second time by the child.
   std::fflush(nullptr);
   const pid_t pid = ::fork();
   if (pid < 0) {
      for (int fd : {result_pipe[0], result_pipe[1], output_pipe[0], output_pipe[1]}) ::close(fd);
      return {CheckStatus::crashed, std::string("fork: ") + std::strerror(errno)};
   }
   if (pid == 0) {
      ::close(result_pipe[0]);
      ::close(output_pipe[0]);
      child_main(check, plugin_path, result_pipe[1], output_pipe[1]);
   }
   ::setpgid(pid, pid); // also here: no race with the child's own call
   ::close(result_pipe[1]);
   ::close(output_pipe[1]);
   for (int fd : {result_pipe[0], output_pipe[0]}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);

   const auto deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_seconds));
   std::string record;
   std::string output;
   bool record_open = true;
   bool output_open = true;
   bool timed_out = false;
   int wait_status = 0;
   bool reaped = false;
   // Read both pipes until the child is gone or the deadline passes; a grandchild holding the
   // output pipe must not keep us waiting, so the loop ends on the child's exit, not on EOF.
   while (true) {
      if (!reaped) {
         const pid_t r = ::waitpid(pid, &wait_status, WNOHANG);
         if (r == pid) reaped = true;
      }
      if (reaped && !record_open) break;
      if (reaped) {
         // The child is gone; what is in the pipe now is all it sent.
         drain(result_pipe[0], record, 1 << 20);
         record_open = false;
         break;
      }
      const auto now = Clock::now();
      if (now >= deadline) {
         timed_out = true;
         break;
      }
      struct pollfd fds[2];
      nfds_t n = 0;
      if (record_open) fds[n++] = {result_pipe[0], POLLIN, 0};
      if (output_open) fds[n++] = {output_pipe[0], POLLIN, 0};
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
      // Wake up now and then to reap the child even when it closed both pipes and lingers.
      const int wait_ms = static_cast<int>(std::min<long long>(left + 1, 20));
      if (n == 0) {
         std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
         continue;
      }
      if (::poll(fds, n, wait_ms) < 0) {
         // EINTR or worse: either way the deadline, not poll, decides when to stop waiting.
         if (errno != EINTR) std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
         continue;
      }
      for (nfds_t i = 0; i < n; ++i) {
         if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
         if (fds[i].fd == result_pipe[0]) record_open = drain(result_pipe[0], record, 1 << 20);
         else output_open = drain(output_pipe[0], output, kOutputLimit);
      }
   }
   if (timed_out) {
      ::kill(-pid, SIGKILL);
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &wait_status, 0);
   } else if (!reaped) {
      ::waitpid(pid, &wait_status, 0);
   }
   if (output_open) drain(output_pipe[0], output, kOutputLimit);
   ::close(result_pipe[0]);
   ::close(output_pipe[0]);

   CheckResult result;
   result.duration_ms = elapsed_ms();
   if (timed_out) {
      char text[128];
      std::snprintf(text, sizeof text, "timed out after %g s (killed); the plugin hangs or is far too slow",
                    timeout_seconds);
      result.status = CheckStatus::crashed;
      result.message = with_output(text, output);
      return result;
   }
   if (WIFSIGNALED(wait_status)) {
      const int sig = WTERMSIG(wait_status);
      result.status = CheckStatus::crashed;
      result.message = with_output("the check's process was killed by " + signal_name(sig) + " (" +
                                      ::strsignal(sig) + ")",
                                   output);
      return result;
   }
   const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
   if (parse_record(record, result) && code == 0) {
      result.duration_ms = elapsed_ms();
      return result;
   }
   result.status = CheckStatus::crashed;
   result.message = with_output("the check's process exited with code " + std::to_string(code) +
                                   " without reporting a result (a sanitizer report, abort handler or exit() in the "
                                   "plugin)",
                                output);
   return result;
}

} // namespace gaze::validator
