#include "core/io/mesh_io2_detail.h"
#include "core/io/text_scan.h"

#include <algorithm>
#include <string_view>

namespace vdt::mesh_io2_detail {

// Geomview OFF: optional [ST][C][N]OFF keyword, "nv nf [ne]", one vertex per
// line, "3 i j k [colour]" per face.
RawMesh parseOff(const std::string& data, const std::string& file) {
  text::LineCursor lines(data);
  std::string_view line;
  if (!lines.next(line))
    text::fail(file, 0, "the file is empty");
  std::vector<std::string_view> tokens = text::splitBlanks(line);
  bool extraVertexData = false;
  const std::string_view keyword = tokens[0];
  if (keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF") {
    std::string_view prefix = keyword.substr(0, keyword.size() - 3);
    if (tokens.size() > 1 && tokens[1] == "BINARY")
      text::fail(file, lines.number(), "binary OFF is not supported; convert the file to ASCII OFF");
    if (prefix.find_first_of("4n") != std::string_view::npos)
      text::fail(file, lines.number(), text::quote(keyword) + " (4D or n-dimensional OFF) is not supported");
    if (prefix.find_first_not_of("STCN") != std::string_view::npos)
      text::fail(file, lines.number(), text::quote(keyword) + " is not an OFF keyword");
    extraVertexData = !prefix.empty(); // normals, colours, texture coordinates follow x y z
    tokens.erase(tokens.begin());
    if (tokens.empty()) {
      if (!lines.next(line))
        text::fail(file, lines.number(), "the file ends before the vertex and face counts");
      tokens = text::splitBlanks(line);
    }
  }
  const long countsLine = lines.number();
  if (tokens.size() < 2 || tokens.size() > 3)
    text::fail(file, countsLine,
               "expected '<#vertices> <#faces> [<#edges>]', found " + std::to_string(tokens.size()) +
                   " fields");
  const long nv = text::parseInteger(tokens[0], file, countsLine);
  const long nf = text::parseInteger(tokens[1], file, countsLine);
  if (nv < 0 || nf < 0)
    text::fail(file, countsLine, "negative vertex or face count");

  RawMesh raw;
  const std::size_t cap = data.size() / 4; // a header count cannot be trusted with an allocation
  raw.points.reserve(std::min(static_cast<std::size_t>(nv), cap));
  for (long i = 0; i < nv; ++i) {
    if (!lines.next(line))
      text::fail(file, countsLine,
                 "the header says " + std::to_string(nv) + " vertices but the file has only " +
                     std::to_string(i));
    tokens = text::splitBlanks(line);
    if (tokens.size() < 3 || (!extraVertexData && tokens.size() != 3))
      text::fail(file, lines.number(),
                 "expected 3 coordinates, found " + std::to_string(tokens.size()) + " fields");
    raw.points.push_back({text::parseDouble(tokens[0], file, lines.number()),
                          text::parseDouble(tokens[1], file, lines.number()),
                          text::parseDouble(tokens[2], file, lines.number())});
    raw.pointLines.push_back(lines.number());
  }
  std::vector<long> face;
  for (long i = 0; i < nf; ++i) {
    if (!lines.next(line))
      text::fail(file, countsLine,
                 "the header says " + std::to_string(nf) + " faces but the file has only " +
                     std::to_string(i));
    const long lineNo = lines.number();
    tokens = text::splitBlanks(line);
    const long k = text::parseInteger(tokens[0], file, lineNo);
    // After the indices a face may carry a colour: an index or 3-4 components.
    if (k < 0 || static_cast<long>(tokens.size()) < 1 + k || static_cast<long>(tokens.size()) > 5 + k)
      text::fail(file, lineNo, "a face line must be '<n> <n vertex indices> [colour]'");
    face.clear();
    for (long j = 1; j <= k; ++j)
      face.push_back(text::parseInteger(tokens[static_cast<std::size_t>(j)], file, lineNo));
    addTriangle(raw, face, file, lineNo);
  }
  if (lines.next(line))
    text::fail(file, lines.number(), "unexpected content after the last face");
  return raw;
}

} // namespace vdt::mesh_io2_detail
