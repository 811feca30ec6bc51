#include "core/io/tet_file_checks.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tet/tet_numbering.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace vdt {
namespace {

using Tet = std::array<std::uint32_t, 4>;

std::string tetAt(const TetLocator& where, std::size_t t) {
  return "tetrahedron " + std::to_string(t + 1) + " at " + where(t);
}

[[noreturn]] void fail(const TetLocator& where, std::size_t t, const std::string& what) {
  throw InputError(where(t) + ": tetrahedron " + std::to_string(t + 1) + " " + what);
}

// A face as its tet sees it (kFaceVertex: counter-clockwise from outside a
// positive tet), rotated so that its smallest vertex comes first: two tets on
// opposite sides of a face give the same first vertex and the other two
// swapped.
std::array<std::uint32_t, 3> cyclicFace(const Tet& tet, int f) {
  std::array<std::uint32_t, 3> v{tet[static_cast<std::size_t>(kFaceVertex[f][0])],
                                 tet[static_cast<std::size_t>(kFaceVertex[f][1])],
                                 tet[static_cast<std::size_t>(kFaceVertex[f][2])]};
  std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
  return v;
}

} // namespace

void checkTetComplex(const TetMesh& mesh, const TetLocator& where) {
  const auto& p = mesh.points;
  const std::size_t n = mesh.tets.size();
  for (std::size_t t = 0; t < n; ++t) {
    const Tet& v = mesh.tets[t];
    if (predicates::orient3d(p[v[0]], p[v[1]], p[v[2]], p[v[3]]) == 0)
      fail(where, t,
           "is flat: its four vertices are coplanar or collinear (exactly, by orient3d), so it has no "
           "volume, no "
           "circumsphere and no energy; vdt improves meshes whose tetrahedra all have positive volume");
  }

  // Repeats: the same vertex set, found by sorting; the later one is named.
  std::vector<std::size_t> order(n);
  for (std::size_t t = 0; t < n; ++t)
    order[t] = t;
  auto key = [&](std::size_t t) {
    Tet k = mesh.tets[t];
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<Tet> keys(n);
  for (std::size_t t = 0; t < n; ++t)
    keys[t] = key(t);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return keys[a] != keys[b] ? keys[a] < keys[b] : a < b; });
  std::size_t repeat = n, original = n;
  for (std::size_t k = 1; k < n; ++k)
    if (keys[order[k]] == keys[order[k - 1]] && order[k] < repeat) {
      repeat = order[k];
      original = order[k - 1];
    }
  if (repeat < n)
    fail(where, repeat, "repeats " + tetAt(where, original) + ": the same four vertices");

  // Faces: in at most two tets, seen from opposite sides.
  struct Use {
    std::array<std::uint32_t, 3> sorted, cyclic;
    std::size_t tet;
  };
  std::vector<Use> uses;
  uses.reserve(4 * n);
  for (std::size_t t = 0; t < n; ++t)
    for (int f = 0; f < 4; ++f) {
      Use u{{}, cyclicFace(mesh.tets[t], f), t};
      u.sorted = u.cyclic;
      std::sort(u.sorted.begin(), u.sorted.end());
      uses.push_back(u);
    }
  std::sort(uses.begin(), uses.end(), [](const Use& a, const Use& b) {
    return a.sorted != b.sorted ? a.sorted < b.sorted : a.tet < b.tet;
  });
  // The problem of the tet that comes first in the file is reported.
  std::size_t worst = n;
  std::string problem;
  for (std::size_t k = 0; k < uses.size();) {
    std::size_t e = k + 1;
    while (e < uses.size() && uses[e].sorted == uses[k].sorted)
      ++e;
    if (e - k > 2 && uses[k + 2].tet < worst) {
      worst = uses[k + 2].tet;
      problem = "is a third tetrahedron on the face of " + tetAt(where, uses[k].tet) + " and " +
                tetAt(where, uses[k + 1].tet) +
                ": the mesh is not a manifold there (a face has one "
                "tetrahedron on each side, or one on the boundary)";
    } else if (e - k == 2 && uses[k].cyclic == uses[k + 1].cyclic && uses[k + 1].tet < worst) {
      worst = uses[k + 1].tet;
      problem =
          "overlaps " + tetAt(where, uses[k].tet) + ": both lie on the same side of the face they share";
    }
    k = e;
  }
  if (worst < n)
    fail(where, worst, problem);
}

} // namespace vdt
