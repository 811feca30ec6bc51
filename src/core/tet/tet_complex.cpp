#include "core/tet/tet_complex.h"

#include "core/base/background_prefault.h"
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tet/validate3.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace vdt {

TetComplex::TetComplex(std::vector<glm::dvec3> points)
    : points_(std::move(points)), vertexTet_(points_.size(), kNoTet), vertexFlags_(points_.size(), 0) {}

VertexId TetComplex::addPoint(const glm::dvec3& p) {
  points_.push_back(p);
  vertexTet_.push_back(kNoTet);
  vertexFlags_.push_back(0);
  return static_cast<VertexId>(points_.size() - 1);
}

bool TetComplex::isGhost(TetId t) const {
  const auto& v = tetVertices_[t];
  return v[0] == kInfinite || v[1] == kInfinite || v[2] == kInfinite || v[3] == kInfinite;
}

std::size_t TetComplex::finiteTetCount() const {
  std::size_t n = 0;
  for (TetId t = 0; t < tetSlots(); ++t)
    n += isFinite(t) ? 1 : 0;
  return n;
}

int TetComplex::indexOf(TetId t, VertexId v) const {
  const auto& tv = tetVertices_[t];
  for (int i = 0; i < 4; ++i)
    if (tv[i] == v)
      return i;
  return -1;
}

int TetComplex::neighborIndex(TetId t, TetId n) const {
  const auto& tn = tetNeighbors_[t];
  for (int i = 0; i < 4; ++i)
    if (tn[i] == n)
      return i;
  return -1;
}

VertexId TetComplex::mirrorVertex(TetId t, int i) const {
  const TetId n = tetNeighbors_[t][i];
  return tetVertices_[n][mirrorIndex(t, i)];
}

TetId TetComplex::allocateTet(const std::array<VertexId, 4>& v, const std::array<TetId, 4>& n) {
  TetId t;
  if (!freeSlots_.empty()) {
    t = freeSlots_.back();
    freeSlots_.pop_back();
    tetVertices_[t] = v;
    tetNeighbors_[t] = n;
    if (!tetRegion_.empty())
      tetRegion_[t] = 0;
  } else {
    t = static_cast<TetId>(tetVertices_.size());
    tetVertices_.push_back(v);
    tetNeighbors_.push_back(n);
    if (!tetRegion_.empty())
      tetRegion_.push_back(0);
  }
  for (VertexId x : v)
    if (x != kInfinite)
      vertexTet_[x] = t;
  return t;
}

void TetComplex::freeTet(TetId t) {
  tetVertices_[t] = {kNoVertex, kNoVertex, kNoVertex, kNoVertex};
  tetNeighbors_[t] = {kNoTet, kNoTet, kNoTet, kNoTet};
  freeSlots_.push_back(t);
}

std::vector<TetId> TetComplex::liveTets() const {
  std::vector<TetId> out;
  out.reserve(liveTetCount());
  for (TetId t = 0; t < tetSlots(); ++t)
    if (isLive(t))
      out.push_back(t);
  return out;
}

void TetComplex::compact() {
  std::vector<TetId> newId(tetSlots(), kNoTet);
  TetId next = 0;
  for (TetId t = 0; t < tetSlots(); ++t)
    if (isLive(t))
      newId[t] = next++;
  for (TetId t = 0; t < tetSlots(); ++t) {
    if (!isLive(t))
      continue;
    const TetId d = newId[t];
    tetVertices_[d] = tetVertices_[t];
    if (!tetRegion_.empty())
      tetRegion_[d] = tetRegion_[t];
    for (int i = 0; i < 4; ++i)
      tetNeighbors_[d][i] = newId[tetNeighbors_[t][i]];
  }
  tetVertices_.resize(next);
  tetNeighbors_.resize(next);
  if (!tetRegion_.empty())
    tetRegion_.resize(next);
  freeSlots_.clear();
  for (TetId& t : vertexTet_)
    if (t != kNoTet)
      t = newId[t];
}

void TetComplex::incidentTets(VertexId v, std::vector<TetId>& out) const {
  out.clear();
  const TetId start = vertexTet_[v];
  if (start == kNoTet)
    return;
  out.push_back(start);
  // Breadth-first over the star: out doubles as the queue. A star holds a
  // few dozen tets, so a linear membership test beats a hash set.
  for (std::size_t k = 0; k < out.size(); ++k) {
    const TetId t = out[k];
    for (int i = 0; i < 4; ++i) {
      if (tetVertices_[t][i] == v)
        continue; // the face opposite v does not contain v
      const TetId n = tetNeighbors_[t][i];
      if (std::find(out.begin(), out.end(), n) == out.end())
        out.push_back(n);
    }
  }
}

void TetComplex::adjacentVertices(VertexId v, std::vector<VertexId>& out) const {
  std::vector<TetId> star;
  incidentTets(v, star);
  out.clear();
  for (TetId t : star)
    for (VertexId w : tetVertices_[t])
      if (w != v && std::find(out.begin(), out.end(), w) == out.end())
        out.push_back(w);
}

void TetComplex::markHullVertices(bool fixHull) {
  const std::uint8_t cleared = fixHull ? 0 : kFixed; // the bits that stay
  const std::uint8_t set = fixHull ? kOnHull | kFixed : kOnHull;
  for (std::uint8_t& f : vertexFlags_)
    f &= cleared;
  for (TetId t = 0; t < tetSlots(); ++t) {
    if (!isLive(t) || !isGhost(t))
      continue;
    for (VertexId w : tetVertices_[t])
      if (w != kInfinite)
        vertexFlags_[w] |= set;
  }
}

void TetComplex::refreshHullFlags(std::span<const VertexId> vertices) {
  std::vector<TetId> star;
  for (VertexId v : vertices) {
    incidentTets(v, star);
    const bool onHull = std::any_of(star.begin(), star.end(), [&](TetId t) { return isGhost(t); });
    vertexFlags_[v] =
        static_cast<std::uint8_t>(onHull ? (vertexFlags_[v] | kOnHull) : (vertexFlags_[v] & ~kOnHull));
  }
}

void TetComplex::renumberVertices(std::span<const VertexId> newId, std::vector<glm::dvec3> points) {
  if (newId.size() != vertexCount())
    throw std::logic_error("renumberVertices: " + std::to_string(newId.size()) + " new ids for " +
                           std::to_string(vertexCount()) + " vertices");
  const std::size_t n = points.size();
  std::vector<TetId> vertexTet(n, kNoTet);
  std::vector<std::uint8_t> flags(n, 0);
  std::vector<char> taken(n, 0);
  for (std::size_t v = 0; v < newId.size(); ++v) {
    const VertexId w = newId[v];
    if (w == kNoVertex && vertexTet_[v] == kNoTet)
      continue; // a vertex in no tet, dropped
    if (w >= n || taken[w] || !(points[w] == points_[v]))
      throw std::logic_error("renumberVertices: vertex " + std::to_string(v) + " cannot become vertex " +
                             std::to_string(w));
    taken[w] = 1;
    vertexTet[w] = vertexTet_[v];
    flags[w] = vertexFlags_[v];
  }
  for (auto& tv : tetVertices_)
    for (VertexId& w : tv)
      if (w != kInfinite && w != kNoVertex)
        w = newId[w];
  points_ = std::move(points);
  vertexTet_ = std::move(vertexTet);
  vertexFlags_ = std::move(flags);
}

void TetComplex::adoptTets(TetComplex&& rebuilt) {
  if (rebuilt.points_ != points_)
    throw std::logic_error("adoptTets: the rebuilt complex is over other points");
  rebuilt.points_ = std::move(points_); // equal; this complex's own bits
  for (std::size_t v = 0; v < vertexFlags_.size(); ++v)
    rebuilt.vertexFlags_[v] =
        static_cast<std::uint8_t>((rebuilt.vertexFlags_[v] & ~kFixed) | (vertexFlags_[v] & kFixed));
  *this = std::move(rebuilt);
}

void TetComplex::reserveTets(std::size_t slots) {
  tetVertices_.reserve(slots);
  tetNeighbors_.reserve(slots);
}

void TetComplex::prefaultReservedTets(BackgroundPrefault& prefault) const {
  // Past size() lies allocated, unconstructed room: only its address is
  // handed on, to the kernel.
  const auto spare = [&](const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    prefault.add(v.data() + v.size(), (v.capacity() - v.size()) * sizeof(T));
  };
  spare(tetVertices_);
  spare(tetNeighbors_);
}

std::vector<std::array<VertexId, 4>> TetComplex::finiteTets() const {
  std::vector<std::array<VertexId, 4>> out;
  out.reserve(tetSlots());
  for (TetId t = 0; t < tetSlots(); ++t)
    if (isFinite(t))
      out.push_back(tetVertices_[t]);
  return out;
}

TetNeighbours TetComplex::finiteNeighbours() const {
  if (tetSlots() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw std::length_error("finiteNeighbours: too many tets for 32-bit indices");
  // Slot -> index in finiteTets() (-1: ghost or free).
  std::vector<std::int32_t> index(tetSlots(), -1);
  std::int32_t next = 0;
  for (TetId t = 0; t < tetSlots(); ++t)
    if (isFinite(t))
      index[t] = next++;
  TetNeighbours out;
  out.reserve(static_cast<std::size_t>(next));
  for (TetId t = 0; t < tetSlots(); ++t) {
    if (index[t] < 0)
      continue;
    std::array<std::int32_t, 4> n{};
    for (std::size_t i = 0; i < 4; ++i) {
      const TetId m = tetNeighbors_[t][i];
      n[i] = m < tetSlots() ? index[m] : -1;
    }
    out.push_back(n);
  }
  return out;
}

TetMesh TetComplex::toTetMesh() const {
  TetMesh m;
  m.points = points_;
  m.tets = finiteTets();
  if (hasRegions())
    for (TetId t = 0; t < tetSlots(); ++t)
      if (isFinite(t))
        m.region.push_back(tetRegion_[t]);
  m.boundary.resize(points_.size());
  for (std::size_t v = 0; v < points_.size(); ++v)
    m.boundary[v] = isOnHull(static_cast<VertexId>(v)) ? 1 : 0;
  return m;
}

bool TetComplex::isValid(bool requireDelaunay) const {
  ValidateOptions options;
  options.requireDelaunay = requireDelaunay;
  return validate3(*this, options).ok;
}

double TetComplex::bytesPerTet() const {
  const std::size_t live = liveTetCount();
  if (live == 0)
    return 0.0;
  const double bytes = static_cast<double>(tetVertices_.capacity() * sizeof(tetVertices_[0]) +
                                           tetNeighbors_.capacity() * sizeof(tetNeighbors_[0]) +
                                           freeSlots_.capacity() * sizeof(TetId));
  return bytes / static_cast<double>(live);
}

std::vector<std::uint32_t> TetComplex::connectivityArrays() const {
  std::vector<std::uint32_t> a;
  a.reserve(5 + 2 * points_.size() + 8 * tetVertices_.size() + freeSlots_.size() + tetRegion_.size());
  a.push_back(static_cast<std::uint32_t>(points_.size()));
  a.push_back(static_cast<std::uint32_t>(tetVertices_.size()));
  a.push_back(static_cast<std::uint32_t>(freeSlots_.size()));
  a.push_back(static_cast<std::uint32_t>(tetRegion_.size()));
  a.push_back(domain_ ? 1u : 0u);
  a.insert(a.end(), vertexTet_.begin(), vertexTet_.end());
  a.insert(a.end(), vertexFlags_.begin(), vertexFlags_.end());
  for (const auto& t : tetVertices_)
    a.insert(a.end(), t.begin(), t.end());
  for (const auto& t : tetNeighbors_)
    a.insert(a.end(), t.begin(), t.end());
  a.insert(a.end(), freeSlots_.begin(), freeSlots_.end());
  for (std::int32_t r : tetRegion_)
    a.push_back(static_cast<std::uint32_t>(r));
  return a;
}

void TetComplex::setConnectivityArrays(const std::vector<std::uint32_t>& a) {
  if (a.size() < 5 || a[0] != points_.size() ||
      a.size() != 5 + 2 * std::size_t(a[0]) + 8 * std::size_t(a[1]) + a[2] + a[3])
    throw std::invalid_argument("setConnectivityArrays: the arrays are of another complex");
  const std::size_t nv = a[0], nt = a[1], nf = a[2], nr = a[3];
  domain_ = a[4] != 0;
  auto at = a.begin() + 5;
  vertexTet_.assign(at, at + std::ptrdiff_t(nv));
  at += std::ptrdiff_t(nv);
  vertexFlags_.resize(nv);
  for (std::size_t v = 0; v < nv; ++v)
    vertexFlags_[v] = static_cast<std::uint8_t>(*at++);
  tetVertices_.resize(nt);
  for (auto& t : tetVertices_)
    for (auto& x : t)
      x = *at++;
  tetNeighbors_.resize(nt);
  for (auto& t : tetNeighbors_)
    for (auto& x : t)
      x = *at++;
  freeSlots_.assign(at, at + std::ptrdiff_t(nf));
  at += std::ptrdiff_t(nf);
  tetRegion_.resize(nr);
  for (auto& r : tetRegion_)
    r = static_cast<std::int32_t>(*at++);
}

namespace {

struct FaceRecord {
  std::array<VertexId, 3> key; // sorted vertex ids
  TetId tet;
  int index;
};

std::array<VertexId, 3> sortedFace(const std::array<VertexId, 4>& v, int i) {
  std::array<VertexId, 3> k{v[kFaceVertex[i][0]], v[kFaceVertex[i][1]], v[kFaceVertex[i][2]]};
  std::sort(k.begin(), k.end());
  return k;
}

std::string faceName(const std::array<VertexId, 3>& k) {
  return std::to_string(k[0]) + ", " + std::to_string(k[1]) + ", " + std::to_string(k[2]);
}

} // namespace

TetComplex TetComplex::fromTets(std::vector<glm::dvec3> pts, std::span<const std::array<VertexId, 4>> tets,
                                std::span<const std::int32_t> regions) {
  if (!regions.empty() && regions.size() != tets.size())
    throw InputError("the regions are for " + std::to_string(regions.size()) + " tets but there are " +
                     std::to_string(tets.size()));
  TetComplex c(std::move(pts));
  if (!regions.empty())
    c.tetRegion_.reserve(tets.size() * 5 / 4 + 8);
  const std::size_t nv = c.vertexCount();
  c.reserveTets(tets.size() * 5 / 4 + 8);

  for (std::size_t k = 0; k < tets.size(); ++k) {
    std::array<VertexId, 4> v = tets[k];
    for (std::size_t i = 0; i < 4; ++i) {
      if (v[i] >= nv)
        throw InputError("tet " + std::to_string(k) + " refers to vertex " + std::to_string(v[i]) + " of " +
                         std::to_string(nv));
      for (std::size_t j = 0; j < i; ++j)
        if (v[i] == v[j])
          throw InputError("tet " + std::to_string(k) + " repeats vertex " + std::to_string(v[i]));
    }
    const auto& p = c.points_;
    const int o = predicates::orient3d(p[v[0]], p[v[1]], p[v[2]], p[v[3]]);
    if (o == 0)
      throw InputError("tet " + std::to_string(k) + " is flat (its four vertices are coplanar)");
    if (o < 0)
      std::swap(v[0], v[1]);
    const TetId t = c.allocateTet(v);
    if (!regions.empty()) {
      c.tetRegion_.resize(c.tetSlots(), 0);
      c.tetRegion_[t] = regions[k];
    }
  }
  const std::size_t finite = c.tetSlots();

  // Match faces: sort all 4m face records by their vertex set.
  std::vector<FaceRecord> faces;
  faces.reserve(finite * 4);
  for (TetId t = 0; t < finite; ++t)
    for (int i = 0; i < 4; ++i)
      faces.push_back({sortedFace(c.tetVertices_[t], i), t, i});
  std::sort(faces.begin(), faces.end(),
            [](const FaceRecord& a, const FaceRecord& b) { return a.key < b.key; });

  std::vector<FaceRecord> hull;
  for (std::size_t k = 0; k < faces.size();) {
    std::size_t e = k + 1;
    while (e < faces.size() && faces[e].key == faces[k].key)
      ++e;
    if (e - k > 2)
      throw InputError("face (" + faceName(faces[k].key) + ") is shared by more than two tets");
    if (e - k == 2) {
      c.link(faces[k].tet, faces[k].index, faces[k + 1].tet, faces[k + 1].index);
    } else {
      hull.push_back(faces[k]);
    }
    k = e;
  }

  // One ghost per hull face: (f1, f0, f2, ∞) is positive (see the header).
  struct EdgeRecord {
    std::array<VertexId, 2> key;
    TetId ghost;
    int index;
  };
  std::vector<EdgeRecord> edges;
  edges.reserve(hull.size() * 3);
  for (const FaceRecord& f : hull) {
    const auto& tv = c.tetVertices_[f.tet];
    const VertexId f0 = tv[kFaceVertex[f.index][0]], f1 = tv[kFaceVertex[f.index][1]],
                   f2 = tv[kFaceVertex[f.index][2]];
    const TetId g = c.allocateTet({f1, f0, f2, kInfinite});
    c.link(g, 3, f.tet, f.index);
    // Face j of the ghost (j < 3) holds ∞ and the edge of the two finite
    // vertices other than local j.
    for (int j = 0; j < 3; ++j) {
      std::array<VertexId, 2> key{c.tetVertices_[g][(j + 1) % 3], c.tetVertices_[g][(j + 2) % 3]};
      if (key[0] > key[1])
        std::swap(key[0], key[1]);
      edges.push_back({key, g, j});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const EdgeRecord& a, const EdgeRecord& b) { return a.key < b.key; });
  for (std::size_t k = 0; k < edges.size(); k += 2) {
    if (k + 1 >= edges.size() || edges[k + 1].key != edges[k].key ||
        (k + 2 < edges.size() && edges[k + 2].key == edges[k].key))
      throw InputError("the mesh boundary is not a closed manifold surface at edge (" +
                       std::to_string(edges[k].key[0]) + ", " + std::to_string(edges[k].key[1]) + ")");
    c.link(edges[k].ghost, edges[k].index, edges[k + 1].ghost, edges[k + 1].index);
  }
  c.markHullVertices();
  // The interfaces between regions are kept in place like the boundary.
  for (TetId t = 0; t < finite && c.hasRegions(); ++t)
    for (int i = 0; i < 4; ++i)
      if (c.isFinite(c.tetNeighbors_[t][i]) && c.isInterface(t, i))
        for (int j : kFaceVertex[i])
          c.setFixed(c.tetVertices_[t][static_cast<std::size_t>(j)], true);
  return c;
}

} // namespace vdt
