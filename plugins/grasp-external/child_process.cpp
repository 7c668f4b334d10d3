#include "plugins/grasp-external/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char **environ;

namespace gaze::external {

namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kChunk = 64 * 1024;
/// After the child has exited, how long a descendant still holding its pipes may keep them open.
constexpr double kExitGraceSeconds = 0.5;
/// Longest sleep in poll(): how often the loop looks whether the child has exited.
constexpr int kPollSliceMs = 50;

std::string errno_text(int error) { return std::strerror(error); }

[[noreturn]] void fail_system(const char *what) {
   throw std::runtime_error(std::string("grasp-external: ") + what + " failed: " + errno_text(errno));
}

/// Owns a file descriptor.
class Fd {
public:
   Fd() = default;
   explicit Fd(int fd) noexcept : fd_(fd) {}
   Fd(const Fd &) = delete;
   Fd &operator=(const Fd &) = delete;
   ~Fd() { reset(); }
   int get() const noexcept { return fd_; }
   bool open() const noexcept { return fd_ >= 0; }
   void reset() noexcept {
      if (fd_ >= 0) ::close(fd_);
      fd_ = -1;
   }

private:
   int fd_ = -1;
};

struct Pipe {
   Fd read, write;
};

Pipe make_pipe() {
   int fds[2];
   if (::pipe2(fds, O_CLOEXEC) != 0) fail_system("pipe2");
   return Pipe{Fd(fds[0]), Fd(fds[1])};
}

void set_nonblocking(int fd) {
   const int flags = ::fcntl(fd, F_GETFL);
   if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) fail_system("fcntl(O_NONBLOCK)");
}

bool is_executable_file(const std::string &path) {
   struct stat st {};
   return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

/// What the child reports through its close-on-exec pipe when it cannot exec.
struct SpawnFailure {
   int stage;  ///< 1: chdir, 2: exec, 3: setting up its descriptors
   int error;
};

/// In the child after fork: only async-signal-safe calls until exec.
[[noreturn]] void exec_child(int in_fd, int out_fd, int err_fd, int report_fd, int max_fd, const char *directory,
                             const char *program, char *const *argv) noexcept {
   ::setpgid(0, 0);
   ::signal(SIGPIPE, SIG_DFL);
   sigset_t none;
   sigemptyset(&none);
   ::pthread_sigmask(SIG_SETMASK, &none, nullptr);
   SpawnFailure failure{3, 0};
   const int targets[3] = {in_fd, out_fd, err_fd};
   for (int target = 0; target < 3; ++target) {
      const int fd = targets[target];
      // dup2 onto itself would keep the close-on-exec flag: clear it instead.
      const int ok = fd == target ? ::fcntl(fd, F_SETFD, 0) : ::dup2(fd, target);
      if (ok < 0) {
         failure.error = errno;
         [[maybe_unused]] const ssize_t n = ::write(report_fd, &failure, sizeof failure);
         ::_exit(127);
      }
   }
   // Nothing of the host's reaches the planner: every descriptor above 2 but the report pipe
   // (close-on-exec) is closed.
#ifdef SYS_close_range
   const bool ranged = ::syscall(SYS_close_range, 3u, static_cast<unsigned>(report_fd - 1), 0u) == 0 &&
                       ::syscall(SYS_close_range, static_cast<unsigned>(report_fd + 1), ~0u, 0u) == 0;
#else
   const bool ranged = false;
#endif
   if (!ranged)
      for (int fd = 3; fd < max_fd; ++fd)
         if (fd != report_fd) ::close(fd);
   if (directory && ::chdir(directory) != 0) {
      failure = {1, errno};
      [[maybe_unused]] const ssize_t n = ::write(report_fd, &failure, sizeof failure);
      ::_exit(127);
   }
   ::execve(program, argv, environ);
   failure = {2, errno};
   [[maybe_unused]] const ssize_t n = ::write(report_fd, &failure, sizeof failure);
   ::_exit(127);
}

/// Blocks SIGPIPE for the calling thread while alive; on the way out consumes a SIGPIPE that our
/// writes raised (one pending before is left alone) and restores the thread's mask.
class SigpipeBlock {
public:
   SigpipeBlock() {
      sigemptyset(&pipe_);
      sigaddset(&pipe_, SIGPIPE);
      sigset_t pending;
      sigemptyset(&pending);
      ::sigpending(&pending);
      was_pending_ = sigismember(&pending, SIGPIPE) == 1;
      ::pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
   }
   ~SigpipeBlock() {
      if (!was_pending_) {
         sigset_t pending;
         sigemptyset(&pending);
         if (::sigpending(&pending) == 0 && sigismember(&pending, SIGPIPE) == 1) {
            const timespec zero{0, 0};
            while (::sigtimedwait(&pipe_, nullptr, &zero) < 0 && errno == EINTR) {
            }
         }
      }
      ::pthread_sigmask(SIG_SETMASK, &old_, nullptr);
   }
   SigpipeBlock(const SigpipeBlock &) = delete;
   SigpipeBlock &operator=(const SigpipeBlock &) = delete;

private:
   sigset_t pipe_{}, old_{};
   bool was_pending_ = false;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// Whether the child has exited, without reaping it (its pid, and so its process group id, stay
/// reserved until waitpid).
bool has_exited(pid_t pid) {
   siginfo_t info;
   std::memset(&info, 0, sizeof info);
   while (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0)
      if (errno != EINTR) return true;  // ECHILD: nothing left to wait for
   return info.si_pid == pid;
}

/// Kills the child's process group and reaps the child unless the run did so: an exception between
/// fork and the end of the run leaves no process behind.
class ChildReaper {
public:
   explicit ChildReaper(pid_t pid) noexcept : pid_(pid) {}
   ChildReaper(const ChildReaper &) = delete;
   ChildReaper &operator=(const ChildReaper &) = delete;
   ~ChildReaper() {
      if (pid_ <= 0) return;
      ::kill(-pid_, SIGKILL);
      ::kill(pid_, SIGKILL);
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
   }
   /// @brief Kills what is left of the group and reaps the child; returns its wait status.
   int reap() {
      ::kill(-pid_, SIGKILL);
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0)
         if (errno != EINTR) fail_system("waitpid");
      pid_ = -1;
      return status;
   }

private:
   pid_t pid_;
};

void keep_tail(std::string &tail, const char *data, size_t n) {
   tail.append(data, n);
   if (tail.size() > 2 * kErrorTailBytes) tail.erase(0, tail.size() - kErrorTailBytes);
}

} // namespace

