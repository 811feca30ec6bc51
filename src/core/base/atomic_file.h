#pragma once
// Outputs are written to a temporary name beside the target and renamed over
// it, so a failure never leaves a half-written file or clobbers an existing one
// (SPEC §3).
#include <functional>
#include <string>

namespace vdt {

// A hidden, unique path in the same directory as `target` (so the rename
// stays on one filesystem) that keeps its extension (writers such as
// OpenMesh's pick the format from it): "dir/name.off" gives
// "dir/.name.tmp-<pid>-<counter>.off".
std::string temporarySibling(const std::string& target);

// Creates the temporary (exclusively, so a missing or unwritable directory is
// reported with its reason before write runs), calls write(tmpPath), flushes
// it to disk and renames it over target, keeping target's permissions when it
// existed. write() may overwrite the empty file it is given. On any exception
// the temporary is removed and the exception rethrown unchanged; write()
// returning false, or a failing create/flush/rename, throws InputError
// "cannot write TARGET: REASON".
void writeAtomically(const std::string& target, const std::function<bool(const std::string&)>& write);

// The whole content at once, bytes as given (binary-safe). Short writes and a
// failing close (full disk, file size limit) throw InputError with the reason.
void writeTextAtomically(const std::string& target, const std::string& content);

} // namespace vdt
