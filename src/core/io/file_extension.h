#pragma once
// Choosing a file format by the path's extension, shared by the mesh readers
// and writers (2D and 3D).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace vdt {

// ".OFF" of "a/b.OFF" as ".off"; empty without an extension.
inline std::string lowercaseExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The format `table` pairs with the path's extension (lower case, with the
// dot: ".off"), compared case-insensitively; none for another extension.
template <class Format>
std::optional<Format> formatByExtension(const std::string& path,
                                        std::span<const std::pair<std::string_view, Format>> table) {
  const std::string ext = lowercaseExtension(path);
  for (const auto& [e, format] : table)
    if (ext == e)
      return format;
  return std::nullopt;
}

} // namespace vdt