std::string command_text(const std::vector<std::string> &argv) {
   std::string text;
   for (const std::string &a : argv) {
      if (!text.empty()) text += ' ';
      text += a;
      if (text.size() > 200) {
         text.resize(197);
         text += "...";
         break;
      }
   }
   return "`" + text + "`";
}

std::string find_program(const std::string &program, const std::string &working_directory) {
   if (program.empty()) return {};
   if (program.find('/') != std::string::npos) {
      const std::string path =
          program[0] != '/' && !working_directory.empty() ? working_directory + "/" + program : program;
      return is_executable_file(path) ? program : std::string();
   }
   const char *path = std::getenv("PATH");
   std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
   size_t begin = 0;
   while (begin <= dirs.size()) {
      size_t end = dirs.find(':', begin);
      if (end == std::string::npos) end = dirs.size();
      std::string dir = dirs.substr(begin, end - begin);
      if (dir.empty()) dir = ".";
      const std::string candidate = dir + "/" + program;
      if (is_executable_file(candidate)) return candidate;
      begin = end + 1;
   }
   return {};
}

ChildResult run_child(const ChildRequest &request) {
   if (request.argv.empty()) throw std::runtime_error("grasp-external: the command is empty");
   const std::string command = command_text(request.argv);
   const std::string program = find_program(request.argv[0], request.working_directory);
   if (program.empty())
      throw std::runtime_error("cannot run " + command + ": no executable \"" + request.argv[0] + "\"" +
                               (request.argv[0].find('/') == std::string::npos ? " on PATH" : ""));

   // Everything the child needs is prepared before fork: it may only make async-signal-safe calls.
   std::vector<char *> argv;
   argv.reserve(request.argv.size() + 1);
   for (const std::string &a : request.argv) argv.push_back(const_cast<char *>(a.c_str()));
   argv.push_back(nullptr);
   struct rlimit limit {};
   const int max_fd = ::getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY
                          ? static_cast<int>(std::min<rlim_t>(limit.rlim_cur, 1 << 16))
                          : (1 << 16);
   const char *directory = request.working_directory.empty() ? nullptr : request.working_directory.c_str();

   Pipe in = make_pipe(), out = make_pipe(), err = make_pipe(), report = make_pipe();
   const Clock::time_point start = Clock::now();
   const pid_t pid = ::fork();
   if (pid < 0) fail_system("fork");
   if (pid == 0)
      exec_child(in.read.get(), out.write.get(), err.write.get(), report.write.get(), max_fd, directory, program.c_str(),
                 argv.data());
   ::setpgid(pid, pid);  // also here, so a kill of the group cannot come before the child's own call
   ChildReaper reaper(pid);
   in.read.reset();
   out.write.reset();
   err.write.reset();
   report.write.reset();

   ChildResult result;
   // The report pipe closes on exec (nothing read) or carries why the child could not start.
   SpawnFailure failure{0, 0};
   ssize_t got;
   while ((got = ::read(report.read.get(), &failure, sizeof failure)) < 0 && errno == EINTR) {
   }
   report.read.reset();
   if (got == static_cast<ssize_t>(sizeof failure)) {
      reaper.reap();
      std::string why;
      if (failure.stage == 1) why = "cannot change to the working directory \"" + request.working_directory + "\"";
      else if (failure.stage == 2) why = "exec of \"" + program + "\" failed";
      else why = "setting up its standard streams failed";
      throw std::runtime_error("cannot run " + command + ": " + why + ": " + errno_text(failure.error));
   }

   const Clock::time_point deadline =
       start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::max(0.0, request.time_limit)));
   set_nonblocking(in.write.get());
   set_nonblocking(out.read.get());
   set_nonblocking(err.read.get());
   size_t written = 0;
   if (request.input.empty()) in.write.reset();
   bool exited = false, killed = false;
   Clock::time_point exited_at{};
   std::vector<char> buffer(kChunk);
   {
      SigpipeBlock no_sigpipe;
      while (in.write.open() || out.read.open() || err.read.open()) {
         const Clock::time_point now = Clock::now();
         if (now >= deadline) {
            result.end = ChildEnd::timed_out;
            killed = true;
            break;
         }
         if (!exited && has_exited(pid)) {
            exited = true;
            exited_at = now;
            in.write.reset();  // nobody reads it any more
         }
         // A descendant that inherited the pipes may hold them open after the child exited.
         if (exited && seconds_since(exited_at) > kExitGraceSeconds) break;
         pollfd fds[3];
         Fd *owners[3];
         nfds_t n = 0;
         if (in.write.open()) fds[n] = {in.write.get(), POLLOUT, 0}, owners[n++] = &in.write;
         if (out.read.open()) fds[n] = {out.read.get(), POLLIN, 0}, owners[n++] = &out.read;
         if (err.read.open()) fds[n] = {err.read.get(), POLLIN, 0}, owners[n++] = &err.read;
         const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1;
         const int wait_ms = static_cast<int>(std::min<long long>(left, kPollSliceMs));
         const int ready = ::poll(fds, n, wait_ms);
         if (ready < 0) {
            if (errno == EINTR) continue;
            fail_system("poll");
         }
         for (nfds_t i = 0; i < n; ++i) {
            if (fds[i].revents == 0) continue;
            Fd &fd = *owners[i];
            if (&fd == &in.write) {
               if (fds[i].revents & (POLLERR | POLLHUP | POLLNVAL)) {
                  fd.reset();  // the child closed its stdin: it has read what it wants
                  continue;
               }
               const size_t size = std::min(kChunk, request.input.size() - written);
               const ssize_t w = ::write(fd.get(), request.input.data() + written, size);
               if (w > 0) written += static_cast<size_t>(w);
               else if (w < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) fd.reset();  // EPIPE
               if (written == request.input.size()) fd.reset();
               continue;
            }
            const ssize_t r = ::read(fd.get(), buffer.data(), buffer.size());
            if (r == 0) {
               fd.reset();
            } else if (r < 0) {
               if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) fd.reset();
            } else if (&fd == &out.read) {
               if (result.output.size() + static_cast<size_t>(r) > request.max_output_bytes) {
                  result.end = ChildEnd::output_limit;
                  killed = true;
                  break;
               }
               result.output.append(buffer.data(), static_cast<size_t>(r));
            } else {
               keep_tail(result.error_tail, buffer.data(), static_cast<size_t>(r));
            }
         }
         if (killed) break;
      }
      in.write.reset();  // a write that failed with EPIPE raised its SIGPIPE while it was blocked
   }
   out.read.reset();
   err.read.reset();

   // The pipes are closed; the child has exited, or exits now, or is killed at the deadline.
   while (!killed && !has_exited(pid)) {
      if (Clock::now() >= deadline) {
         result.end = ChildEnd::timed_out;
         killed = true;
         break;
      }
      ::poll(nullptr, 0, 10);
   }
   // The child is not reaped yet, so its process group id cannot have been reused: end whatever
   // it left behind (and the child itself after a limit).
   const int status = reaper.reap();
   result.seconds = seconds_since(start);
   if (result.error_tail.size() > kErrorTailBytes) result.error_tail.erase(0, result.error_tail.size() - kErrorTailBytes);
   if (!killed) {
      if (WIFEXITED(status)) {
         result.end = ChildEnd::exited;
         result.exit_code = WEXITSTATUS(status);
      } else if (WIFSIGNALED(status)) {
         result.end = ChildEnd::signalled;
         result.signal = WTERMSIG(status);
      }
   }
   return result;
}

} // namespace gaze::external
