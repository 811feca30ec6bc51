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

// --- OutputFolder: the files of `optimize --out DIR` appear together ---

void writeInto(const vdt::OutputFolder& folder, const std::string& name, const std::string& text) {
  folder.write(name, [&](const std::string& path) { vdt::writeTextAtomically(path, text); });
}

TEST_F(AtomicFile, OutputFolderAppearsOnlyWhenCommitted) {
  const fs::path out = dir_ / "new" / "out";
  {
    vdt::OutputFolder folder(out.string() + "/");
    writeInto(folder, "a.txt", "a");
    writeInto(folder, "b.txt", "b");
    EXPECT_FALSE(fs::exists(out));
    folder.commit({});
  }
  EXPECT_EQ(slurp(out / "a.txt"), "a");
  EXPECT_EQ(slurp(out / "b.txt"), "b");
  EXPECT_EQ(listing(), std::set<std::string>{"new"});
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "new"), fs::directory_iterator()), 1);
}

TEST_F(AtomicFile, UncommittedOutputFolderLeavesNothingNotEvenItsParents) {
  {
    vdt::OutputFolder folder((dir_ / "p" / "q" / "out").string());
    writeInto(folder, "a.txt", "a");
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(AtomicFile, CommitIntoAnExistingFolderReplacesEarlierOutputsAndKeepsOtherFiles) {
  fs::create_directory(dir_ / "out");
  spit(dir_ / "out" / "stats.json", "old");
  spit(dir_ / "out" / "before.off", "old mesh");
  spit(dir_ / "out" / "notes.txt", "mine");
  {
    vdt::OutputFolder folder((dir_ / "out").string());
    writeInto(folder, "stats.json", "new");
    writeInto(folder, "before.mesh", "new mesh");
    EXPECT_EQ(slurp(dir_ / "out" / "stats.json"), "old"); // until the commit
    folder.commit({"stats.json", "before.off", "before.mesh"});
  }
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_ / "out"))
    names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"before.mesh", "notes.txt", "stats.json"}));
  EXPECT_EQ(slurp(dir_ / "out" / "stats.json"), "new");
  EXPECT_EQ(slurp(dir_ / "out" / "notes.txt"), "mine");
}

TEST_F(AtomicFile, OutputFolderErrorsNameTheFolderNotItsTemporary) {
  spit(dir_ / "file", "x");
  try {
    vdt::OutputFolder folder((dir_ / "file").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + (dir_ / "file").string() + ": it exists and is not a folder");
  }
  vdt::OutputFolder folder((dir_ / "out").string());
  try {
    folder.write("a.txt", [](const std::string& path) { vdt::writeTextAtomically(path + "/no/such", "x"); });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("cannot write " + (dir_ / "out" / "a.txt").string() + "/no/such", 0), 0u)
        << e.what();
  }
}

} // namespace
