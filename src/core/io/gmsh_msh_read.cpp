// Reading Gmsh .msh 2.2 and 4.1, ASCII and binary. One cursor serves both
// encodings: section keywords, 2.2's counts and $PhysicalNames are text in
// either, the rest is text or raw little-endian numbers. Every binary read
// checks that its bytes exist, and every untrusted count is only believed
// as far as the bytes left could hold it, so a cut or damaged file is an
// InputError, never a crash or a huge allocation.
#include "core/base/errors.h"
#include "core/io/gmsh_msh.h"
#include "core/io/text_scan.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <string_view>
#include <utility>

namespace vdt::gmsh {

static_assert(std::endian::native == std::endian::little, "binary .msh reading assumes a little-endian host");

int nodesPerElement(int type) {
  switch (type) {
  case 1:
    return 2;
  case 2:
    return 3;
  case 4:
    return 4;
  case 15:
    return 1;
  default:
    return 0;
  }
}

std::string MshFile::locate(const std::string& path, long long where) const {
  return binary ? path + ": element " + std::to_string(where) : path + ":" + std::to_string(where);
}

namespace {

// The element types Gmsh numbers, for refusing the ones vdt does not read
// in words a user recognises.
std::string describeType(long long type) {
  static constexpr const char* kNames[] = {
      nullptr,
      "line",
      "triangle",
      "quadrangle",
      "tetrahedron",
      "hexahedron",
      "prism",
      "pyramid",
      "second-order line",
      "second-order triangle (6 nodes)",
      "second-order quadrangle (9 nodes)",
      "second-order tetrahedron (10 nodes)",
      "second-order hexahedron (27 nodes)",
      "second-order prism (18 nodes)",
      "second-order pyramid (14 nodes)",
      "point",
      "second-order quadrangle (8 nodes)",
      "second-order hexahedron (20 nodes)",
      "second-order prism (15 nodes)",
      "second-order pyramid (13 nodes)",
  };
  std::string name = type > 0 && type < static_cast<long long>(std::size(kNames))
                         ? kNames[type]
                         : (type >= 20 ? "a higher-order element" : "an unknown type");
  return "element type " + std::to_string(type) + " (" + name + ")";
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// A node tag, kept as the file gives it until all nodes are known.
using Tag = std::uint64_t;

class MshReader {
public:
  MshReader(const std::string& path, std::string_view data) : path_(path), data_(data) {}

  MshFile read() {
    readHeader();
    bool haveNodes = false, haveElements = false;
    while (true) {
      const std::string_view token = nextToken();
      if (token.empty())
        break;
      section_ = std::string(token);
      where_.clear();
      if (token[0] != '$') {
        // Gmsh ignores lines between sections; so do we.
        restOfLine();
        continue;
      }
      if (token == "$PhysicalNames") {
        readNames();
      } else if (token == "$Entities" && v41_) {
        readEntities();
      } else if (token == "$Nodes") {
        if (haveNodes)
          fail("a second $Nodes section");
        v41_ ? readNodes41() : readNodes22();
        haveNodes = true;
      } else if (token == "$Elements") {
        if (haveElements)
          fail("a second $Elements section");
        v41_ ? readElements41() : readElements22();
        haveElements = true;
      } else if (token.substr(0, 4) == "$End") {
        fail("unexpected " + text::quote(token) + " outside its section");
      } else {
        skipSection(token.substr(1));
      }
      expectEnd();
    }
    section_.clear();
    where_.clear();
    tokenLine_ = 0; // file-wide problems name no line
    if (!haveNodes)
      fail("no $Nodes section");
    if (!haveElements)
      fail("no $Elements section");
    resolve();
    return std::move(file_);
  }

private:
  // ---- messages

  [[noreturn]] void fail(const std::string& message) const {
    if (!binary_)
      text::fail(path_, tokenLine_, message);
    std::string at = path_ + ": ";
    if (!section_.empty())
      at += section_ + (where_.empty() ? "" : ", " + where_) + ": ";
    throw InputError(at + message);
  }

  [[noreturn]] void failAt(long long where, const std::string& message) const {
    throw InputError(file_.locate(path_, where) + ": " + message);
  }

  // ---- text

  // The next blank-separated token, empty at the end of the data.
  std::string_view nextToken() {
    while (pos_ < data_.size() && isSpace(data_[pos_])) {
      if (data_[pos_] == '\n')
        ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !isSpace(data_[pos_]))
      ++pos_;
    tokenLine_ = line_;
    return data_.substr(start, pos_ - start);
  }

  // A token that must be there: the end of the data or the next section's
  // keyword in its place means the section holds less than its counts say.
  std::string_view token(const char* what) {
    const std::string_view t = nextToken();
    if (t.empty())
      fail(std::string("the file ends early: expected ") + what + " in " + section_);
    if (t[0] == '$')
      fail(std::string("expected ") + what + ", found " + text::quote(t) +
           ": the section holds less than its " + "counts announce");
    return t;
  }

  // The rest of the current line (without its end), consuming the newline.
  std::string_view restOfLine() {
    const std::size_t start = pos_;
    while (pos_ < data_.size() && data_[pos_] != '\n')
      ++pos_;
    std::string_view rest = data_.substr(start, pos_ - start);
    if (pos_ < data_.size()) {
      ++pos_;
      ++line_;
    }
    return rest;
  }

  // Binary data starts right after the newline that ends a text line.
  void endOfLine() {
    while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\r'))
      ++pos_;
    if (pos_ >= data_.size())
      fail("the file ends early, before the binary data of " + section_);
    if (data_[pos_] != '\n')
      fail("expected the end of the line before the binary data, found " +
           text::quote(data_.substr(pos_, 1)));
    ++pos_;
    ++line_;
  }

  long long textInteger(const char* what) {
    const std::string_view t = token(what);
    const std::optional<long> v = text::scanInteger(t);
    if (!v)
      fail(std::string("expected ") + what + ", found " + text::quote(t));
    return *v;
  }

  // ---- numbers, text or binary as the file is

  template <class T> T raw(const char* what) {
    if (data_.size() - pos_ < sizeof(T))
      fail(std::string("the file ends early, inside the binary data (expected ") + what + ")");
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

  // A signed 32-bit value (an int in binary).
  long long integer(const char* what) {
    if (binary_)
      return raw<std::int32_t>(what);
    const long long v = textInteger(what);
    if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
      fail(std::string(what) + " " + std::to_string(v) + " is out of range");
    return v;
  }

  // A count or a tag of 4.1 (a size_t in binary); never negative.
  std::uint64_t size(const char* what) {
    if (binary_)
      return raw<std::uint64_t>(what);
    const long long v = textInteger(what);
    if (v < 0)
      fail(std::string(what) + " is negative: " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
  }

  double real(const char* what) {
    if (binary_)
      return raw<double>(what);
    return text::parseDouble(token(what), path_, tokenLine_);
  }

  // At most as many records as the bytes left could hold, for reserve().
  std::size_t plausible(std::uint64_t n, std::size_t bytesPerRecord) const {
    return static_cast<std::size_t>(std::min<std::uint64_t>(n, (data_.size() - pos_) / bytesPerRecord + 1));
  }

  // ---- sections

  void readHeader() {
    section_ = "$MeshFormat";
    const std::string_view first = nextToken();
    if (first != "$MeshFormat")
      fail(first.empty() ? "the file is empty" : "not a Gmsh .msh file: it must begin with $MeshFormat");
    const std::string version(token("the format version"));
    if (version == "4.1")
      v41_ = true;
    else if (version == "2.2" || version == "2.1" || version == "2" || version == "2.0")
      v41_ = false;
    else if (version == "4" || version == "4.0")
      fail("MSH 4.0 is not read; save the mesh as 4.1 or 2.2 (Gmsh: Mesh.MshFileVersion)");
    else
      fail("MSH version " + text::quote(version) + " is not read (accepted: 4.1 and 2.2)");
    const long long fileType = textInteger("the file type (0 ASCII, 1 binary)");
    if (fileType != 0 && fileType != 1)
      fail("the file type must be 0 (ASCII) or 1 (binary), found " + std::to_string(fileType));
    const long long dataSize = textInteger("the data size");
    if (dataSize != 8)
      fail("the data size must be 8 (double coordinates), found " + std::to_string(dataSize));
    if (fileType == 1) {
      endOfLine();
      binary_ = true;
      file_.binary = true;
      const std::int32_t one = raw<std::int32_t>("the check integer 1");
      if (one != 1)
        fail(one == 0x01000000 ? "a big-endian binary file; only little-endian binary files (as Gmsh writes "
                                 "them on every common machine) are read"
                               : "the binary check integer is " + std::to_string(one) + ", not 1");
    }
    expectEnd();
  }

  void expectEnd() {
    const std::string end = "$End" + section_.substr(1);
    const std::string_view t = nextToken();
    if (t != end) {
      where_.clear();
      fail(t.empty() ? "the file ends early: no " + end
                     : "expected " + end + ", found " + text::quote(t) +
                           ": the section holds more than its counts announce");
    }
  }

  void skipSection(std::string_view name) {
    const std::string end = "\n$End" + std::string(name);
    const std::size_t at = data_.find(end, pos_);
    if (at == std::string_view::npos)
      fail("the section has no $End" + std::string(name));
    line_ += std::count(data_.begin() + static_cast<std::ptrdiff_t>(pos_),
                        data_.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    pos_ = at; // expectEnd() reads the end keyword
  }

  void readNames() {
    const long long n = textInteger("the number of names");
    if (n < 0)
      fail("a negative number of names");
    for (long long i = 0; i < n; ++i) {
      const long long dim = textInteger("a physical dimension");
      const long long tag = textInteger("a physical tag");
      if (dim < 0 || dim > 3)
        fail("the physical dimension must be 0..3, found " + std::to_string(dim));
      if (tag < std::numeric_limits<std::int32_t>::min() || tag > std::numeric_limits<std::int32_t>::max())
        fail("the physical tag " + std::to_string(tag) + " is out of range");
      std::string_view rest = restOfLine();
      while (!rest.empty() && isSpace(rest.front()))
        rest.remove_prefix(1);
      while (!rest.empty() && isSpace(rest.back()))
        rest.remove_suffix(1);
      if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"')
        fail("expected a quoted physical name, found " + text::quote(rest));
      file_.names.push_back({static_cast<int>(dim), static_cast<std::int32_t>(tag),
                             std::string(rest.substr(1, rest.size() - 2))});
    }
  }

  void readEntities() {
    if (binary_)
      endOfLine();
    std::uint64_t counts[4];
    for (auto& c : counts)
      c = size("an entity count");
    for (int dim = 0; dim < 4; ++dim)
      for (std::uint64_t i = 0; i < counts[dim]; ++i) {
        const long long tag = integer("an entity tag");
        where_ = "entity " + std::to_string(tag);
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k)
          real("a coordinate of the bounding box");
        const std::uint64_t nPhysical = size("the number of physical tags");
        std::int32_t physical = 0;
        for (std::uint64_t k = 0; k < nPhysical; ++k) {
          const auto p = static_cast<std::int32_t>(integer("a physical tag"));
          if (k == 0)
            physical = p;
        }
        entityPhysical_[{dim, tag}] = physical;
        if (dim > 0) {
          const std::uint64_t nBounding = size("the number of bounding entities");
          for (std::uint64_t k = 0; k < nBounding; ++k)
            integer("a bounding entity tag");
        }
      }
    where_.clear();
  }

  void addNode(std::uint64_t tag, const glm::dvec3& p, long long where) {
    if (tag == 0)
      fail("node tag 0; node tags start at 1");
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      fail("node " + std::to_string(tag) + " has a coordinate that is not a finite number");
    if (file_.nodes.size() >= std::numeric_limits<std::uint32_t>::max())
      fail("more nodes than vdt can number");
    nodeTags_.push_back({tag, static_cast<std::uint32_t>(file_.nodes.size())});
    file_.nodes.push_back(p);
    file_.nodeWhere.push_back(where);
  }

  void readNodes22() {
    const long long n = textInteger("the number of nodes");
    if (n < 0)
      fail("a negative number of nodes");
    if (binary_)
      endOfLine();
    file_.nodes.reserve(plausible(static_cast<std::uint64_t>(n), binary_ ? 28 : 8));
    for (long long i = 0; i < n; ++i) {
      const long long tag = integer("a node tag");
      where_ = "node " + std::to_string(tag);
      const long line = tokenLine_;
      glm::dvec3 p;
      for (int k = 0; k < 3; ++k)
        p[k] = real("a coordinate");
      if (tag < 0)
        fail("a negative node tag");
      addNode(static_cast<std::uint64_t>(tag), p, binary_ ? tag : line);
    }
    where_.clear();
  }

  void readNodes41() {
    if (binary_)
      endOfLine();
    const std::uint64_t blocks = size("the number of node blocks");
    const std::uint64_t n = size("the number of nodes");
    size("the smallest node tag");
    size("the largest node tag");
    const long headerLine = tokenLine_;
    file_.nodes.reserve(plausible(n, binary_ ? 32 : 8));
    std::uint64_t total = 0;
    std::vector<std::uint64_t> tags;
    std::vector<long> lines;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const long long dim = integer("an entity dimension");
      const long long entity = integer("an entity tag");
      const long long parametric = integer("the parametric flag");
      const std::uint64_t count = size("the number of nodes in the block");
      where_ = "node block of entity (" + std::to_string(dim) + ", " + std::to_string(entity) + ")";
      if (dim < 0 || dim > 3)
        fail("the entity dimension must be 0..3, found " + std::to_string(dim));
      if (parametric != 0 && parametric != 1)
        fail("the parametric flag must be 0 or 1, found " + std::to_string(parametric));
      if (count > n - total)
        fail("the blocks hold more nodes than the " + std::to_string(n) + " the section announces");
      total += count;
      tags.clear();
      tags.reserve(plausible(count, binary_ ? 8 : 2));
      for (std::uint64_t i = 0; i < count; ++i)
        tags.push_back(size("a node tag"));
      const long long extra = parametric ? dim : 0; // u, v, w: read and dropped
      for (std::uint64_t i = 0; i < count; ++i) {
        where_ = "node " + std::to_string(tags[i]);
        glm::dvec3 p;
        const long line = (p[0] = real("a coordinate"), tokenLine_);
        p[1] = real("a coordinate");
        p[2] = real("a coordinate");
        for (long long k = 0; k < extra; ++k)
          real("a parametric coordinate");
        addNode(tags[i], p, binary_ ? static_cast<long long>(tags[i]) : line);
      }
    }
    where_.clear();
    tokenLine_ = headerLine;
    if (total != n)
      fail("the blocks hold " + std::to_string(total) + " nodes but the section announces " +
           std::to_string(n));
  }

  // One element; `tag`, `type`, `physical` and `entity` are known, its
  // nodes are read here.
  void readElement(long long tag, long long type, std::int32_t physical, std::int32_t entity, long line) {
    const int n = nodesPerElement(static_cast<int>(type));
    if (n == 0)
      fail(describeType(type) + ": only linear triangles (type 2) and tetrahedra (type 4) are read, "
                                "and points and lines skipped");
    std::array<Tag, 4> nodes{};
    for (int k = 0; k < n; ++k) {
      const std::uint64_t v = v41_ ? size("a node tag") : static_cast<std::uint64_t>(integer("a node tag"));
      nodes[static_cast<std::size_t>(k)] = v;
    }
    const long long where = binary_ ? tag : line;
    if (type == 2) {
      rawTriangles_.push_back({nodes[0], nodes[1], nodes[2]});
      add(file_.triangles, physical, entity, where);
    } else if (type == 4) {
      rawTets_.push_back(nodes);
      add(file_.tets, physical, entity, where);
    }
  }

  template <std::size_t N>
  static void add(Simplices<N>& s, std::int32_t physical, std::int32_t entity, long long where) {
    s.physical.push_back(physical);
    s.entity.push_back(entity);
    s.where.push_back(where);
  }

  void readElements22() {
    const long long n = textInteger("the number of elements");
    if (n < 0)
      fail("a negative number of elements");
    if (!binary_) {
      for (long long i = 0; i < n; ++i) {
        const long long tag = integer("an element tag");
        const long line = tokenLine_;
        const long long type = integer("an element type");
        const long long nTags = integer("the number of tags");
        if (nTags < 0)
          fail("a negative number of tags");
        std::int32_t physical = 0, entity = 0;
        for (long long k = 0; k < nTags; ++k) {
          const auto v = static_cast<std::int32_t>(integer("a tag"));
          if (k == 0)
            physical = v;
          else if (k == 1)
            entity = v;
        }
        readElement(tag, type, physical, entity, line);
      }
      return;
    }
    endOfLine();
    // Blocks: a header (type, count, number of tags), then count elements
    // of tag, tags, nodes.
    for (long long left = n; left > 0;) {
      const long long type = integer("an element type");
      const long long count = integer("the number of elements in a block");
      const long long nTags = integer("the number of tags");
      where_ = "a block of " + describeType(type);
      if (count < 1 || count > left)
        fail("a block of " + std::to_string(count) + " elements, but " + std::to_string(left) + " of the " +
             std::to_string(n) + " the section announces remain");
      if (nTags < 0)
        fail("a negative number of tags");
      left -= count;
      for (long long i = 0; i < count; ++i) {
        const long long tag = integer("an element tag");
        where_ = "element " + std::to_string(tag);
        std::int32_t physical = 0, entity = 0;
        for (long long k = 0; k < nTags; ++k) {
          const auto v = static_cast<std::int32_t>(integer("a tag"));
          if (k == 0)
            physical = v;
          else if (k == 1)
            entity = v;
        }
        readElement(tag, type, physical, entity, 0);
      }
    }
    where_.clear();
  }

  void readElements41() {
    if (binary_)
      endOfLine();
    const std::uint64_t blocks = size("the number of element blocks");
    const std::uint64_t n = size("the number of elements");
    size("the smallest element tag");
    size("the largest element tag");
    const long headerLine = tokenLine_;
    std::uint64_t total = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const long long dim = integer("an entity dimension");
      const long long entity = integer("an entity tag");
      const long long type = integer("an element type");
      const std::uint64_t count = size("the number of elements in the block");
      where_ = "element block of entity (" + std::to_string(dim) + ", " + std::to_string(entity) + ")";
      if (count > n - total)
        fail("the blocks hold more elements than the " + std::to_string(n) + " the section announces");
      total += count;
      const auto found = entityPhysical_.find({static_cast<int>(dim), entity});
      const std::int32_t physical = found == entityPhysical_.end() ? 0 : found->second;
      for (std::uint64_t i = 0; i < count; ++i) {
        const std::uint64_t tag = size("an element tag");
        where_ = "element " + std::to_string(tag);
        readElement(static_cast<long long>(tag), type, physical, static_cast<std::int32_t>(entity),
                    tokenLine_);
      }
    }
    where_.clear();
    tokenLine_ = headerLine;
    if (total != n)
      fail("the blocks hold " + std::to_string(total) + " elements but the section announces " +
           std::to_string(n));
  }

  // ---- node tags to indices, after the whole file

  template <std::size_t N>
  void resolveKind(const std::vector<std::array<Tag, N>>& raw, Simplices<N>& out, std::size_t width) {
    out.nodes.reserve(raw.size());
    for (std::size_t e = 0; e < raw.size(); ++e) {
      std::array<std::uint32_t, N> ids{};
      for (std::size_t k = 0; k < width; ++k) {
        const std::optional<std::uint32_t> id = indexOf(raw[e][k]);
        if (!id)
          failAt(out.where[e],
                 "the element uses node " + std::to_string(raw[e][k]) + ", which $Nodes does not define");
        ids[k] = *id;
      }
      for (std::size_t a = 0; a < width; ++a)
        for (std::size_t b = a + 1; b < width; ++b)
          if (ids[a] == ids[b])
            failAt(out.where[e], "the element uses node " + std::to_string(raw[e][a]) + " twice");
      out.nodes.push_back(ids);
    }
  }

  std::optional<std::uint32_t> indexOf(Tag tag) const {
    if (!dense_.empty())
      return tag < dense_.size() && dense_[tag] != kNone ? std::optional(dense_[tag]) : std::nullopt;
    const auto it =
        std::lower_bound(nodeTags_.begin(), nodeTags_.end(), std::pair<Tag, std::uint32_t>{tag, 0});
    return it != nodeTags_.end() && it->first == tag ? std::optional(it->second) : std::nullopt;
  }

  void resolve() {
    std::sort(nodeTags_.begin(), nodeTags_.end());
    for (std::size_t i = 1; i < nodeTags_.size(); ++i)
      if (nodeTags_[i].first == nodeTags_[i - 1].first)
        throw InputError(path_ + ": node tag " + std::to_string(nodeTags_[i].first) +
                         " is defined twice in $Nodes");
    // Gmsh numbers nodes 1..n: a table then beats a search.
    if (!nodeTags_.empty() && nodeTags_.back().first <= 2 * nodeTags_.size() + 1024) {
      dense_.assign(nodeTags_.back().first + 1, kNone);
      for (const auto& [tag, id] : nodeTags_)
        dense_[tag] = id;
    }
    resolveKind(rawTriangles_, file_.triangles, 3);
    resolveKind(rawTets_, file_.tets, 4);
  }

  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  const std::string& path_;
  std::string_view data_;
  std::size_t pos_ = 0;
  long line_ = 1;      // the line pos_ is on
  long tokenLine_ = 0; // the line of the last token
  bool binary_ = false;
  bool v41_ = false;
  std::string section_; // for messages: "$Nodes"
  std::string where_;   // for binary messages: "element 17"
  MshFile file_;
  std::map<std::pair<int, long long>, std::int32_t> entityPhysical_;
  std::vector<std::pair<Tag, std::uint32_t>> nodeTags_;
  std::vector<std::uint32_t> dense_;
  std::vector<std::array<Tag, 3>> rawTriangles_;
  std::vector<std::array<Tag, 4>> rawTets_;
};

} // namespace

MshFile readMsh(const std::string& path) {
  const std::string data = text::readWholeFile(path);
  return MshReader(path, data).read();
}

} // namespace vdt::gmsh
