#include "optim/report/evaluate3.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tet/quality3.h"
#include "optim/energy/mesh_energy.h"
#include "optim/energy/parallel_blocks.h"
#include "optim/energy/tet_energy.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace vdt {

namespace {

using Tet = std::array<std::uint32_t, 4>;
constexpr std::size_t kGrain = 1024;

// Face i (opposite vertex i) ordered so that (face, vertex i) is an even
// permutation of the tet: orient3d(face, p_i) = orient3d(tet).
constexpr const auto& kFace = kFaceVertex;

int orient(std::span<const glm::dvec3> p, const Tet& t) {
  return predicates::orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
}

// e is not strictly inside the circumsphere of t, whose orientation is o.
bool notInSphere(std::span<const glm::dvec3> p, const Tet& t, int o, std::uint32_t e) {
  return o * predicates::insphere(p[t[0]], p[t[1]], p[t[2]], p[t[3]], p[e]) <= 0;
}

// Two tets sharing a face: the face is opposite local vertex i of tetA and
// local vertex j of tetB.
struct FacePair {
  std::uint32_t tetA, tetB;
  std::uint8_t i, j;
};

// Neither apex strictly inside the other tet's circumsphere. When the apexes
// lie on opposite sides of the face, the two insphere determinants are the
// same 5×5 lifted determinant up to the tets' orientations, so one suffices;
// a folded pair (same side) needs both.
bool locallyDelaunay(std::span<const glm::dvec3> p, std::span<const Tet> tets, const FacePair& f) {
  const Tet& A = tets[f.tetA];
  const Tet& B = tets[f.tetB];
  const std::uint32_t apexA = A[f.i], apexB = B[f.j];
  const int oA = orient(p, A);
  if (oA == 0 || !notInSphere(p, A, oA, apexB))
    return false;
  const int* fa = kFace[f.i];
  const int side = predicates::orient3d(p[A[fa[0]]], p[A[fa[1]]], p[A[fa[2]]], p[apexB]);
  if (side == -oA)
    return true;
  const int oB = orient(p, B);
  return oB != 0 && notInSphere(p, B, oB, apexA);
}

// The interior faces that fail the local Delaunay test (a domain's mesh may
// keep some: a constrained Delaunay tetrahedralisation need not exist).
std::size_t countNotDelaunay(std::span<const glm::dvec3> p, std::span<const Tet> tets,
                             const std::vector<FacePair>& pairs, const std::atomic<bool>* cancel = nullptr) {
  std::atomic<std::size_t> count{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pairs.size(), kGrain), [&](const auto& r) {
    if (raised(cancel))
      return;
    std::size_t local = 0;
    for (std::size_t k = r.begin(); k != r.end(); ++k)
      local += locallyDelaunay(p, tets, pairs[k]) ? 0 : 1;
    count.fetch_add(local, std::memory_order_relaxed);
  });
  return count.load();
}

