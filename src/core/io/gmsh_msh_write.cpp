// Writing Gmsh .msh 4.1 and 2.2, ASCII and binary. One pass decides the
// entities and blocks, the same for every flavour; an Encoder writes each
// number as text or as native little-endian bytes.
#include "core/base/errors.h"
#include "core/io/gmsh_msh.h"
#include "core/io/text_write.h"

#include <glm/common.hpp>

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <map>

namespace vdt::gmsh {
namespace {

int dimensionOf(int type) {
  return type == 1 ? 1 : type == 2 ? 2 : 3;
}

// Numbers as the file's encoding wants them. In text, numbers on a line are
// separated by one space; line() ends the line (a no-op in binary).
class Encoder {
public:
  Encoder(std::string& out, bool binary) : out_(out), binary_(binary) {}

  void int32(long long v) {
    if (binary_)
      bytes(static_cast<std::int32_t>(v));
    else
      text(v);
  }
  void size(std::uint64_t v) {
    if (binary_)
      bytes(v);
    else
      text(static_cast<long long>(v));
  }
  void real(double v) {
    if (binary_) {
      bytes(v);
      return;
    }
    separate();
    text::appendNumber(out_, v);
  }
  void line() {
    if (!binary_)
      out_ += '\n';
    fresh_ = true;
  }

private:
  template <class T> void bytes(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.append(b, sizeof(T));
  }
  void text(long long v) {
    separate();
    text::appendInteger(out_, v);
  }
  void separate() {
    if (!fresh_)
      out_ += ' ';
    fresh_ = false;
  }

  std::string& out_;
  bool binary_;
  bool fresh_ = true;
};

struct Entity {
  int dim = 3;
  int tag = 1;               // elementary tag, 1.. per dimension
  std::int32_t physical = 0; // 0: no physical group
  glm::dvec3 lo{0.0}, hi{0.0};
  bool empty = true;

