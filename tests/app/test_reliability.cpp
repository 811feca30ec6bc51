// Issue 13's hostile runs, each a test: every write checked (file size limit,
// full disk, closed stdout), interrupted writes leaving no temporaries and no
// mixed output folder, option abuse, text quirks. Inputs are in
// tests/data/corpus/<format>/, named for the case.
#include "cli_test_util.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <string>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using vdt_test::runCommand;
using vdt_test::RunResult;
using vdt_test::runVdt;

const std::string kCorpus = std::string(VDT_TEST_DATA) + "/corpus/";

// vdt with a redirection of its stdout, its stderr still read by the test.
RunResult runInGroup(const std::string& argsAndRedirection) {
  return runCommand("{ " + std::string(VDT_EXECUTABLE) + " " + argsAndRedirection + "; }");
}

class Reliability : public vdt_test::ScratchDirTest {
protected:
  Reliability() : ScratchDirTest("vdt_reliability_") {}

  // `args` under a file size limit of `blocks` KiB, SIGXFSZ ignored so that a
  // write fails with EFBIG as a full disk would, run in the scratch folder.
  RunResult runLimited(int blocks, const std::string& args) const {
    return runCommand("cd " + dir.string() + " && bash -c \"trap '' XFSZ; ulimit -f " +
                      std::to_string(blocks) + "; " + VDT_EXECUTABLE + " " + args + "\"");
  }

  // Every path under the scratch folder (hidden ones included).
  std::vector<std::string> entries() const {
    std::vector<std::string> all;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      all.push_back(fs::relative(e.path(), dir).string());
    return all;
  }

  void expectNoTemporaries() const {
    for (const std::string& e : entries())
      EXPECT_EQ(e.find(".tmp-"), std::string::npos) << "left behind: " << e;
  }

  // A plain one-triangle .off in the scratch folder.
  std::string triangle() const {
    write("t.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    return path("t.off");
  }

  std::map<std::string, std::string> contents(const fs::path& folder) const {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(folder))
      files[e.path().filename().string()] = read(e.path().string());
    return files;
  }
};

// --- item 1: every write checked ---

TEST_F(Reliability, OptimizeWhosePicturesHitTheFileSizeLimitFailsAndLeavesNoFolder) {
  const RunResult r = runLimited(30, "optimize --random 100 --quiet --out r");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("cannot write r/before.png: File too large"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "r"));
  expectNoTemporaries();
}

TEST_F(Reliability, RenderUnderTheFileSizeLimitFailsAndLeavesNoPicture) {
  const RunResult r = runLimited(4, "render --random 2000 --out x.png");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("cannot write x.png: File too large"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  expectNoTemporaries();
}

TEST_F(Reliability, EvalToAFullDiskFails) {
  const RunResult r = runInGroup("eval " + triangle() + " > /dev/full");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("cannot write stdout: No space left on device"), std::string::npos) << r.out;
}

TEST_F(Reliability, EvalWithStdoutClosedFails) {
  const RunResult r = runInGroup("eval " + triangle() + " >&-");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("cannot write stdout: Bad file descriptor"), std::string::npos) << r.out;
}

TEST_F(Reliability, EvalIntoAFileOverTheSizeLimitFails) {
  const RunResult r = runLimited(1, "eval " + triangle() + " > q.json");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("cannot write stdout: File too large"), std::string::npos) << r.out;
}

TEST_F(Reliability, SummaryLineToAFullStdoutFails) {
  const RunResult r = runInGroup("triangulate --random 50 --out " + path("m.off") + " > /dev/full");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("cannot write stdout"), std::string::npos) << r.out;
}

TEST_F(Reliability, FailedRunIntoAnExistingFolderLeavesTheOldOutputsAsTheyWere) {
  ASSERT_EQ(runVdt("optimize --random 100 --quiet --out " + path("r")).code, 0);
  const auto old = contents(dir / "r");
  const RunResult r = runLimited(30, "optimize --random 200 --seed 2 --quiet --out r");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(contents(dir / "r"), old);
  expectNoTemporaries();
}

