// Medit ASCII .mesh (the INRIA format that Gmsh, mmg, TetGen and CGAL also
// write): keyword-introduced sections, one record a line.
#include "core/base/errors.h"
#include "core/io/mesh_io3_detail.h"
#include "core/io/tet_orientation.h"
#include "core/io/text_scan.h"
#include "core/io/text_write.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <optional>
#include <string_view>

namespace vdt::mesh_io3_detail {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// Sections skipped with a known record width, so that a count that disagrees
// with its body is caught there rather than as garbage further down. Other
// sections are skipped by their count alone.
std::optional<std::size_t> skippedWidth(const std::string& keyword) {
  struct Known {
    const char* name;
    std::size_t width;
  };
  static constexpr Known kKnown[] = {
      {"edges", 3},
      {"triangles", 4},
      {"quadrilaterals", 5},
      {"hexahedra", 9},
      {"prisms", 7},
      {"pyramids", 6},
      {"corners", 1},
      {"ridges", 1},
      {"requiredvertices", 1},
      {"requirededges", 1},
      {"requiredtriangles", 1},
      {"requiredquadrilaterals", 1},
      {"requiredtetrahedra", 1},
      {"normals", 3},
      {"tangents", 3},
      {"normalatvertices", 2},
      {"tangentatvertices", 2},
      {"normalattrianglevertices", 3},
      {"tangentatedgevertices", 3},
  };
  for (const Known& k : kKnown)
    if (keyword == k.name)
      return k.width;
  return std::nullopt;
}

bool isKeyword(std::string_view token) {
  const std::string k = lower(token);
  return k == "meshversionformatted" || k == "dimension" || k == "vertices" || k == "tetrahedra" ||
         k == "end" || skippedWidth(k).has_value();
}

bool startsLikeKeyword(std::string_view token) {
  return !token.empty() && std::isalpha(static_cast<unsigned char>(token[0]));
}

class MeditReader {
public:
  MeditReader(const std::string& path, std::string_view data) : path_(path), lines_(data) {}

  TetFile read() {
    std::string_view line;
    bool haveVersion = false, haveVertices = false, haveTets = false, haveTriangles = false;
    while (lines_.next(line)) {
      std::vector<std::string_view> tokens = text::splitBlanks(line);
      const long keywordLine = lines_.number();
      if (!startsLikeKeyword(tokens[0]))
        fail(keywordLine, "expected a keyword, found " + text::quote(tokens[0]));
      const std::string keyword = lower(tokens[0]);
      if (!haveVersion && keyword != "meshversionformatted")
        fail(keywordLine, "not a Medit mesh: the first keyword must be MeshVersionFormatted, found " +
                              text::quote(tokens[0]));
      if (keyword == "end") {
        if (tokens.size() != 1)
          fail(keywordLine, "unexpected " + text::quote(tokens[1]) + " after End");
        break;
      }
      const long value = valueOf(tokens, keywordLine);
      const long valueLine = lines_.number();
      if (keyword == "meshversionformatted") {
        if (haveVersion)
          fail(keywordLine, "a second MeshVersionFormatted");
        // Versions 3 and 4 widen integers and reals in binary files; their
        // ASCII text is the same.
        if (value < 1 || value > 4)
          fail(valueLine, "MeshVersionFormatted must be 1, 2, 3 or 4, found " + std::to_string(value));
        haveVersion = true;
      } else if (keyword == "dimension") {
        if (value == 2)
          fail(valueLine, "this is a 2D mesh (Dimension 2); tetrahedral meshes need Dimension 3 "
                          "(2D meshes are read from .off, .obj or .ply)");
        if (value != 3)
          fail(valueLine, "Dimension must be 3, found " + std::to_string(value));
        dimensionLine_ = keywordLine;
      } else if (keyword == "vertices") {
        if (haveVertices)
          fail(keywordLine, "a second Vertices section");
        if (dimensionLine_ == 0)
          fail(keywordLine, "the Vertices section comes before Dimension");
        readVertices(count(value, valueLine), keywordLine);
        haveVertices = true;
      } else if (keyword == "triangles") {
        if (haveTriangles)
          fail(keywordLine, "a second Triangles section");
        readTriangles(count(value, valueLine), keywordLine);
        haveTriangles = true;
      } else if (keyword == "tetrahedra") {
        if (haveTets)
          fail(keywordLine, "a second Tetrahedra section");
        readTets(count(value, valueLine), keywordLine);
        haveTets = true;
      } else {
        skip(keyword, tokens[0], count(value, valueLine), keywordLine);
      }
    }
    if (!haveVersion)
      fail(0, "the file is empty (no MeshVersionFormatted)");
    if (!haveTets)
      fail(0, "no Tetrahedra section (a surface mesh?); a tetrahedral mesh is needed");
    if (rawTets_.empty())
      fail(tetsLine_, "the Tetrahedra section is empty");
    if (!haveVertices)
      fail(0, "no Vertices section");
    checkTets();
    return {std::move(mesh_), std::move(tetLines_), {}};
  }

private:
  [[noreturn]] void fail(long line, const std::string& message) const { text::fail(path_, line, message); }

