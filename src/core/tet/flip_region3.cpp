#include "core/tet/flip_region3.h"

#include <algorithm>
#include <cassert>

namespace vdt {

std::size_t tetsReplacedByFlip(const TetComplex& mesh, const FaceFlip& flip, std::span<const TetId> created,
                               std::array<std::array<VertexId, 4>, 4>& replaced) {
  // The region's vertices: the union of the new tets'.
  std::array<VertexId, 6> region{};
  std::size_t n = 0;
  for (TetId c : created)
    for (VertexId v : mesh.tetVertices(c))
      if (std::find(region.begin(), region.begin() + n, v) == region.begin() + n) {
        assert(n < region.size());
        region[n++] = v;
      }
  auto inEvery = [&](VertexId v) {
    return std::all_of(created.begin(), created.end(), [&](TetId c) {
      const auto& tv = mesh.tetVertices(c);
      return std::find(tv.begin(), tv.end(), v) != tv.end();
    });
  };
  std::size_t count = 0;
  switch (flip.kind) {
  case FlipKind::F23:
  case FlipKind::F32: {
    // Five vertices in convex position have two triangulations, each tet
    // the five less one vertex. The new ones leave out the vertices that
    // some new tet lacks; the old ones leave out each vertex every new tet
    // has (a 2-3's new edge, a 3-2's new face).
    assert(n == 5);
    for (std::size_t x = 0; x < n; ++x) {
      if (!inEvery(region[x]))
        continue;
      std::size_t k = 0;
      for (std::size_t y = 0; y < n; ++y)
        if (y != x)
          replaced[count][k++] = region[y];
      ++count;
    }
    break;
  }
  case FlipKind::F44: {
    // The removed edge (a, b) was surrounded by the four other vertices in
    // the cycle d, r, e, s (d-e the new edge): its tets were a, b with one
    // of d, e and one of r, s.
    assert(n == 6);
    const VertexId a = flip.edge[0], b = flip.edge[1], d = flip.apexes[0], e = flip.apexes[1];
    std::array<VertexId, 2> rs{};
    std::size_t k = 0;
    for (std::size_t y = 0; y < n; ++y)
      if (region[y] != a && region[y] != b && region[y] != d && region[y] != e && k < 2)
        rs[k++] = region[y];
    assert(k == 2);
    for (VertexId de : {d, e})
      for (VertexId r : rs)
        replaced[count++] = {a, b, de, r};
    break;
  }
  case FlipKind::None:
    break;
  }
  return count;
}

FlipMark3 flipMarkEdge(const FaceFlip& flip) {
  FlipMark3 mark;
  if (flip.kind == FlipKind::F32) {
    mark.edge = flip.edge;
    mark.removed = true;
  } else {
    mark.edge = flip.apexes;
  }
  return mark;
}

} // namespace vdt
