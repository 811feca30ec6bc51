#include "core/io/point_io.h"

#include "core/base/errors.h"
#include "core/io/file_extension.h"
#include "core/io/text_scan.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <optional>
#include <string_view>
#include <system_error>

namespace vdt {
namespace {

// Fields are separated by blanks and/or one comma, so "1 2", "1,2", "1, 2"
// and "1\t2,3" all work; an empty field between commas is an error rather than
// a silently skipped value.
void splitFields(std::string_view line, std::vector<std::string_view>& fields, const std::string& file,
                 long lineNo) {
  fields.clear();
  bool commaPending = false;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (true) {
    while (i < n && text::isBlank(line[i]))
      ++i;
    if (i == n) {
      if (commaPending)
        throw InputError(file, lineNo, "empty field: the line ends with ','");
      return;
    }
    if (line[i] == ',') {
      if (fields.empty())
        throw InputError(file, lineNo, "empty field: the line starts with ','");
      if (commaPending)
        throw InputError(file, lineNo, "empty field between two commas");
      commaPending = true;
      ++i;
      continue;
    }
    std::size_t start = i;
    while (i < n && !text::isBlank(line[i]) && line[i] != ',')
      ++i;
    fields.push_back(line.substr(start, i - start));
    commaPending = false;
  }
}

// Counts and indices are written without a sign, so "-0" is as wrong as "-1".
long parseNonNegative(std::string_view token, const std::string& file, long lineNo, const char* what) {
  const std::optional<long> value = text::scanInteger(token);
  if (!value || token.find('-') != std::string_view::npos)
    throw InputError(file, lineNo,
                     std::string(what) + " must be a whole number >= 0, found " + text::quote(token));
  return *value;
}

// The number of '\n' bounds the number of points; one allocation instead of
// ~20 regrowths at 10^6 points.
std::size_t lineCountBound(const std::string& data) {
  return static_cast<std::size_t>(std::count(data.begin(), data.end(), '\n')) + 1;
}

PointSet readXyz(const std::string& path) {
  const std::string data = text::readWholeFile(path);
  PointSet result;
  result.points.reserve(lineCountBound(data));
  text::LineCursor lines(data);
  std::vector<std::string_view> fields;
  std::string_view line;
  std::size_t firstCount = 0;
  long firstLine = 0;
  bool allZ0 = true;
  while (lines.next(line)) {
    const long lineNo = lines.number();
    splitFields(line, fields, path, lineNo);
    if (fields.size() != 2 && fields.size() != 3)
      throw InputError(path, lineNo, "expected 2 or 3 numbers, found " + std::to_string(fields.size()));
    if (firstCount == 0) {
      firstCount = fields.size();
      firstLine = lineNo;
    } else if (fields.size() != firstCount) {
      throw InputError(path, lineNo,
                       "this line has " + std::to_string(fields.size()) + " numbers but line " +
                           std::to_string(firstLine) + " has " + std::to_string(firstCount) +
                           "; all points must have the same number of coordinates");
    }
    glm::dvec3 p(0.0);
    for (std::size_t k = 0; k < fields.size(); ++k) {
      try {
        p[static_cast<glm::length_t>(k)] = text::parseFiniteDouble(fields[k], path, lineNo);
      } catch (const InputError& e) {
        // A column-title row such as "x,y,z" is the usual culprit on the first line.
        if (result.points.empty())
          throw InputError(std::string(e.what()) + " (comment out a header line with '#')");
        throw;
      }
    }
    allZ0 = allZ0 && p.z == 0.0;
    result.points.push_back(p);
  }
  if (result.points.empty())
    throw InputError(path + ": no points (the file is empty or has only comments and blank lines)");
  result.dim = allZ0 ? 2 : 3;
  return result;
}

// TetGen/Triangle .node. A header with fewer than four fields gets TetGen's
// defaults (dimension 3, no attributes, no markers), as TetGen itself reads it.
PointSet readNode(const std::string& path) {
  const std::string data = text::readWholeFile(path);
  text::LineCursor lines(data);
  std::vector<std::string_view> fields;
  std::string_view line;
  if (!lines.next(line))
    throw InputError(path + ": no points (the file is empty or has only comments and blank lines)");
  const long headerLine = lines.number();
  splitFields(line, fields, path, headerLine);
  if (fields.size() > 4)
    throw InputError(path, headerLine,
                     "the header must be '<#points> <dimension> <#attributes> <#boundary markers>', found " +
                         std::to_string(fields.size()) + " fields");
  const long count = parseNonNegative(fields[0], path, headerLine, "the number of points");
  const long dim = fields.size() > 1 ? parseNonNegative(fields[1], path, headerLine, "the dimension") : 3;
  const long attributes =
      fields.size() > 2 ? parseNonNegative(fields[2], path, headerLine, "the number of attributes") : 0;
  const long markers =
      fields.size() > 3 ? parseNonNegative(fields[3], path, headerLine, "the number of boundary markers") : 0;
  if (count == 0)
    throw InputError(path, headerLine, "the header says the file has no points");
  if (dim != 2 && dim != 3)
    throw InputError(path, headerLine, "the dimension must be 2 or 3, found " + std::to_string(dim));
  if (markers > 1)
    throw InputError(path, headerLine,
                     "the number of boundary markers must be 0 or 1, found " + std::to_string(markers));
  // Each field takes at least two bytes, so no line of this file can hold
  // more; the bound also keeps the field count below overflow.
  if (static_cast<std::size_t>(attributes) > data.size() / 2)
    throw InputError(path, headerLine,
                     "the header says " + std::to_string(attributes) +
                         " attributes per point, more than any line of this file can hold");
  const std::size_t expected = static_cast<std::size_t>(1 + dim + attributes + markers);
  const std::string layout = "expected " + std::to_string(expected) + " fields (index, " +
                             std::to_string(dim) + " coordinates, " + std::to_string(attributes) +
                             " attributes, " + std::to_string(markers) + " boundary markers)";

  PointSet result;
  // The header count is untrusted: cap the reservation by what the file can hold.
  result.points.reserve(std::min(static_cast<std::size_t>(count), lineCountBound(data)));
  long nextIndex = 0;
  bool allZ0 = true;
  while (static_cast<long>(result.points.size()) < count && lines.next(line)) {
    const long lineNo = lines.number();
    splitFields(line, fields, path, lineNo);
    if (fields.size() != expected)
      throw InputError(path, lineNo, layout + ", found " + std::to_string(fields.size()));
    const long index = parseNonNegative(fields[0], path, lineNo, "the point index");
    if (result.points.empty()) {
      if (index > 1)
        throw InputError(path, lineNo,
                         "the first point index must be 0 or 1, found " + std::to_string(index));
      nextIndex = index;
    } else if (index != nextIndex) {
      // .ele and .face files refer to points by these numbers; a gap means the
      // file was cut or edited and the references would be off.
      throw InputError(path, lineNo,
                       "expected point index " + std::to_string(nextIndex) + ", found " +
                           std::to_string(index));
    }
    ++nextIndex;
    glm::dvec3 p(0.0);
    for (long k = 0; k < dim; ++k)
      p[static_cast<glm::length_t>(k)] =
          text::parseFiniteDouble(fields[static_cast<std::size_t>(1 + k)], path, lineNo);
    for (long k = 0; k < attributes; ++k)
      text::parseFiniteDouble(fields[static_cast<std::size_t>(1 + dim + k)], path, lineNo);
    if (markers == 1) {
      // Triangle writes negative markers for some boundaries: any integer is fine.
      std::string_view m = fields.back();
      long marker = 0;
      auto [ptr, ec] = std::from_chars(m.data(), m.data() + m.size(), marker);
      if (ec != std::errc() || ptr != m.data() + m.size())
        throw InputError(path, lineNo, "the boundary marker must be a whole number, found " + text::quote(m));
    }
    allZ0 = allZ0 && p.z == 0.0;
    result.points.push_back(p);
  }
  if (static_cast<long>(result.points.size()) < count)
    throw InputError(path, headerLine,
                     "the header says " + std::to_string(count) + " points but the file has only " +
                         std::to_string(result.points.size()));
  if (lines.next(line))
    throw InputError(path, lines.number(),
                     "unexpected line after the " + std::to_string(count) + " points the header announces");
  result.dim = allZ0 ? 2 : 3;
  return result;
}

} // namespace

void requirePointPath(const std::string& path) {
  const std::string ext = lowercaseExtension(path);
  if (ext != ".xyz" && ext != ".txt" && ext != ".node")
    throw InputError(path + ": unknown point file extension" + (ext.empty() ? "" : " '" + ext + "'") +
                     " (accepted: .xyz, .txt, .node)");
}

PointSet readPoints(const std::string& path) {
  requirePointPath(path);
  return lowercaseExtension(path) == ".node" ? readNode(path) : readXyz(path);
}

} // namespace vdt
