#include "core/base/atomic_file.h"

#include "core/base/errors.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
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

void writeAtomically(const std::string& target, const std::function<bool(const std::string&)>& write) {
  const std::string tmp = createTemporary(target);
  try {
    if (!write(tmp))
      fail(target, "the writer reported a failure");
    flushToDisk(target, tmp);
    copyPermissions(target, tmp);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec)
      fail(target, ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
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

} // namespace vdt
