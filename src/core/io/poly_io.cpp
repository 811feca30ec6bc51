#include "core/io/poly_io.h"

#include "core/base/errors.h"
#include "core/io/file_extension.h"
#include "core/io/text_scan.h"

#include <filesystem>
#include <limits>
#include <optional>
#include <string_view>

namespace vdt {
namespace {

using Fields = std::vector<std::string_view>;

// One file being read: its name for messages and its lines.
struct Source {
  std::string path;
  std::string data;
  text::LineCursor lines;

  explicit Source(const std::string& p) : path(p), data(text::readWholeFile(p)), lines(data) {}
  Source(const Source&) = delete;
  Source& operator=(const Source&) = delete;

  [[noreturn]] void fail(const std::string& message) const { text::fail(path, lines.number(), message); }
  [[noreturn]] void failAt(long line, const std::string& message) const { text::fail(path, line, message); }

  // The next line's fields, or nullopt at the end of the file.
  std::optional<Fields> next() {
    std::string_view line;
    if (!lines.next(line))
      return std::nullopt;
    return text::splitBlanks(line);
  }
};

// Counts, numbers and indices are written without a sign ("-0" is as wrong as
// "-1") and must fit the 32-bit indices of the mesh.
std::uint32_t parseCount(const Source& src, std::string_view token, const std::string& what) {
  const std::optional<long> value = text::scanInteger(token);
  if (!value || token.find('-') != std::string_view::npos)
    src.fail(what + " must be a whole number >= 0, found " + text::quote(token));
  if (*value >= static_cast<long>(std::numeric_limits<std::uint32_t>::max()))
    src.fail(what + " " + text::quote(token) + " is too large");
  return static_cast<std::uint32_t>(*value);
}

std::uint32_t parseOptional(const Source& src, const Fields& f, std::size_t k, std::uint32_t fallback,
                            const std::string& what) {
  return k < f.size() ? parseCount(src, f[k], what) : fallback;
}

void parseMarker(const Source& src, std::string_view token) {
  // Triangle writes negative markers for some boundaries: any integer.
  if (!text::scanInteger(token))
    src.fail("the boundary marker must be a whole number, found " + text::quote(token));
}

// A section's header line: between 1 and maxFields fields.
Fields header(Source& src, const std::string& layout, std::size_t maxFields, const std::string& after) {
  std::optional<Fields> f = src.next();
  if (!f)
    src.fail("the file ends " + after + "; expected the header '" + layout + "'");
  if (f->size() > maxFields)
    src.fail("the header must be '" + layout + "', found " + std::to_string(f->size()) + " fields");
  return *f;
}

// The records of a section: `count` lines of `fields` fields each, numbered
// consecutively from 0 or 1. Calls record(fields) for each and returns the
// number of the first record.
template <class Record>
std::uint32_t records(Source& src, long headerLine, std::uint32_t count, const char* noun,
                      const std::string& layout, std::size_t fields, std::size_t maxFields, Record&& record) {
  std::uint32_t base = 0;
  for (std::uint32_t k = 0; k < count; ++k) {
    std::optional<Fields> f = src.next();
    if (!f)
      src.failAt(headerLine, "the header says " + std::to_string(count) + " " + noun +
                                 "s but the file ends after " + std::to_string(k));
    if (f->size() < fields || f->size() > maxFields)
      src.fail("a " + std::string(noun) + " line is '" + layout + "': expected " + std::to_string(fields) +
               (maxFields > fields ? " or " + std::to_string(maxFields) : std::string()) + " fields, found " +
               std::to_string(f->size()) + " (this would be " + noun + " " + std::to_string(k + 1) +
               " of the " + std::to_string(count) + " that line " + std::to_string(headerLine) +
               " announces)");
    const std::uint32_t number = parseCount(src, (*f)[0], std::string("the ") + noun + " number");
    if (k == 0) {
      if (number > 1)
        src.fail(std::string("the first ") + noun + " number must be 0 or 1, found " +
                 std::to_string(number));
      base = number;
    } else if (number != base + k) {
      src.fail("expected " + std::string(noun) + " number " + std::to_string(base + k) + ", found " +
               std::to_string(number));
    }
    record(*f);
  }
  return base;
}

struct Points {
  std::vector<glm::dvec2> points;
  std::uint32_t base = 0;
};

// The point section, of a .poly or of its .node: the header is the next line.
Points readPointSection(Source& src, bool inPoly) {
  const std::string layout = "<#points> <dimension> <#attributes> <#boundary markers>";
  const Fields h = header(src, layout, 4, "before any point");
  const long headerLine = src.lines.number();
  Points result;
  const std::uint32_t count = parseCount(src, h[0], "the number of points");
  const std::uint32_t dim = parseOptional(src, h, 1, 2, "the dimension");
  const std::uint32_t attributes = parseOptional(src, h, 2, 0, "the number of attributes");
  const std::uint32_t markers = parseOptional(src, h, 3, 0, "the number of boundary markers");
  if (dim != 2)
    src.fail("the dimension must be 2 (a planar graph), found " + std::to_string(dim));
  if (markers > 1)
    src.fail("the number of boundary markers must be 0 or 1, found " + std::to_string(markers));
  if (count == 0 && !inPoly)
    src.fail("the header says the file has no points");
  if (count == 0)
    return result; // the caller reads the .node
  if (attributes > 1000)
    src.fail("the number of attributes " + std::to_string(attributes) + " is implausible");
  const std::size_t fields = 3 + attributes + markers;
  const std::string line = "<point #> <x> <y>" + std::string(attributes ? " <attributes>" : "") +
                           (markers ? " <boundary marker>" : "");
  result.points.reserve(std::min<std::size_t>(count, src.data.size() / 4 + 1));
  result.base = records(src, headerLine, count, "point", line, fields, fields, [&](const Fields& f) {
    const long lineNo = src.lines.number();
    const glm::dvec2 p{text::parseFiniteDouble(f[1], src.path, lineNo),
                       text::parseFiniteDouble(f[2], src.path, lineNo)};
    for (std::size_t k = 3; k < 3 + attributes; ++k)
      text::parseFiniteDouble(f[k], src.path, lineNo);
    if (markers)
      parseMarker(src, f.back());
    result.points.push_back(p);
  });
  return result;
}

void readSegments(Source& src, Pslg& pslg) {
  const Fields h = header(src, "<#segments> <#boundary markers>", 2, "after the points");
  const long headerLine = src.lines.number();
  const std::uint32_t count = parseCount(src, h[0], "the number of segments");
  const std::uint32_t markers = parseOptional(src, h, 1, 0, "the number of boundary markers");
  if (markers > 1)
    src.fail("the number of boundary markers must be 0 or 1, found " + std::to_string(markers));
  const std::size_t n = pslg.points.size();
  const std::uint32_t first = pslg.pointBase;
  const auto endpoint = [&](std::string_view token) {
    const std::uint32_t i = parseCount(src, token, "a segment endpoint");
    if (i < first || i - first >= n)
      src.fail("segment endpoint " + std::to_string(i) + " is not a point number (the points are numbered " +
               std::to_string(first) + " to " + std::to_string(first + n - 1) + ")");
    return i - first;
  };
  const std::string line =
      "<segment #> <endpoint> <endpoint>" + std::string(markers ? " <boundary marker>" : "");
  pslg.segments.reserve(std::min<std::size_t>(count, src.data.size() / 4 + 1));
  pslg.segmentBase =
      records(src, headerLine, count, "segment", line, 3 + markers, 3 + markers, [&](const Fields& f) {
        const std::uint32_t a = endpoint(f[1]), b = endpoint(f[2]);
        if (a == b)
          src.fail("the segment joins point " + std::to_string(a + first) + " to itself");
        if (markers)
          parseMarker(src, f[3]);
        pslg.segments.push_back({a, b});
        pslg.segmentLine.push_back(src.lines.number());
      });
}

void readHoles(Source& src, Pslg& pslg) {
  const Fields h = header(src, "<#holes>", 1, "after the segments");
  const long headerLine = src.lines.number();
  const std::uint32_t count = parseCount(src, h[0], "the number of holes");
  pslg.holeBase = records(src, headerLine, count, "hole", "<hole #> <x> <y>", 3, 3, [&](const Fields& f) {
    const long lineNo = src.lines.number();
    pslg.holes.push_back(
        {text::parseFiniteDouble(f[1], src.path, lineNo), text::parseFiniteDouble(f[2], src.path, lineNo)});
    pslg.holeLine.push_back(lineNo);
  });
}

// Regional attributes and area constraints steer Triangle's refinement,
// which vdt does not do: checked, then dropped.
void readRegions(Source& src) {
  std::optional<Fields> h = src.next();
  if (!h)
    return;
  if (h->size() != 1)
    src.fail("after the holes only the optional region header '<#regions>' may follow, found " +
             std::to_string(h->size()) + " fields");
  const long headerLine = src.lines.number();
  const std::uint32_t count = parseCount(src, (*h)[0], "the number of regions");
  records(src, headerLine, count, "region", "<region #> <x> <y> <attribute> [<maximum area>]", 4, 5,
          [&](const Fields& f) {
            for (std::size_t k = 1; k < f.size(); ++k)
              text::parseFiniteDouble(f[k], src.path, src.lines.number());
          });
}

void expectEnd(Source& src, const std::string& after) {
  if (src.next())
    src.fail("unexpected line after " + after);
}

} // namespace

bool isPolyPath(const std::string& path) {
  return lowercaseExtension(path) == ".poly";
}

Pslg readPoly(const std::string& path) {
  Source src(path);
  Pslg pslg;
  pslg.source = path;
  Points points = readPointSection(src, true);
  if (points.points.empty()) {
    // Triangle's convention: the points are in the .node of the same name.
    const std::string node = std::filesystem::path(path).replace_extension(".node").string();
    const long headerLine = src.lines.number();
    std::optional<Source> opened;
    try {
      opened.emplace(node);
    } catch (const InputError& e) {
      src.failAt(headerLine, "0 points: Triangle then reads them from " + node + ", but " + e.what());
    }
    Source& nodeSrc = *opened;
    points = readPointSection(nodeSrc, false);
    expectEnd(nodeSrc, "the " + std::to_string(points.points.size()) + " points the header announces");
  }
  pslg.points = std::move(points.points);
  pslg.pointBase = points.base;
  readSegments(src, pslg);
  readHoles(src, pslg);
  readRegions(src);
  expectEnd(src, "the regions");
  return pslg;
}

} // namespace vdt
