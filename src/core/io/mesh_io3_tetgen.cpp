// TetGen .node + .ele, as TetGen reads and writes them: a header line, then
// one record a line, numbered from 0 or 1; '#' starts a comment.
#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/io/mesh_io3_detail.h"
#include "core/io/tet_orientation.h"
#include "core/io/text_scan.h"
#include "core/io/text_write.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>

namespace vdt::mesh_io3_detail {
namespace {

// Counts and indices are written without a sign, so "-0" is as wrong as "-1".
long nonNegative(std::string_view token, const std::string& file, long line, const std::string& what) {
  const std::optional<long> value = text::scanInteger(token);
  if (!value || token.find('-') != std::string_view::npos)
    text::fail(file, line, what + " must be a whole number >= 0, found " + text::quote(token));
  return *value;
}

std::size_t lineCountBound(const std::string& data) {
  return static_cast<std::size_t>(std::count(data.begin(), data.end(), '\n')) + 1;
}

// Records are numbered consecutively from 0 or 1; a gap means the file was
// cut or edited, and references into it would be off.
class Numbering {
public:
  Numbering(const std::string& file, const char* what) : file_(file), what_(what) {}

  long check(std::string_view token, long line) {
    const long index = nonNegative(token, file_, line, std::string("the ") + what_ + " number");
    if (!started_) {
      if (index > 1)
        text::fail(file_, line,
                   std::string("the first ") + what_ + " number must be 0 or 1, found " +
                       std::to_string(index));
      first_ = next_ = index;
      started_ = true;
    } else if (index != next_) {
      text::fail(file_, line,
                 std::string("expected ") + what_ + " number " + std::to_string(next_) + ", found " +
                     std::to_string(index));
    }
    return next_++;
  }
  long first() const { return first_; }

private:
  const std::string& file_;
  const char* what_;
  bool started_ = false;
  long first_ = 0, next_ = 0;
};

struct NodeFile {
  std::vector<glm::dvec3> points;
  long firstIndex = 0;
};

NodeFile readNode(const std::string& path) {
  const std::string data = text::readWholeFile(path);
  text::LineCursor lines(text::withoutByteOrderMark(data));
  std::string_view line;
  if (!lines.next(line))
    text::fail(path, 0, "no points (the file is empty or has only comments and blank lines)");
  const long headerLine = lines.number();
  std::vector<std::string_view> f = text::splitBlanks(line);
  // Fewer than four fields get TetGen's defaults, as TetGen reads them.
  if (f.size() > 4)
    text::fail(path, headerLine,
               "the header must be '<#points> <dimension> <#attributes> <#boundary markers>', found " +
                   std::to_string(f.size()) + " fields");
  const long count = nonNegative(f[0], path, headerLine, "the number of points");
  const long dim = f.size() > 1 ? nonNegative(f[1], path, headerLine, "the dimension") : 3;
  const long attributes = f.size() > 2 ? nonNegative(f[2], path, headerLine, "the number of attributes") : 0;
  const long markers =
      f.size() > 3 ? nonNegative(f[3], path, headerLine, "the number of boundary markers") : 0;
  if (count == 0)
    text::fail(path, headerLine, "the header says the file has no points");
  if (dim == 2)
    text::fail(path, headerLine,
               "this is a 2D .node file (dimension 2); a tetrahedral mesh needs dimension 3");
  if (dim != 3)
    text::fail(path, headerLine, "the dimension must be 3, found " + std::to_string(dim));
  if (markers > 1)
    text::fail(path, headerLine,
               "the number of boundary markers must be 0 or 1, found " + std::to_string(markers));
  // Each field takes at least two bytes, so no line of this file can hold
  // more; the bound also keeps the field count below overflow.
  if (static_cast<std::size_t>(attributes) > data.size() / 2)
    text::fail(path, headerLine,
               "the header says " + std::to_string(attributes) +
                   " attributes per point, more than any line of this file can hold");
  const std::size_t width = static_cast<std::size_t>(4 + attributes + markers);
  const std::string layout = "expected " + std::to_string(width) + " fields (index, 3 coordinates, " +
                             std::to_string(attributes) + " attributes, " + std::to_string(markers) +
                             " boundary markers)";

  NodeFile node;
  node.points.reserve(std::min(static_cast<std::size_t>(count), lineCountBound(data)));
  Numbering numbering(path, "point");
  while (static_cast<long>(node.points.size()) < count && lines.next(line)) {
    const long lineNo = lines.number();
    f = text::splitBlanks(line);
    if (f.size() != width)
      text::fail(path, lineNo, layout + ", found " + std::to_string(f.size()));
    numbering.check(f[0], lineNo);
    glm::dvec3 p;
    for (int k = 0; k < 3; ++k)
      p[k] = text::parseFiniteDouble(f[static_cast<std::size_t>(1 + k)], path, lineNo);
    for (std::size_t k = 4; k < 4 + static_cast<std::size_t>(attributes); ++k)
      text::parseFiniteDouble(f[k], path, lineNo);
    if (markers == 1 && !text::scanInteger(f.back())) // TetGen writes negative markers too
      text::fail(path, lineNo, "the boundary marker must be a whole number, found " + text::quote(f.back()));
    node.points.push_back(p);
  }
  if (static_cast<long>(node.points.size()) < count)
    text::fail(path, headerLine,
               "the header says " + std::to_string(count) + " points but the file has only " +
                   std::to_string(node.points.size()));
  if (lines.next(line))
    text::fail(path, lines.number(),
               "unexpected line after the " + std::to_string(count) + " points the header announces");
  node.firstIndex = numbering.first();
  return node;
}

// vdt's regions are whole-number tags, as TetGen's -A numbers them and
// Gmsh's physical volumes are. Region attributes that are all whole numbers
// are those tags; otherwise (a .poly's regional attributes may be any
// number) each distinct value gets the tag 1, 2, ... in order of first
// appearance.
std::vector<std::int32_t> regionTags(const std::vector<double>& attributes) {
  const bool whole = std::all_of(attributes.begin(), attributes.end(), [](double a) {
    return a == std::floor(a) && a >= std::numeric_limits<std::int32_t>::min() &&
           a <= std::numeric_limits<std::int32_t>::max();
  });
  std::vector<std::int32_t> tags;
  tags.reserve(attributes.size());
  std::vector<double> seen;
  for (double a : attributes) {
    if (whole) {
      tags.push_back(static_cast<std::int32_t>(a));
      continue;
    }
    auto it = std::find(seen.begin(), seen.end(), a);
    if (it == seen.end())
      it = seen.insert(seen.end(), a);
    tags.push_back(static_cast<std::int32_t>(it - seen.begin()) + 1);
  }
  return tags;
}

std::vector<std::array<std::uint32_t, 4>> parseEle(const std::string& path, const std::string& data,
                                                   const NodeFile& node, std::vector<long>& tetLines,
                                                   std::vector<std::int32_t>& region) {
  text::LineCursor lines(text::withoutByteOrderMark(data));
  std::string_view line;
  if (!lines.next(line))
    text::fail(path, 0, "no tetrahedra (the file is empty or has only comments and blank lines)");
  const long headerLine = lines.number();
  std::vector<std::string_view> f = text::splitBlanks(line);
  if (f.size() > 3)
    text::fail(path, headerLine,
               "the header must be '<#tetrahedra> <nodes per tetrahedron> <#region attributes>', found " +
                   std::to_string(f.size()) + " fields");
  const long count = nonNegative(f[0], path, headerLine, "the number of tetrahedra");
  const long corners =
      f.size() > 1 ? nonNegative(f[1], path, headerLine, "the number of nodes per tetrahedron") : 4;
  const long regions =
      f.size() > 2 ? nonNegative(f[2], path, headerLine, "the number of region attributes") : 0;
  if (count == 0)
    text::fail(path, headerLine, "the header says the file has no tetrahedra");
  if (corners == 10)
    text::fail(path, headerLine, "10-node (second-order) tetrahedra are not supported; only 4-node ones");
  if (corners != 4)
    text::fail(path, headerLine,
               "the number of nodes per tetrahedron must be 4, found " + std::to_string(corners));
  if (regions > 1)
    text::fail(path, headerLine,
               "the number of region attributes must be 0 or 1, found " + std::to_string(regions));
  const std::size_t width = static_cast<std::size_t>(5 + regions);

  const long first = node.firstIndex;
  const long last = first + static_cast<long>(node.points.size()) - 1;
  std::vector<std::array<std::uint32_t, 4>> tets;
  tets.reserve(std::min(static_cast<std::size_t>(count), lineCountBound(data)));
  std::vector<double> attributes;
  Numbering numbering(path, "tetrahedron");
  while (static_cast<long>(tets.size()) < count && lines.next(line)) {
    const long lineNo = lines.number();
    f = text::splitBlanks(line);
    if (f.size() != width)
      text::fail(path, lineNo,
                 "expected " + std::to_string(width) + " fields (index, 4 vertices" +
                     (regions ? ", a region attribute)" : ")") + ", found " + std::to_string(f.size()));
    numbering.check(f[0], lineNo);
    std::array<std::uint32_t, 4> tet{};
    for (std::size_t k = 0; k < 4; ++k) {
      const long v = text::parseInteger(f[1 + k], path, lineNo);
      if (v < first || v > last)
        text::fail(path, lineNo,
                   "vertex index " + std::to_string(v) + " is out of range: the points of " +
                       std::filesystem::path(siblingNodePath(path)).filename().string() + " are " +
                       std::to_string(first) + ".." + std::to_string(last));
      tet[k] = static_cast<std::uint32_t>(v - first);
    }
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = a + 1; b < 4; ++b)
        if (tet[a] == tet[b])
          text::fail(path, lineNo,
                     "the tetrahedron uses vertex " + std::to_string(static_cast<long>(tet[a]) + first) +
                         " twice");
    if (regions)
      attributes.push_back(text::parseFiniteDouble(f[5], path, lineNo));
    tets.push_back(tet);
    tetLines.push_back(lineNo);
  }
  if (static_cast<long>(tets.size()) < count)
    text::fail(path, headerLine,
               "the header says " + std::to_string(count) + " tetrahedra but the file has only " +
                   std::to_string(tets.size()));
  if (lines.next(line))
    text::fail(path, lines.number(),
               "unexpected line after the " + std::to_string(count) + " tetrahedra the header announces");
  region = regionTags(attributes);
  return tets;
}

void writeBytes(const std::string& target, const std::string& tmp, const std::string& content) {
  auto fail = [&](int err) {
    throw InputError("cannot write " + target + ": " +
                     std::error_code(err, std::generic_category()).message());
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f)
    fail(errno);
  const std::size_t written = std::fwrite(content.data(), 1, content.size(), f);
  const int err = errno;
  if (written != content.size()) {
    std::fclose(f);
    fail(err);
  }
  if (std::fclose(f) != 0)
    fail(errno);
}

} // namespace

