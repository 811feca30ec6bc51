#include "core/base/atomic_file.h"

#include "core/base/errors.h"
#include "core/base/signal_cleanup.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <system_error>

#include <fcntl.h>
#include <stdio_ext.h>
#include <unistd.h>

namespace vdt {
namespace {

namespace fs = std::filesystem;

std::string reason(int err) {
  return std::error_code(err, std::generic_category()).message();
}

[[noreturn]] void fail(const std::string& target, const std::string& why) {
  throw InputError("cannot write " + target + ": " + why);
}

// Creates the temporary with O_EXCL: this both reserves a name no other
// process holds and turns a bad directory into an error message with the real
// reason, which a writer that only returns false (OpenMesh) cannot give.
std::string createTemporary(const std::string& target) {
  for (int attempt = 0;; ++attempt) {
    std::string tmp = temporarySibling(target);
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return tmp;
    }
    // EEXIST only happens when a crashed process with our pid left its files.
    if (errno != EEXIST || attempt >= 100)
      fail(target, reason(errno));
  }
}

// Without this, a crash shortly after the rename can leave an empty target on
// filesystems with delayed allocation; it also reports deferred write errors
// (a full disk seen only at writeback).
void flushToDisk(const std::string& target, const std::string& tmp) {
  int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    fail(target, reason(errno));
  int rc = ::fsync(fd);
  int err = errno;
  ::close(fd);
  if (rc != 0)
    fail(target, reason(err));
}

// A replaced file should not silently change who may read it.
void copyPermissions(const std::string& target, const std::string& tmp) {
  std::error_code ec;
  fs::file_status st = fs::status(target, ec);
  if (!ec && fs::is_regular_file(st))
    fs::permissions(tmp, st.permissions(), ec); // best effort: the content matters more
}

} // namespace

std::string temporarySibling(const std::string& target) {
  static std::atomic<unsigned long> counter{0};
  const fs::path path(target);
  std::string stem = path.stem().string();
  // Keep the name under NAME_MAX (255) even for very long targets; cut at a
  // UTF-8 character boundary so the name stays valid text.
  if (stem.size() > 128) {
    std::size_t cut = 128;
    while (cut > 0 && (static_cast<unsigned char>(stem[cut]) & 0xC0) == 0x80)
      --cut;
    stem.resize(cut);
  }
  std::string name = "." + stem + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                     path.extension().string();
  return (path.parent_path() / name).string();
}

void writeAtomicallyTogether(const std::vector<AtomicOutput>& outputs) {
  std::vector<std::string> tmps;
  std::vector<std::unique_ptr<TemporaryPath>> registered;
  auto removeAll = [&] {
    std::error_code ignored;
    for (const std::string& tmp : tmps)
      fs::remove(tmp, ignored);
  };
  try {
    for (const AtomicOutput& o : outputs) {
      tmps.push_back(createTemporary(o.target));
      registered.push_back(std::make_unique<TemporaryPath>(tmps.back()));
      if (!o.write(tmps.back()))
        fail(o.target, "the writer reported a failure");
      flushToDisk(o.target, tmps.back());
      copyPermissions(o.target, tmps.back());
    }
  } catch (...) {
    removeAll();
    throw;
  }
  // All old files or all new ones; one file's rename is atomic by itself.
  std::optional<DeferSignals> wait;
  if (outputs.size() > 1)
    wait.emplace();
  std::string replaced;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    std::error_code ec;
    fs::rename(tmps[k], outputs[k].target, ec);
    if (ec) {
      removeAll();
      if (replaced.empty())
        fail(outputs[k].target, ec.message());
      throw InputError("cannot write " + outputs[k].target + ": " + ec.message() + "; " + replaced +
                       (k > 1 ? " were" : " was") + " already replaced, so " + (k > 1 ? "they" : "it") +
                       " no longer match" + (k > 1 ? "" : "es") + " the old " + outputs[k].target);
    }
    replaced += (replaced.empty() ? "" : ", ") + outputs[k].target;
  }
}

void writeAtomically(const std::string& target, const std::function<bool(const std::string&)>& write) {
  writeAtomicallyTogether({{target, write}});
}

