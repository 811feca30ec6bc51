#pragma once
// Outputs are written to a temporary name beside the target and renamed over
// it, so a failure never leaves a half-written file or clobbers an existing one
// (SPEC §3).
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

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

// Files that belong together (TetGen's .node and .ele): every temporary is
// written and flushed first, then all are renamed, in order, while signals
// wait (signal_cleanup.h), so an interrupt leaves all old files or all new
// ones. A failure before the renames leaves every target as it was; a rename
// failing after others succeeded (rare: the same directory, files already
// flushed) throws an InputError that names the targets already replaced.
struct AtomicOutput {
  std::string target;
  std::function<bool(const std::string& tmp)> write;
};
void writeAtomicallyTogether(const std::vector<AtomicOutput>& outputs);

// The whole content at once, bytes as given (binary-safe). Short writes and a
// failing close (full disk, file size limit) throw InputError with the reason.
void writeTextAtomically(const std::string& target, const std::string& content);

// stdout is an output too (`vdt eval m.off > q.json`): the text written and
// flushed at once, a short write, a full disk or a closed stdout throwing
// InputError "cannot write stdout: REASON".
void writeStdout(const std::string& text);

// For the end of the program: flushes std::cout and stdout; when anything
// written to them was lost, says so on stderr ("vdt: error: cannot write
// stdout: REASON") and turns a successful exit code into 2, the code of
// every "cannot write" (SPEC §3: bad usage or bad input, as an unwritable
// --out is).
int checkedStdout(int exitCode);

// A folder of outputs that belong together (`optimize --out DIR`, SPEC §3):
// an interrupted or failed run leaves DIR as it was, the previous run's files
// complete, never beside some of the new ones. The files are written into a
// temporary folder (registered for removal on a signal, signal_cleanup.h)
// that commit() moves into place:
//  - DIR absent: the temporary is a hidden sibling and is renamed to DIR, so
//    DIR appears complete or not at all (and a bad input leaves no folder);
//  - DIR present: the temporary is a hidden folder inside it (same
//    filesystem, and DIR's parent need not be writable) and its files are
//    renamed over DIR's own while signals wait (a few renames). DIR's other
//    files stay: it may be a folder the user keeps other things in, so it is
//    not swapped as a whole.
class OutputFolder {
public:
  // Checks DIR (a folder or absent) and creates the temporary folder, and
  // DIR's missing parents; throws InputError "cannot write DIR: REASON".
  explicit OutputFolder(const std::string& dir);
  // Not committed: the temporary folder and the parents created are removed.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // write(path) writes the output called `name` at `path` (in the temporary
  // folder until commit()); an InputError it throws names DIR/NAME, the
  // file the user asked for, rather than the temporary.
  void write(const std::string& name, const std::function<void(const std::string& path)>& write) const;
  // Moves the files in. `previous`: names of earlier outputs in DIR (another
  // run's formats) that are removed unless this run wrote them too.
  void commit(const std::vector<std::string>& previous);

private:
  void removeCreatedParents();

  std::filesystem::path dir_, staging_;
  bool dirExisted_ = false, committed_ = false;
  std::vector<std::filesystem::path> createdParents_; // deepest last
  std::unique_ptr<class TemporaryPath> registered_;
};

} // namespace vdt