std::string siblingNodePath(const std::string& elePath) {
  std::filesystem::path p(elePath);
  const std::string ext = p.extension().string();
  const bool upper = ext.size() > 1 && std::isupper(static_cast<unsigned char>(ext[1]));
  p.replace_extension(upper ? ".NODE" : ".node");
  return p.string();
}

TetFile readTetgen(const std::string& path) {
  // The .ele first: a missing or unreadable file the user named is reported
  // as such, not through its sibling.
  const std::string eleData = text::readWholeFile(path);
  const std::string nodePath = siblingNodePath(path);
  std::error_code ec;
  if (!std::filesystem::exists(nodePath, ec))
    throw InputError(path + ": the points of a TetGen .ele file are read from " + nodePath +
                     ", which does not exist");
  NodeFile node = readNode(nodePath);
  TetFile file;
  file.mesh.tets = parseEle(path, eleData, node, file.tetLine, file.mesh.region);
  file.mesh.points = std::move(node.points);
  return file;
}

void writeTetgen(const std::string& path, const TetMesh& mesh) {
  const std::string nodePath = siblingNodePath(path);
  const bool markers = !mesh.boundary.empty();
  std::string node;
  node.reserve(mesh.points.size() * 64 + 128);
  node += "# TetGen .node written by vdt: <#points> <dimension> <#attributes> <#boundary markers>\n";
  text::appendInteger(node, static_cast<long long>(mesh.points.size()));
  node += markers ? " 3 0 1\n" : " 3 0 0\n";
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    text::appendInteger(node, static_cast<long long>(i) + 1);
    for (int k = 0; k < 3; ++k) {
      node += ' ';
      text::appendNumber(node, mesh.points[i][k]);
    }
    if (markers)
      node += mesh.boundary[i] ? " 1" : " 0";
    node += '\n';
  }
  std::string ele;
  ele.reserve(mesh.tets.size() * 48 + 128);
  ele += "# TetGen .ele written by vdt (points in " + std::filesystem::path(nodePath).filename().string() +
         ", numbered from 1): <#tetrahedra> <nodes per tetrahedron> <#region attributes>\n";
  const bool regions = mesh.region.size() == mesh.tets.size() && !mesh.tets.empty();
  text::appendInteger(ele, static_cast<long long>(mesh.tets.size()));
  ele += regions ? " 4 1\n" : " 4 0\n";
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    text::appendInteger(ele, static_cast<long long>(t) + 1);
    for (std::uint32_t v : fileOrder(mesh.points, mesh.tets[t])) {
      ele += ' ';
      text::appendInteger(ele, static_cast<long long>(v) + 1);
    }
    if (regions) {
      ele += ' ';
      text::appendInteger(ele, mesh.region[t]);
    }
    ele += '\n';
  }

  // Both temporaries written and flushed, then renamed while signals wait:
  // the pair is always both old or both new (atomic_file.h).
  writeAtomicallyTogether({{nodePath,
                            [&](const std::string& tmp) {
                              writeBytes(nodePath, tmp, node);
                              return true;
                            }},
                           {path, [&](const std::string& tmp) {
                              writeBytes(path, tmp, ele);
                              return true;
                            }}});
}

} // namespace vdt::mesh_io3_detail
