#include "core/base/signal_cleanup.h"

#include "temp_dir_test.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

class SignalCleanup : public vdt::testing::TempDirTest {
protected:
  // Runs body() in a child process with the handlers installed; the child's
  // wait status. The test process may have threads (TBB) when it forks, so
  // the child allocates nothing: paths are made before, files with creat().
  template <class Body> int inChild(Body&& body) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
      vdt::removeTemporariesOnSignal();
      body();
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
  }
};

TEST_F(SignalCleanup, SignalRemovesRegisteredFilesAndFoldersAndEndsTheProcess) {
  const std::string file = (dir_ / ".x.tmp-1-0.off").string(), folder = (dir_ / ".out.tmp-1-1").string();
  write("kept.off", "done");
  write(".x.tmp-1-0.off", "half");
  fs::create_directory(folder);
  write(".out.tmp-1-1/stats.json", "{}");
  write(".out.tmp-1-1/.before.tmp-1-2.mesh", "half");
  const int status = inChild([&] {
    vdt::TemporaryPath a(file);
    vdt::TemporaryPath b(folder, vdt::TemporaryPath::Kind::Folder);
    ::raise(SIGTERM);
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_EQ(listing(), std::set<std::string>{"kept.off"});
}

TEST_F(SignalCleanup, EndedRegistrationIsNotRemoved) {
  const std::string file = write("renamed.off", "complete");
  const int status = inChild([&] {
    { vdt::TemporaryPath a(file); }
    ::raise(SIGINT);
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  EXPECT_TRUE(fs::exists(file));
}

TEST_F(SignalCleanup, DeferredSignalWaitsForTheEndOfTheGuard) {
  const std::string file = (dir_ / "a.txt").string(), after = (dir_ / "after.txt").string();
  const int status = inChild([&] {
    {
      const vdt::DeferSignals wait;
      ::raise(SIGTERM); // noted, not handled
      ::close(::creat(file.c_str(), 0644));
    }
    ::close(::creat(after.c_str(), 0644)); // never: the signal ends the process first
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(after));
}

TEST_F(SignalCleanup, IgnoredSignalStaysIgnored) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::signal(SIGTERM, SIG_IGN); // as nohup or a background job has it
    vdt::removeTemporariesOnSignal();
    ::raise(SIGTERM);
    ::_exit(7);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 7) << status;
}

} // namespace
