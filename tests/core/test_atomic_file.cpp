#include "core/base/atomic_file.h"
#include "core/base/errors.h"

#include "temp_dir_test.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

namespace fs = std::filesystem;
using vdt::InputError;

namespace {

class AtomicFile : public vdt::testing::TempDirTest {};

void spit(const fs::path& path, const std::string& content) {
  std::ofstream(path, std::ios::binary) << content;
}

TEST_F(AtomicFile, TemporarySiblingIsHiddenBesideTheTargetAndKeepsTheExtension) {
  const std::string target = (dir_ / "name.off").string();
  const fs::path a = vdt::temporarySibling(target);
  const fs::path b = vdt::temporarySibling(target);
  EXPECT_NE(a, b);
  EXPECT_EQ(a.parent_path(), dir_);
  EXPECT_EQ(a.extension(), ".off");
  const std::string prefix = ".name.tmp-" + std::to_string(::getpid()) + "-";
  EXPECT_EQ(a.filename().string().rfind(prefix, 0), 0u) << a;
  EXPECT_EQ(fs::path(vdt::temporarySibling("x.PLY")).parent_path(), fs::path());
  EXPECT_EQ(fs::path(vdt::temporarySibling("x.PLY")).extension(), ".PLY");
  // A name near NAME_MAX still gives a temporary name the filesystem accepts.
  const std::string longTarget = (dir_ / (std::string(250, 'n') + ".off")).string();
  EXPECT_LE(fs::path(vdt::temporarySibling(longTarget)).filename().string().size(), 255u);
  EXPECT_NO_THROW(vdt::writeTextAtomically(longTarget, "x"));
}

TEST_F(AtomicFile, SuccessfulWriteReplacesTheOldFile) {
  const fs::path target = dir_ / "out.txt";
  spit(target, "old content that is longer than the new one\n");
  std::string seen;
  vdt::writeAtomically(target.string(), [&](const std::string& tmp) {
    seen = tmp;
    EXPECT_EQ(fs::path(tmp).parent_path(), dir_);
    spit(tmp, "new\n");
    return true;
  });
  EXPECT_EQ(slurp(target), "new\n");
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_EQ(listing(), std::set<std::string>{"out.txt"});
}

TEST_F(AtomicFile, WriteTextCreatesAFileWithExactBytes) {
  const fs::path target = dir_ / "bytes.bin";
  const std::string content("a\0b\r\n\xff", 6);
  vdt::writeTextAtomically(target.string(), content);
  EXPECT_EQ(slurp(target), content);
  vdt::writeTextAtomically(target.string(), "");
  EXPECT_EQ(slurp(target), "");
  EXPECT_EQ(listing(), std::set<std::string>{"bytes.bin"});
}

TEST_F(AtomicFile, ThrowingWriterLeavesTheOldFileAndNoTemporary) {
  const fs::path target = dir_ / "keep.off";
  const std::string old = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  spit(target, old);
  std::string tmpSeen;
  EXPECT_THROW(vdt::writeAtomically(target.string(),
                                    [&](const std::string& tmp) -> bool {
                                      tmpSeen = tmp;
                                      spit(tmp, "OFF\n3 1"); // half written
                                      throw std::runtime_error("writer broke");
                                    }),
               std::runtime_error); // rethrown as it was, not wrapped
  EXPECT_FALSE(tmpSeen.empty());
  EXPECT_EQ(slurp(target), old);
  EXPECT_EQ(listing(), std::set<std::string>{"keep.off"});
}

TEST_F(AtomicFile, WriterReturningFalseThrowsInputErrorNamingTheTarget) {
  const fs::path target = dir_ / "keep.txt";
  spit(target, "old");
  try {
    vdt::writeAtomically(target.string(), [](const std::string& tmp) {
      spit(tmp, "partial");
      return false;
    });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + target.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(listing(), std::set<std::string>{"keep.txt"});
}

TEST_F(AtomicFile, NonexistentDirectoryThrowsInputErrorNamingThePath) {
  const std::string target = (dir_ / "no" / "such" / "x.off").string();
  bool called = false;
  try {
    vdt::writeAtomically(target, [&](const std::string&) { return called = true; });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + target + ": No such file or directory");
  }
  EXPECT_FALSE(called);
  EXPECT_THROW(vdt::writeTextAtomically(target, "x"), InputError);
  EXPECT_TRUE(listing().empty());
}

TEST_F(AtomicFile, TargetThatIsADirectoryThrowsAndLeavesNoTemporary) {
  fs::create_directory(dir_ / "sub.txt");
  EXPECT_THROW(vdt::writeTextAtomically((dir_ / "sub.txt").string(), "x"), InputError);
  EXPECT_EQ(listing(), std::set<std::string>{"sub.txt"});
}

TEST_F(AtomicFile, ReplacedFileKeepsItsPermissions) {
  const fs::path target = dir_ / "private.txt";
  spit(target, "old");
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);
  vdt::writeTextAtomically(target.string(), "new");
  EXPECT_EQ(slurp(target), "new");
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
}

// A short write (here: the file size limit, which fails like a full disk does)
// must be reported, and the old file survive.
TEST_F(AtomicFile, FailedWriteOfTextIsReportedNotIgnored) {
  const fs::path target = dir_ / "big.txt";
  spit(target, "old");
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto previous = std::signal(SIGXFSZ, SIG_IGN); // get EFBIG instead of being killed
  struct rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    vdt::writeTextAtomically(target.string(), std::string(100000, 'x'));
  } catch (const InputError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(message.find("cannot write " + target.string() + ": File too large"), std::string::npos)
      << message;
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(listing(), std::set<std::string>{"big.txt"});
}

} // namespace
