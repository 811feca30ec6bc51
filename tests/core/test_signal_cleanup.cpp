#include "core/base/signal_cleanup.h"

#include "temp_dir_test.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

class SignalCleanup : public vdt::testing::TempDirTest {
protected:
  // Runs body() in a child process with the handlers installed; the child's
  // wait status.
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
  const fs::path file = dir_ / ".x.tmp-1-0.off", folder = dir_ / ".out.tmp-1-1", kept = dir_ / "kept.off";
  const int status = inChild([&] {
    std::ofstream(file) << "half";
    std::ofstream(kept) << "done";
    fs::create_directory(folder);
    std::ofstream(folder / "stats.json") << "{}";
    std::ofstream(folder / ".before.tmp-1-2.mesh") << "half";
    vdt::TemporaryPath a(file.string());
    vdt::TemporaryPath b(folder.string(), vdt::TemporaryPath::Kind::Folder);
    ::raise(SIGTERM);
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_EQ(listing(), std::set<std::string>{"kept.off"});
}

TEST_F(SignalCleanup, EndedRegistrationIsNotRemoved) {
  const fs::path file = dir_ / "renamed.off";
  const int status = inChild([&] {
    std::ofstream(file) << "complete";
    { vdt::TemporaryPath a(file.string()); }
    ::raise(SIGINT);
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  EXPECT_TRUE(fs::exists(file));
}

TEST_F(SignalCleanup, DeferredSignalWaitsForTheEndOfTheGuard) {
  const fs::path file = dir_ / "a.txt", after = dir_ / "after.txt";
  const int status = inChild([&] {
    {
      const vdt::DeferSignals wait;
      ::raise(SIGTERM); // noted, not handled
      std::ofstream(file) << "written inside the guard";
    }
    std::ofstream(after) << "never"; // the signal ends the process first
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