  // A keyword's number follows it on its line ("Vertices 8") or alone on the
  // next one ("Vertices\n8", as Gmsh writes it).
  long valueOf(const std::vector<std::string_view>& tokens, long keywordLine) {
    std::string_view token;
    if (tokens.size() > 2)
      fail(keywordLine, "expected '" + std::string(tokens[0]) + " <number>', found " +
                            std::to_string(tokens.size()) + " fields");
    if (tokens.size() == 2) {
      token = tokens[1];
    } else {
      std::string_view line;
      if (!lines_.next(line))
        fail(keywordLine, "the file ends before the number that " + text::quote(tokens[0]) + " needs");
      const std::vector<std::string_view> next = text::splitBlanks(line);
      if (next.size() != 1)
        fail(lines_.number(), "expected the number that " + text::quote(tokens[0]) + " needs, found " +
                                  std::to_string(next.size()) + " fields");
      token = next[0];
    }
    const std::optional<long> value = text::scanInteger(token);
    if (!value) {
      if (!isKeyword(tokens[0]))
        fail(keywordLine, "unknown keyword " + text::quote(tokens[0]) +
                              " (expected a section keyword followed by its count)");
      fail(lines_.number(), text::quote(token) + " is not a whole number");
    }
    return *value;
  }

  std::size_t count(long value, long line) const {
    if (value < 0)
      fail(line, "a negative count: " + std::to_string(value));
    return static_cast<std::size_t>(value);
  }

  // The next record of a section; a keyword or the end of the file in its
  // place means the section's count is wrong or the file was cut.
  std::vector<std::string_view> record(const char* section, std::size_t n, std::size_t i, long headerLine) {
    auto announced = [&] {
      return std::string("the ") + section + " section announces " + std::to_string(n) + " records but ";
    };
    std::string_view line;
    if (!lines_.next(line))
      fail(headerLine, announced() + "the file ends after " + std::to_string(i));
    std::vector<std::string_view> tokens = text::splitBlanks(line);
    if (startsLikeKeyword(tokens[0]) && isKeyword(tokens[0]))
      fail(lines_.number(), announced() + "only " + std::to_string(i) + " precede " + text::quote(tokens[0]));
    return tokens;
  }

  void expectWidth(const std::vector<std::string_view>& tokens, std::size_t width,
                   const std::string& what) const {
    if (tokens.size() != width)
      fail(lines_.number(), "expected " + what + ", found " + std::to_string(tokens.size()) + " fields");
  }

  // A section's count is untrusted: it bounds nothing until the lines exist.
  std::size_t reservable(std::size_t n) const { return std::min<std::size_t>(n, 1u << 20); }

  void readVertices(std::size_t n, long headerLine) {
    mesh_.points.reserve(reservable(n));
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<std::string_view> tokens = record("Vertices", n, i, headerLine);
      expectWidth(tokens, 4, "'x y z reference'");
      const long line = lines_.number();
      glm::dvec3 p;
      for (int k = 0; k < 3; ++k)
        p[k] = text::parseFiniteDouble(tokens[static_cast<std::size_t>(k)], path_, line);
      text::parseInteger(tokens[3], path_, line);
      mesh_.points.push_back(p);
    }
  }

