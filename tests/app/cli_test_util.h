#pragma once
// Running the real `vdt` executable from tests, and a per-test scratch
// directory. Shared by the CLI test files.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

namespace vdt_test {

struct RunResult {
  int code = -1;
  std::string out; // stdout and stderr together
};

// A shell command's exit code and output (stderr included).
inline RunResult runCommand(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  RunResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe)
    return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // 86 is the exit code scripts/sanitize.sh gives a sanitizer's report (a
  // leak included); vdt never exits with it. A report in the child fails the
  // test that ran it, whatever the test expects of the run's code or output.
  if (r.code == 86)
    ADD_FAILURE() << "exit 86, a sanitizer's report, from: " << command << "\n" << r.out;
  return r;
}

// `prefix` goes before the executable (an env or xvfb-run wrapper).
inline RunResult runVdt(const std::string& args, const std::string& prefix = "") {
  return runCommand(prefix + std::string(VDT_EXECUTABLE) + " " + args);
}

// A file of the regression corpus, tests/data/corpus/FORMAT/NAME (issue 13:
// each input named for the case it caught).
inline std::string corpusFile(const std::string& formatAndName) {
  return std::string(VDT_TEST_DATA) + "/corpus/" + formatAndName;
}

// A fresh directory per test, named after the suite prefix, the test and
// the process (two test runs on one machine must not share it).
class ScratchDirTest : public ::testing::Test {
protected:
  explicit ScratchDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          (prefix_ + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
           std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir / name) << text; }
  static std::string read(const std::string& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }
  std::filesystem::path dir;

private:
  std::string prefix_;
};

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23).
inline std::pair<unsigned, unsigned> pngSize(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0)
    return {0, 0};
  auto be32 = [&](std::size_t i) {
    return (unsigned(std::uint8_t(bytes[i])) << 24) | (unsigned(std::uint8_t(bytes[i + 1])) << 16) |
           (unsigned(std::uint8_t(bytes[i + 2])) << 8) | unsigned(std::uint8_t(bytes[i + 3]));
  };
  return {be32(16), be32(20)};
}

} // namespace vdt_test