// Everything but the Delaunay test. `boundary[v]` nonzero for boundary vertices.
Quality3 summarise(std::span<const glm::dvec3> p, std::span<const Tet> tets,
                   std::span<const std::uint8_t> boundary, TetResults3* perTet = nullptr,
                   const std::atomic<bool>* cancel = nullptr) {
  Quality3 q;
  const std::size_t m = tets.size();
  q.simplices = m;
  std::vector<TetQuality> tq = tetQualities(p, tets, cancel);
  if (raised(cancel))
    return q;
  std::vector<double> energy(m);
  std::vector<signed char> orient(m);
  forEachInBlocks(m, kGrain, cancel, [&](std::size_t t) {
    const Tet& v = tets[t];
    energy[t] = tetEnergy(p[v[0]], p[v[1]], p[v[2]], p[v[3]]);
    orient[t] = static_cast<signed char>(predicates::orient3d(p[v[0]], p[v[1]], p[v[2]], p[v[3]]));
  });
  if (raised(cancel))
    return q;
  q.energy = compensatedSum(energy);
  DihedralSummary dihedrals = dihedralSummary(tq);
  q.dihedralMinDeg = dihedrals.minDeg;
  q.dihedralMaxDeg = dihedrals.maxDeg;
  q.dihedralHistogram = std::move(dihedrals.histogram);
  q.minSineMin = 1.0;
  q.volumeLengthMin = 1.0;
  q.radiusRatioMin = 1.0;
  std::size_t lt10 = 0, lt20 = 0, gt160 = 0;
  for (std::size_t t = 0; t < m; ++t) {
    const TetQuality& x = tq[t];
    if (orient[t] <= 0)
      ++q.inverted;
    lt10 += x.minDihedralDeg < 10.0 ? 1 : 0;
    lt20 += x.minDihedralDeg < 20.0 ? 1 : 0;
    gt160 += x.maxDihedralDeg > 160.0 ? 1 : 0;
    q.minSineMin = std::min(q.minSineMin, x.minSine);
    q.volumeLengthMin = std::min(q.volumeLengthMin, x.volumeLength);
    q.radiusRatioMin = std::min(q.radiusRatioMin, x.radiusRatio);
    const Tet& v = tets[t];
    if (x.minDihedralDeg < 10.0 && !boundary[v[0]] && !boundary[v[1]] && !boundary[v[2]] && !boundary[v[3]])
      ++q.interiorSlivers;
  }
  if (m > 0) {
    q.energyRatio = q.energy / (double(m) * kTetEnergyMax);
    q.fracMinDihedralLt10 = double(lt10) / double(m);
    q.fracMinDihedralLt20 = double(lt20) / double(m);
    q.fracMaxDihedralGt160 = double(gt160) / double(m);
  } else {
    q.minSineMin = q.volumeLengthMin = q.radiusRatioMin = 0.0;
  }
  // An inverted or flat tet makes the mesh invalid, whatever its faces say
  // (its circumsphere test would be about a different tet); the face test
  // below may still clear it.
  q.delaunay = q.inverted == 0;
  if (perTet) {
    perTet->quality = std::move(tq);
    perTet->energy = std::move(energy);
  }
  return q;
}

struct FaceRecord {
  std::array<std::uint32_t, 3> key; // sorted vertex ids
  std::uint32_t tet;
  std::uint8_t index; // the face is opposite this local vertex
};

} // namespace

DihedralSummary dihedralSummary(std::span<const TetQuality> tets) {
  DihedralSummary s;
  s.histogram.assign(180, 0);
  if (tets.empty())
    return s;
  s.minDeg = 180.0;
  for (const TetQuality& x : tets) {
    for (double d : x.dihedralDeg)
      if (d >= 0.0) // skips NaN from non-finite coordinates
        ++s.histogram[std::min<std::size_t>(static_cast<std::size_t>(d), 179)];
    s.minDeg = std::min(s.minDeg, x.minDihedralDeg);
    s.maxDeg = std::max(s.maxDeg, x.maxDihedralDeg);
  }
  return s;
}

