#include "core/io/mesh_io2_detail.h"
#include "core/io/text_scan.h"

#include <string_view>

namespace vdt::mesh_io2_detail {

// Wavefront OBJ: "v x y z [w | r g b]" and "f v[/vt][/vn] ..." with 1-based or
// negative (relative) indices; everything else (vt, vn, g, usemtl, l, ...)
// carries nothing a 2D triangle mesh needs and is skipped.
RawMesh parseObj(const std::string& data, const std::string& file) {
  text::LineCursor lines(data);
  std::string_view line;
  RawMesh raw;
  std::vector<long> face;
  while (lines.next(line)) {
    const long lineNo = lines.number();
    std::vector<std::string_view> tokens = text::splitBlanks(line);
    if (tokens[0] == "v") {
      if (tokens.size() < 4 || tokens.size() > 8)
        text::fail(file, lineNo,
                   "a vertex line must be 'v x y z', found " + std::to_string(tokens.size() - 1) +
                       " numbers");
      for (std::size_t k = 4; k < tokens.size(); ++k)
        text::parseDouble(tokens[k], file, lineNo);
      raw.points.push_back({text::parseDouble(tokens[1], file, lineNo),
                            text::parseDouble(tokens[2], file, lineNo),
                            text::parseDouble(tokens[3], file, lineNo)});
      raw.pointLines.push_back(lineNo);
    } else if (tokens[0] == "f") {
      face.clear();
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        std::string_view ref = tokens[k].substr(0, tokens[k].find('/'));
        long index = text::parseInteger(ref, file, lineNo);
        if (index == 0)
          text::fail(file, lineNo, "OBJ vertex indices start at 1, found 0");
        // Negative indices count back from the last vertex defined so far.
        face.push_back(index > 0 ? index - 1 : static_cast<long>(raw.points.size()) + index);
      }
      addTriangle(raw, face, file, lineNo);
    }
  }
  return raw;
}

} // namespace vdt::mesh_io2_detail