void writeTextAtomically(const std::string& target, const std::string& content) {
  writeAtomically(target, [&](const std::string& tmp) {
    // stdio rather than ofstream: every failing call leaves errno, so a full
    // disk is reported as "No space left on device", not as a bare failure.
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f)
      fail(target, reason(errno));
    std::size_t written = std::fwrite(content.data(), 1, content.size(), f);
    int err = errno;
    if (written != content.size()) {
      std::fclose(f);
      fail(target, reason(err));
    }
    if (std::fclose(f) != 0) // flushes the buffered tail, which can fail too
      fail(target, reason(errno));
    return true;
  });
}

void writeStdout(const std::string& text) {
  std::cout.flush(); // what came before stays before
  errno = 0;
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), stdout);
  if (written != text.size() || std::fflush(stdout) != 0) {
    const int err = errno;
    // Said once, here: checkedStdout must not find the same loss again.
    __fpurge(stdout);
    std::clearerr(stdout);
    fail("stdout", err != 0 ? reason(err) : "write error");
  }
}

int checkedStdout(int exitCode) {
  errno = 0;
  std::cout.flush();
  const bool lost = !std::cout.good() || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (!lost)
    return exitCode;
  const int err = errno;
  std::cerr << "vdt: error: cannot write stdout: " << (err != 0 ? reason(err) : "write error") << "\n";
  return exitCode == 0 ? 2 : exitCode;
}

OutputFolder::OutputFolder(const std::string& dir) {
  fs::path p(dir);
  if (!p.has_filename()) // "out/"
    p = p.parent_path();
  if (p.empty())
    p = ".";
  dir_ = p;
  std::error_code ec;
  const fs::file_status st = fs::status(dir_, ec);
  dirExisted_ = fs::exists(st);
  if (dirExisted_ && !fs::is_directory(st))
    fail(dir, "it exists and is not a folder");
  auto giveUp = [&](const std::string& why) {
    removeCreatedParents();
    fail(dir, why);
  };
  if (!dirExisted_) {
    // Missing parents now, as the temporary needs its own; they go again if
    // the run fails, so a bad input leaves nothing behind.
    std::vector<fs::path> missing;
    for (fs::path q = fs::absolute(dir_, ec).parent_path(); !q.empty() && !fs::exists(q, ec);
         q = q.parent_path())
      missing.insert(missing.begin(), q);
    for (const fs::path& q : missing) {
      if (!fs::create_directory(q, ec) && ec)
        giveUp("cannot create folder " + q.string() + ": " + ec.message());
      createdParents_.push_back(q);
    }
  }
  staging_ = temporarySibling((dirExisted_ ? dir_ / "outputs" : dir_).string());
  if (!fs::create_directory(staging_, ec))
    giveUp(ec ? ec.message() : "a temporary folder of that name exists");
  registered_ = std::make_unique<TemporaryPath>(staging_.string(), TemporaryPath::Kind::Folder);
}

void OutputFolder::write(const std::string& name,
                         const std::function<void(const std::string& path)>& write) const {
  try {
    write((staging_ / name).string());
  } catch (const InputError& e) {
    std::string message = e.what();
    const std::string staging = staging_.string();
    for (std::size_t at; (at = message.find(staging)) != std::string::npos;)
      message.replace(at, staging.size(), dir_.string());
    throw InputError(message);
  }
}

OutputFolder::~OutputFolder() {
  if (committed_)
    return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  removeCreatedParents();
}

void OutputFolder::removeCreatedParents() {
  std::error_code ec;
  for (auto q = createdParents_.rbegin(); q != createdParents_.rend(); ++q)
    fs::remove(*q, ec); // only while empty
}

void OutputFolder::commit(const std::vector<std::string>& previous) {
  std::error_code ec;
  if (!dirExisted_) {
    fs::rename(staging_, dir_, ec);
    if (ec)
      fail(dir_.string(), ec.message());
    committed_ = true;
    return;
  }
  std::vector<fs::path> written;
  for (const fs::directory_entry& e : fs::directory_iterator(staging_, ec))
    written.push_back(e.path().filename());
  if (ec)
    fail(dir_.string(), ec.message());
  {
    const DeferSignals wait; // all old files or all new ones
    for (const std::string& name : previous)
      if (std::find(written.begin(), written.end(), fs::path(name)) == written.end())
        fs::remove(dir_ / name, ec);
    for (const fs::path& name : written) {
      fs::rename(staging_ / name, dir_ / name, ec);
      if (ec)
        fail((dir_ / name).string(), ec.message());
    }
    fs::remove(staging_, ec);
    committed_ = true;
  }
}

} // namespace vdt