TEST_F(Reliability, RunIntoAnExistingFolderReplacesEarlierOutputsAndKeepsOtherFiles) {
  ASSERT_EQ(runVdt("optimize --random 100 --quiet --out " + path("r")).code, 0);
  write("r/notes.txt", "mine");
  ASSERT_EQ(runVdt("optimize --random 60 --dim 3 --no-pictures --quiet --out " + path("r")).code, 0);
  const auto now = contents(dir / "r");
  std::vector<std::string> names;
  for (const auto& [name, text] : now)
    names.push_back(name);
  // before.off and the pictures were the 2D run's: not beside the 3D run's files.
  EXPECT_EQ(names, (std::vector<std::string>{"after.mesh", "before.mesh", "history.csv", "notes.txt",
                                             "stats.json"}));
  EXPECT_EQ(now.at("notes.txt"), "mine");
  EXPECT_NE(now.at("stats.json").find("\"dim\": 3"), std::string::npos);
}

// --- item 2: interrupted writes ---

// Starts `vdt optimize` on 10^5 points in 3D (seconds of work before and
// while before.mesh is written), interrupts it with `sig` as soon as a
// temporary file shows, and waits for it.
void interruptWhileWriting(const fs::path& dir, int sig) {
  const std::string out = (dir / "D").string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    ::execl(VDT_EXECUTABLE, VDT_EXECUTABLE, "optimize", "--random", "100000", "--dim", "3", "--iters", "1",
            "--quiet", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  bool seen = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!seen && std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().filename().string().find(".before.tmp-") != std::string::npos)
        seen = true;
    if (!seen)
      std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(seen) << "no temporary of before.mesh was seen";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
}

TEST_F(Reliability, InterruptWhileWritingLeavesNoTemporaryAndNoFolder) {
  interruptWhileWriting(dir, SIGINT);
  expectNoTemporaries();
  EXPECT_FALSE(fs::exists(dir / "D"));
}

TEST_F(Reliability, InterruptOfARunIntoAnExistingFolderLeavesTheOldOutputs) {
  ASSERT_EQ(runVdt("optimize --random 300 --dim 3 --quiet --out " + path("D")).code, 0);
  const auto old = contents(dir / "D");
  interruptWhileWriting(dir, SIGTERM);
  expectNoTemporaries();
  EXPECT_EQ(contents(dir / "D"), old);
}

// --- item 5: options ---

TEST_F(Reliability, AbsurdOptionsAreRefusedWithReadableMessagesAndNoFolder) {
  const char* cases[] = {"--random -5",
                         "--random 1000000000000",
                         "--random 0",
                         "--random 100 --step nan",
                         "--random 100 --step 1e300",
                         "--random 100 --step 0",
                         "--random 100 --step 1e-320",
                         "--random 100 --scheme thesis --step 1e10",
                         "--random 100 --dim 3 --scheme thesis --step 1e10"};
  for (const char* args : cases) {
    const RunResult r = runVdt(std::string("optimize ") + args + " --out " + path("o"));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_LT(r.out.size(), 400u) << args << "\n" << r.out; // no 309-digit numbers
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "o")) << args;
  }
  EXPECT_NE(runVdt("optimize --random 1000000000000 --out x").out.find("from 1 to 10000000"),
            std::string::npos);
  EXPECT_NE(runVdt("optimize --random 100 --scheme thesis --step 1e10 --out x").out.find("mesh units"),
            std::string::npos);
}