  void readTets(std::size_t n, long headerLine) {
    tetsLine_ = headerLine;
    mesh_.tets.reserve(reservable(n));
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<std::string_view> tokens = record("Tetrahedra", n, i, headerLine);
      expectWidth(tokens, 5, "'v1 v2 v3 v4 reference'");
      const long line = lines_.number();
      std::array<long, 4> tet{};
      for (std::size_t k = 0; k < 4; ++k)
        tet[k] = text::parseInteger(tokens[k], path_, line);
      mesh_.region.push_back(reference(tokens[4], line));
      rawTets_.push_back(tet);
      tetLines_.push_back(line);
    }
  }

  // A Medit reference: the tet's region, the triangle's surface tag.
  std::int32_t reference(std::string_view token, long line) const {
    const long r = text::parseInteger(token, path_, line);
    if (r < std::numeric_limits<std::int32_t>::min() || r > std::numeric_limits<std::int32_t>::max())
      fail(line, "the reference " + text::quote(token) + " is out of the range of a 32-bit integer");
    return static_cast<std::int32_t>(r);
  }

  // The triangles and their references: the boundary and interface surfaces
  // as the writer tagged them, written back with the mesh.
  void readTriangles(std::size_t n, long headerLine) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<std::string_view> tokens = record("Triangles", n, i, headerLine);
      expectWidth(tokens, 4, "'v1 v2 v3 reference'");
      const long line = lines_.number();
      std::array<long, 3> tri{};
      for (std::size_t k = 0; k < 3; ++k)
        tri[k] = text::parseInteger(tokens[k], path_, line);
      mesh_.faceTag.push_back(reference(tokens[3], line));
      rawTriangles_.push_back(tri);
      triangleLines_.push_back(line);
    }
  }

  void skip(const std::string& keyword, std::string_view name, std::size_t n, long headerLine) {
    const std::optional<std::size_t> width = skippedWidth(keyword);
    const std::string section(name);
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<std::string_view> tokens = record(section.c_str(), n, i, headerLine);
      if (width)
        expectWidth(tokens, *width, std::to_string(*width) + " fields in a " + section + " record");
    }
  }

  // After the whole file: Medit does not require Vertices before Tetrahedra.
  void checkTets() {
    const long nv = static_cast<long>(mesh_.points.size());
    for (std::size_t t = 0; t < rawTets_.size(); ++t) {
      const auto& raw = rawTets_[t];
      std::array<std::uint32_t, 4> tet{};
      for (std::size_t k = 0; k < 4; ++k) {
        if (raw[k] < 1 || raw[k] > nv)
          fail(tetLines_[t], "vertex index " + std::to_string(raw[k]) +
                                 " is out of range: the vertices are 1.." + std::to_string(nv) +
                                 " (counted from 1)");
        tet[k] = static_cast<std::uint32_t>(raw[k] - 1);
      }
      for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = a + 1; b < 4; ++b)
          if (tet[a] == tet[b])
            fail(tetLines_[t], "the tetrahedron uses vertex " + std::to_string(raw[a]) + " twice");
      mesh_.tets.push_back(tet);
    }
    for (std::size_t f = 0; f < rawTriangles_.size(); ++f) {
      std::array<std::uint32_t, 3> tri{};
      for (std::size_t k = 0; k < 3; ++k) {
        const long v = rawTriangles_[f][k];
        if (v < 1 || v > nv)
          fail(triangleLines_[f], "vertex index " + std::to_string(v) +
                                      " is out of range: the vertices are 1.." + std::to_string(nv) +
                                      " (counted from 1)");
        tri[k] = static_cast<std::uint32_t>(v - 1);
      }
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
        fail(triangleLines_[f], "the triangle uses a vertex twice");
      mesh_.faces.push_back(tri);
    }
  }

  const std::string& path_;
  text::LineCursor lines_;
  TetMesh mesh_;
  std::vector<std::array<long, 4>> rawTets_;
  std::vector<long> tetLines_;
  std::vector<std::array<long, 3>> rawTriangles_;
  std::vector<long> triangleLines_;
  long dimensionLine_ = 0;
  long tetsLine_ = 0;
};

} // namespace

TetFile readMedit(const std::string& path) {
  const std::string data = text::readWholeFile(path);
  if (data.find('\0') != std::string::npos) // never in ASCII text
    text::fail(path, 0, "binary data; only ASCII .mesh is read (binary Medit files are .meshb)");
  return MeditReader(path, text::withoutByteOrderMark(data)).read();
}

std::string formatMedit(const TetMesh& mesh) {
  const std::vector<std::array<std::uint32_t, 3>> faces = boundaryFaces(mesh);
  std::string out;
  out.reserve(mesh.points.size() * 64 + mesh.tets.size() * 40 + faces.size() * 32 + 256);
  out += "MeshVersionFormatted 2\n# tetrahedral mesh written by vdt\nDimension 3\n\nVertices\n";
  text::appendInteger(out, static_cast<long long>(mesh.points.size()));
  out += '\n';
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const auto& p = mesh.points[i];
    for (int k = 0; k < 3; ++k) {
      text::appendNumber(out, p[k]);
      out += ' ';
    }
    out += !mesh.boundary.empty() && mesh.boundary[i] ? "1\n" : "0\n";
  }
  // Medit and Gmsh users expect the boundary surface beside the volume: the
  // file's own tagged triangles when the mesh carries them, else the
  // boundary faces with reference 1.
  const bool tagged = !mesh.faces.empty();
  out += "\nTriangles\n";
  text::appendInteger(out, static_cast<long long>(tagged ? mesh.faces.size() : faces.size()));
  out += '\n';
  for (std::size_t i = 0; i < (tagged ? mesh.faces.size() : faces.size()); ++i) {
    for (std::uint32_t v : tagged ? mesh.faces[i] : faces[i]) {
      text::appendInteger(out, static_cast<long long>(v) + 1);
      out += ' ';
    }
    text::appendInteger(out, tagged && i < mesh.faceTag.size() ? mesh.faceTag[i] : 1);
    out += '\n';
  }
  out += "\nTetrahedra\n";
  text::appendInteger(out, static_cast<long long>(mesh.tets.size()));
  out += '\n';
  const bool regions = mesh.region.size() == mesh.tets.size();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (std::uint32_t v : fileOrder(mesh.points, mesh.tets[t])) {
      text::appendInteger(out, static_cast<long long>(v) + 1);
      out += ' ';
    }
    text::appendInteger(out, regions ? mesh.region[t] : 1); // the region as the tet's reference
    out += '\n';
  }
  out += "\nEnd\n";
  return out;
}

} // namespace vdt::mesh_io3_detail
