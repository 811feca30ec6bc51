#pragma once
// Outputs are written to a temporary name beside the target and renamed over
// it, so a failure never leaves a half-written file or clobbers an existing one
// (SPEC §3).
#include <functional>
#include <string>

namespace vdt {

// A temporary path in the same directory as `target` that keeps its
// extension (writers such as OpenMesh's pick the format from it).
std::string temporarySibling(const std::string& target);

// Calls write(tmpPath); on success renames tmpPath to target, on any
// exception removes tmpPath and rethrows. write() returns false to signal a
// failure that has no exception; that throws InputError naming the target.
void writeAtomically(const std::string& target, const std::function<bool(const std::string&)>& write);

// Convenience: the whole text content at once.
void writeTextAtomically(const std::string& target, const std::string& content);

} // namespace vdt