TEST_F(Reliability, BadInputMeshLeavesNoOutFolder) {
  const RunResult r = runVdt("optimize --in " + kCorpus + "mesh/bad_tet_index.mesh --out " + path("o/p"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_FALSE(fs::exists(dir / "o"));
  expectNoTemporaries();
}

TEST_F(Reliability, BadThreadLimitInTheEnvironmentIsAnError) {
  for (const char* value : {"abc", "99999999999999", "0", "-3", "2x"}) {
    const RunResult r = runVdt("eval " + triangle(), std::string("VDT_TBB_THREADS=") + value + " ");
    EXPECT_EQ(r.code, 2) << value << "\n" << r.out;
    EXPECT_NE(r.out.find("VDT_TBB_THREADS"), std::string::npos) << r.out;
  }
  EXPECT_EQ(runVdt("eval " + triangle(), "VDT_TBB_THREADS=2 ").code, 0);
}

// AddressSanitizer reserves terabytes of address space: no run of it fits
// under ulimit -v. The test and vdt are built alike, so the test's own
// build says.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define VDT_RELIABILITY_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define VDT_RELIABILITY_SANITIZED 1
#endif
#endif

TEST_F(Reliability, OutOfMemoryIsSaidSo) {
#ifdef VDT_RELIABILITY_SANITIZED
  GTEST_SKIP() << "a sanitizer's shadow memory does not fit under ulimit -v";
#endif
  const RunResult r = runCommand("bash -c 'ulimit -v 400000; " + std::string(VDT_EXECUTABLE) +
                                 " triangulate --random 10000000 --dim 3 --out " + path("m.mesh") + "'");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("vdt: error: out of memory"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "m.mesh"));
}

// --- item 8: text quirks ---

TEST_F(Reliability, ByteOrderMarkIsSkippedInEveryTextFormat) {
  for (const char* file : {"off/bom.off", "ply/bom.ply", "xyz/bom.xyz"}) {
    const RunResult r = runVdt("eval " + kCorpus + file);
    EXPECT_EQ(r.code, 0) << file << "\n" << r.out;
    EXPECT_NE(r.out.find("\"energy\""), std::string::npos) << r.out;
  }
}

TEST_F(Reliability, EvalOfAnUnknownExtensionFailsWithoutANoteAboutPoints) {
  const RunResult r = runVdt("eval " + kCorpus + "stl/points_with_unknown_extension.stl");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(r.out.find("note:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unknown point file extension '.stl'"), std::string::npos) << r.out;
}

// --- item 6 and the window's signals ---

bool haveXvfb() {
  return std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
}

TEST_F(Reliability, SmallWindowsGiveAScreenshotOfTheMeshView) {
  if (!haveXvfb())
    GTEST_SKIP() << "xvfb-run not installed";
  for (const char* size : {"480x360", "320x240"}) {
    const std::string png = path(std::string("w") + size + ".png");
    const RunResult r =
        runVdt(std::string("gui --random 100 --frames 5 --size ") + size + " --no-panels --screenshot " + png,
               "xvfb-run -a -s '-screen 0 1280x800x24' ");
    EXPECT_EQ(r.code, 0) << size << "\n" << r.out;
    EXPECT_TRUE(fs::exists(png)) << size;
  }
}

TEST_F(Reliability, OversizedScreenshotIsRefusedBeforeTheWindowOpens) {
  // No display needed: refused while parsing, in well under a second.
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = runVdt(
      "gui --random 100 --frames 5 --size 16384x16384 --screenshot-scale 4 --screenshot " + path("big.png"),
      "env -u DISPLAY -u WAYLAND_DISPLAY ");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("65536x65536 screenshot; at most 16384 pixels a side"), std::string::npos) << r.out;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST_F(Reliability, CtrlCInTheWindowEndsItAndLeavesNoTemporaries) {
  if (!haveXvfb())
    GTEST_SKIP() << "xvfb-run not installed";
  // The window plays until interrupted; its pid is written by the shell
  // that execs it, inside xvfb-run.
  write("run.sh", "echo $$ > " + path("pid") + "; exec " + std::string(VDT_EXECUTABLE) +
                      " gui --random 2000 --play --frames 100000000\n");
  const std::string command = "xvfb-run -a -s '-screen 0 1280x800x24' sh " + path("run.sh");
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  pid_t pid = 0;
  for (int k = 0; k < 600 && pid == 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::string text = read(path("pid"));
    if (!text.empty() && text.back() == '\n')
      pid = static_cast<pid_t>(std::stol(text));
  }
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::seconds(2)); // window open, the optimiser playing
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  std::string out;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
    out.append(buffer, n);
  ::pclose(pipe);
  EXPECT_EQ(::kill(pid, 0), -1) << "the window is still running\n" << out;
  EXPECT_EQ(out.find("internal error"), std::string::npos) << out;
  expectNoTemporaries();
}

} // namespace
