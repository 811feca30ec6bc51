#pragma once
// SIGINT, SIGTERM and SIGHUP (Ctrl+C, kill, a closed terminal) must not leave
// the temporaries of an unfinished write behind (SPEC §3: a failure never
// leaves a half-written file). The writers register each temporary path
// while it lives; the handler unlinks them with async-signal-safe calls only
// and re-raises the signal with its default disposition, so the process
// still ends the way the signal asks (exit status 128 + signal in a shell).
//
// The registry is process-wide state, the one exception to "no globals":
// a signal handler can reach nothing else.
#include <string>

namespace vdt {

// Installs the handlers, once per process; a signal that was ignored at
// start (nohup, a background job of a non-interactive shell) stays ignored.
void removeTemporariesOnSignal();

// A registered temporary: a file, or a folder whose entries (one level, no
// subfolders) are removed with it. Registration ends with the object; the
// path itself is then the owner's business (renamed into place or removed).
class TemporaryPath {
public:
  enum class Kind { File, Folder };
  explicit TemporaryPath(const std::string& path, Kind kind = Kind::File);
  ~TemporaryPath();
  TemporaryPath(const TemporaryPath&) = delete;
  TemporaryPath& operator=(const TemporaryPath&) = delete;

private:
  int slot_;
};

// While this lives, a signal waits: the handler only notes it, and it is
// handled (temporaries removed, signal re-raised) when the last guard goes.
// For the few renames that move a finished folder's files into place, so that
// an interrupt leaves either all old or all new files, never a mix.
class DeferSignals {
public:
  DeferSignals();
  ~DeferSignals();
  DeferSignals(const DeferSignals&) = delete;
  DeferSignals& operator=(const DeferSignals&) = delete;
};

} // namespace vdt
