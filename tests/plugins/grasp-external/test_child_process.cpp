// run_child: a large request against a child that writes first (no deadlock), a child that exits
// without reading (no SIGPIPE in the host), the time limit killing the whole process group, the
// output limit, signals, the stderr tail, the working directory, no descriptor leaked, no zombie left.
#include "plugins/grasp-external/child_process.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace gaze::external {
namespace {

ChildRequest python(const std::string &code, std::string input = "") {
   ChildRequest r;
   r.argv = {GAZE_TEST_PYTHON, "-c", code};
   r.input = std::move(input);
   r.time_limit = 120.0;  // generous: the machine may be loaded
   return r;
}

bool sigpipe_pending() {
   sigset_t pending;
   sigemptyset(&pending);
   sigpending(&pending);
   return sigismember(&pending, SIGPIPE) == 1;
}

/// No child of this process is left unreaped.
bool no_children() { return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD; }

TEST(ChildProcess, ALargeRequestDoesNotDeadlockAgainstAChildThatWritesFirst) {
   // 2 MB out before reading 8 MB in: both pipes would fill if the host wrote before reading.
   const ChildResult r = run_child(python("import sys\n"
                                "sys.stdout.write('x' * 2000000); sys.stdout.flush()\n"
                                "data = sys.stdin.read()\n"
                                "sys.stderr.write('read %d' % len(data))\n",
                                std::string(8u << 20, 'a')));
   EXPECT_EQ(r.end, ChildEnd::exited);
   EXPECT_EQ(r.exit_code, 0);
   EXPECT_EQ(r.output.size(), 2000000u);
   EXPECT_EQ(r.error_tail, "read " + std::to_string(8u << 20));
   EXPECT_TRUE(no_children());
}

TEST(ChildProcess, AChildThatExitsWithoutReadingRaisesNoSigpipeInTheHost) {
   struct sigaction before {};
   sigaction(SIGPIPE, nullptr, &before);
   ChildRequest r;
   r.argv = {"sh", "-c", "exit 3"};
   r.input = std::string(16u << 20, 'a');
   r.time_limit = 120.0;
   const ChildResult result = run_child(r);  // SIGPIPE's default action would end this test binary
   EXPECT_EQ(result.end, ChildEnd::exited);
   EXPECT_EQ(result.exit_code, 3);
   EXPECT_FALSE(sigpipe_pending());
   struct sigaction after {};
   sigaction(SIGPIPE, nullptr, &after);
   EXPECT_EQ(after.sa_handler, before.sa_handler);  // the process-wide disposition is untouched
   EXPECT_TRUE(no_children());
}

TEST(ChildProcess, TheTimeLimitKillsTheWholeProcessGroupQuickly) {
   ChildRequest r;
   r.argv = {"sh", "-c", "sleep 60 & echo $!; sleep 60"};
   r.time_limit = 0.5;
   const auto start = std::chrono::steady_clock::now();
   const ChildResult result = run_child(r);
   const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
   EXPECT_EQ(result.end, ChildEnd::timed_out);
   EXPECT_LT(seconds, 10.0);
   EXPECT_TRUE(no_children());
   // The background sleep, a grandchild, was killed with the group (gone, or a zombie of init's).
   const int grandchild = std::stoi(result.output);
   std::string state = "gone";
   for (int i = 0; i < 100; ++i) {
      std::ifstream stat("/proc/" + std::to_string(grandchild) + "/stat");
      std::string pid, name;
      if (!(stat >> pid >> name >> state)) state = "gone";
      if (state == "gone" || state == "Z") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
   }
   EXPECT_TRUE(state == "gone" || state == "Z") << "the grandchild " << grandchild << " is in state " << state;
}

TEST(ChildProcess, OutputBeyondTheLimitKillsTheChild) {
   ChildRequest r = python("import sys\nwhile True: sys.stdout.write('y' * 65536)\n");
   r.max_output_bytes = 1u << 20;
   const ChildResult result = run_child(r);
   EXPECT_EQ(result.end, ChildEnd::output_limit);
   EXPECT_LE(result.output.size(), 1u << 20);
   EXPECT_TRUE(no_children());
}

TEST(ChildProcess, ReportsASignalAndKeepsTheTailOfStderr) {
   ChildRequest r;
   r.argv = {"sh", "-c", "i=0; while [ $i -lt 400 ]; do echo 'line of stderr text' >&2; i=$((i+1)); done; echo END >&2; kill -SEGV $$"};
   r.time_limit = 120.0;
   const ChildResult result = run_child(r);
   EXPECT_EQ(result.end, ChildEnd::signalled);
   EXPECT_EQ(result.signal, SIGSEGV);
   EXPECT_EQ(result.error_tail.size(), kErrorTailBytes);
   EXPECT_EQ(result.error_tail.substr(result.error_tail.size() - 4), "END\n");
}

TEST(ChildProcess, RunsInTheWorkingDirectoryWithOnlyTheStandardDescriptors) {
   const int leaked = ::open("/dev/null", O_RDONLY);  // not close-on-exec: the child must not get it
   ASSERT_GE(leaked, 3);
   ChildRequest r = python("import os\nprint(os.getcwd())\nprint(' '.join(sorted(os.listdir('/proc/self/fd'))))\n");
   r.working_directory = "/tmp";
   const ChildResult result = run_child(r);
   ::close(leaked);
   EXPECT_EQ(result.exit_code, 0) << result.error_tail;
   EXPECT_EQ(result.output, "/tmp\n0 1 2 3\n");  // 3: the directory listdir reads
}

TEST(ChildProcess, AMissingProgramOrDirectoryIsAnErrorNamingIt) {
   ChildRequest r;
   r.argv = {"gaze-no-such-planner", "--flag"};
   try {
      run_child(r);
      ADD_FAILURE() << "no error";
   } catch (const std::runtime_error &e) {
      EXPECT_NE(std::string(e.what()).find("`gaze-no-such-planner --flag`"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("on PATH"), std::string::npos) << e.what();
   }
   r.argv = {"sh", "-c", "true"};
   r.working_directory = "/gaze/no/such/directory";
   try {
      run_child(r);
      ADD_FAILURE() << "no error";
   } catch (const std::runtime_error &e) {
      EXPECT_NE(std::string(e.what()).find("working directory \"/gaze/no/such/directory\""), std::string::npos) << e.what();
   }
   EXPECT_TRUE(no_children());
}

} // namespace
} // namespace gaze::external
