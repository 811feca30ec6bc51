#include "optim/energy/boundary_facets3.h"

#include <algorithm>
#include <utility>

namespace vdt {

std::vector<std::uint32_t> neighbours3(const TetSoup& soup, std::uint32_t v) {
  std::vector<std::uint32_t> n;
  for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i)
    for (std::uint32_t w : soup.tets[soup.incCorner[i] / 4])
      if (w != v)
        n.push_back(w);
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

namespace {

// Calls f(key, opposite) for each face through a of each tet at a: the key
// packs the face's other two vertices, `opposite` is the tet's fourth.
// Every face through a lies in a's star: there once, it is on the
// boundary; inside the mesh, twice.
template <class F> void forEachFaceThrough(const TetSoup& soup, std::uint32_t a, F&& f) {
  for (std::uint32_t i = soup.incStart[a]; i < soup.incStart[a + 1]; ++i) {
    const auto& t = soup.tets[soup.incCorner[i] / 4];
    const std::uint32_t k = soup.incCorner[i] % 4;
    const std::uint32_t o[3] = {t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]};
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t b = o[(j + 1) % 3], c = o[(j + 2) % 3];
      f(b < c ? (std::uint64_t{b} << 32) | c : (std::uint64_t{c} << 32) | b, o[j]);
    }
  }
}

std::uint64_t mix(std::uint64_t x) { // splitmix64's finaliser
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

} // namespace

bool hasBoundaryFace3(const TetSoup& soup, std::uint32_t a) {
  // The faces' hashes XORed cancel in pairs inside the mesh. A boundary
  // whose hashes cancel too (odds 2^-64) would go unclipped, which only
  // costs the target its clipping.
  std::uint64_t h = 0;
  forEachFaceThrough(soup, a, [&](std::uint64_t key, std::uint32_t) { h ^= mix(key); });
  return h != 0;
}

std::vector<BoundaryFacet> nearbyBoundary3(const TetSoup& soup, std::uint32_t v,
                                           std::span<const char> onBoundary) {
  std::vector<BoundaryFacet> facets;
  if (!onBoundary.empty()) { // most vertices: no neighbour on the boundary
    bool any = false;
    for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1] && !any; ++i)
      for (std::uint32_t w : soup.tets[soup.incCorner[i] / 4])
        any = any || (w != v && onBoundary[w]);
    if (!any)
      return facets;
  }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> faces;
  for (std::uint32_t a : neighbours3(soup, v)) {
    if (onBoundary.empty() ? !hasBoundaryFace3(soup, a) : !onBoundary[a])
      continue;
    faces.clear();
    forEachFaceThrough(soup, a, [&](std::uint64_t key, std::uint32_t o) { faces.emplace_back(key, o); });
    std::sort(faces.begin(), faces.end());
    for (std::size_t i = 0; i < faces.size();) {
      std::size_t j = i + 1;
      while (j < faces.size() && faces[j].first == faces[i].first)
        ++j;
      if (j == i + 1) {
        BoundaryFacet f{{a, std::uint32_t(faces[i].first >> 32), std::uint32_t(faces[i].first)},
                        faces[i].second};
        std::sort(f.face.begin(), f.face.end());
        facets.push_back(f);
      }
      i = j;
    }
  }
  std::sort(facets.begin(), facets.end(), [](const auto& x, const auto& y) { return x.face < y.face; });
  facets.erase(std::unique(facets.begin(), facets.end(),
                           [](const auto& x, const auto& y) { return x.face == y.face; }),
               facets.end());
  return facets;
}

} // namespace vdt
