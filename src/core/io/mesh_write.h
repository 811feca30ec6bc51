#pragma once
// What the 2D and 3D mesh readers and writers check before they touch a
// file, worded once: the format the extension names, and (writers) finite
// coordinates. A writer checks everything first, so a bad mesh never costs
// an existing file (atomic_file.h does the writing).
#include "core/base/errors.h"
#include "core/io/file_extension.h"

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace vdt {

// The format `table` pairs with the path's extension; otherwise InputError
// "PATH: " followed by `unknown` (the reader's own words: which extensions
// it reads).
template <class Format>
Format readFormatOf(const std::string& path, std::string_view unknown,
                    std::span<const std::pair<std::string_view, Format>> table) {
  if (const std::optional<Format> format = formatByExtension<Format>(path, table))
    return *format;
  throw InputError(path + ": " + std::string(unknown));
}

// The format `table` pairs with the path's extension; otherwise InputError
// "cannot write PATH: unknown KIND file extension (accepted: .a, .b)".
template <class Format>
Format writeFormatOf(const std::string& path, std::string_view kind,
                     std::span<const std::pair<std::string_view, Format>> table) {
  if (const std::optional<Format> format = formatByExtension<Format>(path, table))
    return *format;
  std::string accepted;
  for (const auto& entry : table)
    accepted += (accepted.empty() ? "" : ", ") + std::string(entry.first);
  throw InputError("cannot write " + path + ": unknown " + std::string(kind) +
                   " file extension (accepted: " + accepted + ")");
}

// InputError "cannot write PATH: vertex I has a coordinate that is not a
// finite number" unless p's three coordinates are finite.
template <class Point> void requireFiniteVertex(const std::string& path, std::size_t index, const Point& p) {
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    throw InputError("cannot write " + path + ": vertex " + std::to_string(index) +
                     " has a coordinate that is not a finite number");
}

} // namespace vdt