Quality3 evaluate3(const TetMesh& mesh) {
  const std::span<const glm::dvec3> p(mesh.points);
  const std::size_t nv = p.size();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (std::uint32_t v : mesh.tets[t])
      if (v >= nv)
        throw InputError("tet " + std::to_string(t) + " refers to vertex " + std::to_string(v) + " of " +
                         std::to_string(nv));

  // Match faces by sorting their vertex sets (no TetComplex: it rejects flat
  // tets, which are to be counted here, not refused).
  std::vector<FaceRecord> faces(4 * mesh.tets.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.tets.size(), kGrain), [&](const auto& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t)
      for (int i = 0; i < 4; ++i) {
        const Tet& v = mesh.tets[t];
        std::array<std::uint32_t, 3> k{v[kFace[i][0]], v[kFace[i][1]], v[kFace[i][2]]};
        std::sort(k.begin(), k.end());
        faces[4 * t + std::size_t(i)] = {k, static_cast<std::uint32_t>(t), static_cast<std::uint8_t>(i)};
      }
  });
  tbb::parallel_sort(faces.begin(), faces.end(),
                     [](const FaceRecord& a, const FaceRecord& b) { return a.key < b.key; });

  const bool flagsGiven = mesh.boundary.size() == nv;
  std::vector<std::uint8_t> boundary = flagsGiven ? mesh.boundary : std::vector<std::uint8_t>(nv, 0);
  std::vector<FacePair> pairs;
  pairs.reserve(faces.size() / 2);
  bool manifold = true;
  for (std::size_t k = 0; k < faces.size();) {
    std::size_t e = k + 1;
    while (e < faces.size() && faces[e].key == faces[k].key)
      ++e;
    // A face between two regions is an interface, a constraint: not tested.
    const bool interface = e - k == 2 && mesh.region.size() == mesh.tets.size() &&
                           mesh.region[faces[k].tet] != mesh.region[faces[k + 1].tet];
    if (e - k == 2 && !interface)
      pairs.push_back({faces[k].tet, faces[k + 1].tet, faces[k].index, faces[k + 1].index});
    else if (e - k > 2)
      manifold = false;
    else if (!flagsGiven)
      for (std::uint32_t v : faces[k].key)
        boundary[v] = 1;
    k = e;
  }

  Quality3 q = summarise(p, mesh.tets, boundary);
  q.notDelaunayFaces = countNotDelaunay(p, mesh.tets, pairs);
  q.delaunay = q.delaunay && manifold && q.notDelaunayFaces == 0;
  return q;
}

Quality3 evaluate3(const TetComplex& complex, TetResults3* perTet, const std::atomic<bool>* cancel) {
  if (raised(cancel))
    return {};
  // Finite tets in slot order, and each slot's index among them.
  std::vector<Tet> tets;
  tets.reserve(complex.tetSlots());
  std::vector<std::uint32_t> index(complex.tetSlots(), 0xffffffffu);
  for (TetId t = 0; t < complex.tetSlots(); ++t)
    if (complex.isFinite(t)) {
      index[t] = static_cast<std::uint32_t>(tets.size());
      tets.push_back(complex.tetVertices(t));
    }
  std::vector<std::uint8_t> boundary(complex.vertexCount());
  for (std::size_t v = 0; v < boundary.size(); ++v)
    boundary[v] = complex.isOnHull(static_cast<VertexId>(v)) ? 1 : 0;

  std::vector<FacePair> pairs;
  if (raised(cancel))
    return {};
  pairs.reserve(2 * tets.size());
  for (TetId t = 0; t < complex.tetSlots(); ++t) {
    if ((t & 0xffffu) == 0 && raised(cancel))
      return {};
    if (index[t] == 0xffffffffu)
      continue;
    for (int i = 0; i < 4; ++i) {
      const TetId n = complex.tetNeighbors(t)[i];
      if (n > t && complex.isFinite(n) && !complex.isInterface(t, i)) // interfaces are constraints
        pairs.push_back({index[t], index[n], static_cast<std::uint8_t>(i),
                         static_cast<std::uint8_t>(complex.mirrorIndex(t, i))});
    }
  }
  const std::span<const glm::dvec3> p(complex.points());
  Quality3 q = summarise(p, tets, boundary, perTet, cancel);
  q.notDelaunayFaces = countNotDelaunay(p, tets, pairs, cancel);
  q.delaunay = q.delaunay && !raised(cancel) && q.notDelaunayFaces == 0;
  return q;
}

std::vector<double> tetEnergyRatios(std::span<const glm::dvec3> points,
                                    std::span<const std::array<std::uint32_t, 4>> tets) {
  std::vector<double> out(tets.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tets.size(), kGrain), [&](const auto& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      const Tet& v = tets[t];
      out[t] = tetEnergy(points[v[0]], points[v[1]], points[v[2]], points[v[3]]) / kTetEnergyMax;
    }
  });
  return out;
}

} // namespace vdt