  void include(const glm::dvec3& p) {
    lo = empty ? p : glm::min(lo, p);
    hi = empty ? p : glm::max(hi, p);
    empty = false;
  }
};

// A run of consecutive elements of one kind and one physical tag.
struct Block {
  std::size_t kind, first, count;
  std::size_t entity; // index into the entity list
};

struct Layout {
  std::vector<Entity> entities; // by dimension, then tag
  std::vector<Block> blocks;
  std::size_t elements = 0;
  int topDim = 0;
  std::size_t nodeEntity = 0; // the entity the one node block is attached to
};

Layout layout(const MshOut& mesh) {
  Layout l;
  std::map<std::pair<int, std::int32_t>, std::size_t> index;
  for (const MshElementsOut& kind : mesh.elements)
    l.topDim = std::max(l.topDim, dimensionOf(kind.type));
  // Entity tags follow the physical tags' order within a dimension.
  std::map<std::pair<int, std::int32_t>, bool> wanted;
  for (const MshElementsOut& kind : mesh.elements)
    for (std::int32_t p : kind.physical)
      wanted[{dimensionOf(kind.type), p}] = true;
  if (wanted.empty() || wanted.rbegin()->first.first != l.topDim)
    wanted[{l.topDim, 0}] = true; // the nodes need an entity of the top dimension
  int lastDim = -1, tag = 0;
  for (const auto& entry : wanted) {
    const auto [dim, physical] = entry.first;
    tag = dim == lastDim ? tag + 1 : 1;
    lastDim = dim;
    index[{dim, physical}] = l.entities.size();
    l.entities.push_back({dim, tag, physical});
  }
  for (std::size_t k = 0; k < mesh.elements.size(); ++k) {
    const MshElementsOut& kind = mesh.elements[k];
    const int dim = dimensionOf(kind.type);
    const std::size_t per = static_cast<std::size_t>(nodesPerElement(kind.type));
    for (std::size_t e = 0; e < kind.physical.size();) {
      std::size_t end = e;
      while (end < kind.physical.size() && kind.physical[end] == kind.physical[e])
        ++end;
      const std::size_t entity = index.at({dim, kind.physical[e]});
      l.blocks.push_back({k, e, end - e, entity});
      for (std::size_t i = e * per; i < end * per; ++i)
        l.entities[entity].include(mesh.nodes[kind.nodes[i]]);
      e = end;
    }
    l.elements += kind.physical.size();
  }
  // The nodes go to the first entity of the top dimension; its box holds them.
  for (std::size_t i = 0; i < l.entities.size(); ++i)
    if (l.entities[i].dim == l.topDim) {
      l.nodeEntity = i;
      break;
    }
  for (const glm::dvec3& p : mesh.nodes)
    l.entities[l.nodeEntity].include(p);
  return l;
}

void appendNames(std::string& out, const std::vector<PhysicalName>& names) {
  if (names.empty())
    return;
  out += "$PhysicalNames\n";
  text::appendInteger(out, static_cast<long long>(names.size()));
  out += '\n';
  for (const PhysicalName& n : names) {
    text::appendInteger(out, n.dim);
    out += ' ';
    text::appendInteger(out, n.tag);
    out += " \"" + n.name + "\"\n";
  }
  out += "$EndPhysicalNames\n";
}

void appendFormat(std::string& out, const char* version, bool binary) {
  out += "$MeshFormat\n";
  out += version;
  out += binary ? " 1 8\n" : " 0 8\n";
  if (binary) {
    const std::int32_t one = 1;
    char b[4];
    std::memcpy(b, &one, 4);
    out.append(b, 4);
    out += '\n';
  }
  out += "$EndMeshFormat\n";
}

// A section's binary data ends with a newline before its $End line.
void endSection(std::string& out, bool binary, const char* end) {
  if (binary)
    out += '\n';
  out += end;
}

std::string format41(const MshOut& mesh, const Layout& l, bool binary) {
  std::string out;
  const std::size_t nv = mesh.nodes.size();
  out.reserve(nv * (binary ? 32 : 64) + l.elements * (binary ? 40 : 32) + 1024);
  appendFormat(out, "4.1", binary);
  appendNames(out, mesh.names);
  Encoder e(out, binary);

  out += "$Entities\n";
  std::uint64_t counts[4] = {0, 0, 0, 0};
  for (const Entity& en : l.entities)
    ++counts[en.dim];
  for (std::uint64_t c : counts)
    e.size(c);
  e.line();
  for (const Entity& en : l.entities) {
    e.int32(en.tag);
    for (int k = 0; k < 3; ++k)
      e.real(en.lo[k]);
    for (int k = 0; k < 3; ++k)
      e.real(en.hi[k]);
    e.size(en.physical != 0 ? 1 : 0);
    if (en.physical != 0)
      e.int32(en.physical);
    e.size(0); // no bounding entities: there is no geometry model
    e.line();
  }
  endSection(out, binary, "$EndEntities\n");

  out += "$Nodes\n";
  e.size(nv == 0 ? 0 : 1);
  e.size(nv);
  e.size(nv == 0 ? 0 : 1);
  e.size(nv);
  e.line();
  if (nv > 0) {
    const Entity& en = l.entities[l.nodeEntity];
    e.int32(en.dim);
    e.int32(en.tag);
    e.int32(0);
    e.size(nv);
    e.line();
    for (std::size_t i = 0; i < nv; ++i) {
      e.size(i + 1);
      e.line();
    }
    for (const glm::dvec3& p : mesh.nodes) {
      for (int k = 0; k < 3; ++k)
        e.real(p[k]);
      e.line();
    }
  }
  endSection(out, binary, "$EndNodes\n");

  out += "$Elements\n";
  e.size(l.blocks.size());
  e.size(l.elements);
  e.size(l.elements == 0 ? 0 : 1);
  e.size(l.elements);
  e.line();
  std::vector<std::uint64_t> firstTag(mesh.elements.size(), 1);
  for (std::size_t k = 1; k < mesh.elements.size(); ++k)
    firstTag[k] = firstTag[k - 1] + mesh.elements[k - 1].physical.size();
  for (const Block& b : l.blocks) {
    const MshElementsOut& kind = mesh.elements[b.kind];
    const Entity& en = l.entities[b.entity];
    const std::size_t per = static_cast<std::size_t>(nodesPerElement(kind.type));
    e.int32(en.dim);
    e.int32(en.tag);
    e.int32(kind.type);
    e.size(b.count);
    e.line();
    for (std::size_t i = b.first; i < b.first + b.count; ++i) {
      e.size(firstTag[b.kind] + i);
      for (std::size_t k = 0; k < per; ++k)
        e.size(std::uint64_t{kind.nodes[i * per + k]} + 1);
      e.line();
    }
  }
  endSection(out, binary, "$EndElements\n");
  return out;
}

std::string format22(const MshOut& mesh, const Layout& l, bool binary) {
  std::string out;
  const std::size_t nv = mesh.nodes.size();
  out.reserve(nv * (binary ? 28 : 64) + l.elements * (binary ? 32 : 32) + 1024);
  appendFormat(out, "2.2", binary);
  appendNames(out, mesh.names);
  Encoder e(out, binary);

  // 2.2 writes its counts as text even in binary files.
  out += "$Nodes\n";
  text::appendInteger(out, static_cast<long long>(nv));
  out += '\n';
  for (std::size_t i = 0; i < nv; ++i) {
    e.int32(static_cast<long long>(i) + 1);
    for (int k = 0; k < 3; ++k)
      e.real(mesh.nodes[i][k]);
    e.line();
  }
  endSection(out, binary, "$EndNodes\n");

  out += "$Elements\n";
  text::appendInteger(out, static_cast<long long>(l.elements));
  out += '\n';
  long long tag = 1;
  for (const Block& b : l.blocks) {
    const MshElementsOut& kind = mesh.elements[b.kind];
    const Entity& en = l.entities[b.entity];
    const std::size_t per = static_cast<std::size_t>(nodesPerElement(kind.type));
    if (binary) { // a block header: type, count, number of tags
      e.int32(kind.type);
      e.int32(static_cast<long long>(b.count));
      e.int32(2);
    }
    for (std::size_t i = b.first; i < b.first + b.count; ++i) {
      e.int32(tag++);
      if (!binary) {
        e.int32(kind.type);
        e.int32(2);
      }
      e.int32(en.physical);
      e.int32(en.tag);
      for (std::size_t k = 0; k < per; ++k)
        e.int32(static_cast<long long>(kind.nodes[i * per + k]) + 1);
      e.line();
    }
  }
  endSection(out, binary, "$EndElements\n");
  return out;
}

} // namespace

void checkMshOut(const std::string& path, const MshOut& mesh, MshOptions options) {
  const std::string prefix = "cannot write " + path + ": ";
  std::size_t elements = 0;
  for (const MshElementsOut& kind : mesh.elements) {
    elements += kind.physical.size();
    for (std::size_t e = 0; e < kind.physical.size(); ++e)
      if (kind.physical[e] < 0)
        throw InputError(prefix + "element " + std::to_string(e) + " of dimension " +
                         std::to_string(dimensionOf(kind.type)) + " has the tag " +
                         std::to_string(kind.physical[e]) + "; Gmsh's physical tags are positive (0: none)");
  }
  for (const PhysicalName& n : mesh.names) {
    if (n.dim < 0 || n.dim > 3)
      throw InputError(prefix + "the physical name '" + n.name + "' has dimension " + std::to_string(n.dim) +
                       " (0..3 expected)");
    if (std::any_of(n.name.begin(), n.name.end(),
                    [](char c) { return c == '"' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
      throw InputError(prefix + "the physical name of tag " + std::to_string(n.tag) +
                       " has a double quote or a control character, which .msh cannot hold");
  }
  constexpr auto kMax = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  if (options.version == MshOptions::Version::V22 && (elements > kMax || mesh.nodes.size() > kMax))
    throw InputError(prefix + "too many elements or nodes for MSH 2.2's 32-bit tags; write 4.1");
}

std::string formatMsh(const MshOut& mesh, MshOptions options) {
  const Layout l = layout(mesh);
  return options.version == MshOptions::Version::V41 ? format41(mesh, l, options.binary)
                                                     : format22(mesh, l, options.binary);
}

} // namespace vdt::gmsh
