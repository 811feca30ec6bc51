// The energy + gradient pass against the angle-only floor (issue 14), on the same flat arrays in the
// same program: 3D, the cube scene's Delaunay tets and MeshEnergy3::energyGradient against a pass that
// computes only the 6 dihedral angles of each tet (acos of unit-normal dot products); 2D, the disk
// scene's triangles and MeshEnergy2::energyGradient against the 3 angles of each triangle. Both in the
// mesh's own (spatially coherent) order and with vertices and elements shuffled, on 1 and 2 threads
// (tbb::task_arena, as the optimiser's threads option). Median of R alternating runs; prints ns per
// element and the ratios energy/floor and 1T/2T. Asserts nothing about time.
//
// Usage: bench_energy_floor [N] [runs] [--dump FILE | --check FILE]
//   --dump FILE   write the energies and gradients (mesh order) to FILE
//   --dim 2|3     only that dimension (the check then compares only it)
//   --check FILE  compare them with FILE (written by --dump, e.g. by an older build): prints the largest
//                 relative differences and exits 1 when one exceeds 1e-12 (per element relative to
//                 max(|E|, 1e-3): the kernels' accuracy is absolute, ~1e-15)
#include "core/points/scenes.h"
#include "core/points/spatial_sort.h"
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"
#include "optim/energy/corner_incidence.h"
#include "optim/energy/mesh_energy2.h"
#include "optim/energy/mesh_energy3.h"
#include "optim/energy/parallel_blocks.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <glm/geometric.hpp>
#include <numeric>
#include <random>
#include <string>
#include <time.h>
#include <vector>

namespace {

using vdt::MeshEnergy2;
using vdt::MeshEnergy3;

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// acos clamped to its domain (rounding can push a unit-vector dot product past ±1).
inline double acosClamped(double c) {
  return std::acos(std::clamp(c, -1.0, 1.0));
}

// The floor, 3D: per tet the 6 dihedral angles, from the 4 outward unit normals (faces opposite
// vertices 0..3), written per tet (as the energy pass writes per-tet energies) and summed.
double tetFloor(const vdt::TetSoup& soup, const std::vector<glm::dvec3>& pos, std::vector<double>& out) {
  const auto& tets = soup.tets;
  out.resize(tets.size());
  vdt::forEachInBlocks(tets.size(), vdt::TetKernel::kElementGrain, nullptr, [&](std::size_t e) {
    const auto& t = tets[e];
    const glm::dvec3 p0 = pos[t[0]], p1 = pos[t[1]], p2 = pos[t[2]], p3 = pos[t[3]];
    const glm::dvec3 e01 = p1 - p0, e02 = p2 - p0, e03 = p3 - p0, e12 = p2 - p1, e13 = p3 - p1;
    glm::dvec3 n[4] = {glm::cross(e13, e12), glm::cross(e02, e03), glm::cross(e03, e01),
                       glm::cross(e01, e02)};
    for (auto& v : n)
      v *= 1.0 / std::sqrt(glm::dot(v, v));
    // Edge (a, b) lies on the two faces opposite the other two vertices; dihedral = acos(−n_i·n_j).
    out[e] = acosClamped(-glm::dot(n[2], n[3])) + acosClamped(-glm::dot(n[1], n[3])) +
             acosClamped(-glm::dot(n[1], n[2])) + acosClamped(-glm::dot(n[0], n[3])) +
             acosClamped(-glm::dot(n[0], n[2])) + acosClamped(-glm::dot(n[0], n[1]));
  });
  return std::accumulate(out.begin(), out.end(), 0.0);
}

// The floor, 2D: per triangle its 3 angles (acos of normalised dot products of the edge vectors).
double triFloor(const vdt::TriangleSoup& soup, std::vector<double>& out) {
  const auto& tris = soup.tris;
  out.resize(tris.size());
  vdt::forEachInBlocks(tris.size(), vdt::TriangleKernel::kElementGrain, nullptr, [&](std::size_t e) {
    const auto& t = tris[e];
    const glm::dvec2 a = soup.pos[t[0]], b = soup.pos[t[1]], c = soup.pos[t[2]];
    const glm::dvec2 ab = b - a, bc = c - b, ca = a - c;
    const double iab = 1.0 / std::sqrt(glm::dot(ab, ab)), ibc = 1.0 / std::sqrt(glm::dot(bc, bc)),
                 ica = 1.0 / std::sqrt(glm::dot(ca, ca));
    out[e] = acosClamped(-glm::dot(ab, ca) * iab * ica) + acosClamped(-glm::dot(bc, ab) * ibc * iab) +
             acosClamped(-glm::dot(ca, bc) * ica * ibc);
  });
  return std::accumulate(out.begin(), out.end(), 0.0);
}

// A random relabelling of the vertices and a random order of the elements.
template <std::size_t K, class Vec>
void shuffled(std::vector<Vec>& pos, std::vector<std::array<std::uint32_t, K>>& elems, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint32_t> perm(pos.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<Vec> p(pos.size());
  for (std::size_t v = 0; v < pos.size(); ++v)
    p[perm[v]] = pos[v];
  pos = std::move(p);
  for (auto& e : elems)
    for (auto& v : e)
      v = perm[v];
  std::shuffle(elems.begin(), elems.end(), rng);
}

// Vertices relabelled along a Hilbert curve and elements sorted by their smallest vertex: the
// spatially coherent memory order.
template <std::size_t K, class Vec>
void hilbertSorted(std::vector<Vec>& pos, std::vector<std::array<std::uint32_t, K>>& elems) {
  Vec lo = pos[0], hi = pos[0];
  for (const Vec& p : pos) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  constexpr int order = K == 4 ? 21 : 31;
  const double cells = double((std::uint64_t{1} << order) - 1);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> key(pos.size());
  for (std::size_t v = 0; v < pos.size(); ++v) {
    const Vec u = (pos[v] - lo) / (hi - lo) * cells;
    if constexpr (K == 4)
      key[v] = {vdt::hilbertIndex3(std::uint32_t(u.x), std::uint32_t(u.y), std::uint32_t(u.z), order),
                std::uint32_t(v)};
    else
      key[v] = {vdt::hilbertIndex2(std::uint32_t(u.x), std::uint32_t(u.y), order), std::uint32_t(v)};
  }
  std::sort(key.begin(), key.end());
  std::vector<std::uint32_t> perm(pos.size());
  std::vector<Vec> p(pos.size());
  for (std::size_t r = 0; r < key.size(); ++r) {
    perm[key[r].second] = std::uint32_t(r);
    p[r] = pos[key[r].second];
  }
  pos = std::move(p);
  for (auto& e : elems)
    for (auto& v : e)
      v = perm[v];
  std::sort(elems.begin(), elems.end(), [](const auto& a, const auto& b) {
    return *std::min_element(a.begin(), a.end()) < *std::min_element(b.begin(), b.end());
  });
}

struct Figures {
  double floorNs[2], energyNs[2]; // per element, 1 and 2 threads (wall clock)
  double floorCpuNs, energyCpuNs; // per element, 1 thread, process CPU time (robust to a busy machine)
};

// Median over `runs` alternating runs (floor 1T, energy 1T, floor 2T, energy 2T) of each pass.
template <class Floor, class Energy>
Figures measure(std::size_t elements, int runs, const Floor& floorPass, const Energy& energyPass) {
  tbb::task_arena arenas[2] = {tbb::task_arena(1), tbb::task_arena(2)};
  std::vector<double> t[2][2], cpu[2];
  double sink = 0.0;
  for (int r = -1; r < runs; ++r) // r = −1: warm-up, not counted
    for (int a = 0; a < 2; ++a)
      for (int which = 0; which < 2; ++which) {
        double dt = 0.0, dc = 0.0;
        arenas[a].execute([&] {
          const double t0 = now(), c0 = cpuNow();
          sink += which == 0 ? floorPass() : energyPass();
          dt = now() - t0;
          dc = cpuNow() - c0;
        });
        if (r >= 0) {
          t[which][a].push_back(dt);
          if (a == 0)
            cpu[which].push_back(dc);
        }
      }
  if (sink == 12345.678)
    std::printf("!");
  Figures f{};
  for (int a = 0; a < 2; ++a) {
    f.floorNs[a] = 1e9 * median(t[0][a]) / double(elements);
    f.energyNs[a] = 1e9 * median(t[1][a]) / double(elements);
  }
  f.floorCpuNs = 1e9 * median(cpu[0]) / double(elements);
  f.energyCpuNs = 1e9 * median(cpu[1]) / double(elements);
  return f;
}

void print(const char* what, const char* unit, std::size_t elements, const Figures& f) {
  std::printf("%-22s %9zu %ss\n", what, elements, unit);
  for (int a = 0; a < 2; ++a)
    std::printf("  %dT  floor %7.1f ns/%s   energy+gradient %7.1f ns/%s   energy/floor %5.2f\n", a + 1,
                f.floorNs[a], unit, f.energyNs[a], unit, f.energyNs[a] / f.floorNs[a]);
  std::printf("  1T CPU time  floor %7.1f ns/%s   energy+gradient %7.1f ns/%s   energy/floor %5.2f\n",
              f.floorCpuNs, unit, f.energyCpuNs, unit, f.energyCpuNs / f.floorCpuNs);
  std::printf("  2T speed-up (1T/2T)   floor %5.2f   energy+gradient %5.2f\n", f.floorNs[0] / f.floorNs[1],
              f.energyNs[0] / f.energyNs[1]);
}

constexpr const char* kOrderName3[3] = {"3D cube, mesh order", "3D cube, Hilbert", "3D cube, shuffled"};
constexpr const char* kOrderName2[3] = {"2D disk, mesh order", "2D disk, Hilbert", "2D disk, shuffled"};

struct Snapshot {
  double energy3 = 0, energy2 = 0;
  std::vector<double> elem3, elem2;
  std::vector<glm::dvec3> grad3;
  std::vector<glm::dvec2> grad2;
};

template <class T> void writeVec(std::ofstream& f, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  f.write(reinterpret_cast<const char*>(&n), sizeof n);
  f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(n * sizeof(T)));
}
template <class T> bool readVec(std::ifstream& f, std::vector<T>& v) {
  std::uint64_t n = 0;
  f.read(reinterpret_cast<char*>(&n), sizeof n);
  v.resize(n);
  f.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
  return bool(f);
}

// Largest |a − b| / |b| over elements (energies), over vertices (|Δg| / |g|, where |g| > 1e-9·max |g|),
// and the largest |Δg| relative to the largest |g|.
template <class V>
void compare(const char* what, double eNew, double eOld, const std::vector<double>& elemNew,
             const std::vector<double>& elemOld, const std::vector<V>& gNew, const std::vector<V>& gOld,
             double& worst) {
  double elemRel = 0.0, elemAbs = 0.0, elemTol = 0.0, gRel = 0.0, gAbs = 0.0, gMax = 0.0, atE = 0.0;
  for (std::size_t i = 0; i < elemOld.size(); ++i) {
    const double d = std::abs(elemNew[i] - elemOld[i]);
    elemAbs = std::max(elemAbs, d);
    // The kernels are accurate to ~1e-15 absolute (tet_energy.h): a sliver's energy of 1e-5 changes by
    // more than 1e-12 relative when only the rounding does.
    elemTol = std::max(elemTol, d / std::max(std::abs(elemOld[i]), 1e-3));
    if (d > 0.0 && d / std::abs(elemOld[i]) > elemRel) {
      elemRel = d / std::abs(elemOld[i]);
      atE = elemOld[i];
    }
  }
  for (const V& g : gOld)
    gMax = std::max(gMax, glm::length(g));
  for (std::size_t v = 0; v < gOld.size(); ++v) {
    const double d = glm::length(gNew[v] - gOld[v]), l = glm::length(gOld[v]);
    gAbs = std::max(gAbs, d / gMax);
    if (l > 1e-9 * gMax)
      gRel = std::max(gRel, d / l);
  }
  const double eRel = std::abs(eNew - eOld) / std::abs(eOld);
  std::printf("check %s: total energy rel %.2e; per element max abs %.2e, max rel %.2e (at E = %.2e), max"
              " |dE|/max(|E|, 1e-3) %.2e; gradient per vertex max rel %.2e, max |dg|/max|g| %.2e\n",
              what, eRel, elemAbs, elemRel, atE, elemTol, gRel, gAbs);
  worst = std::max({worst, eRel, elemTol, gRel, gAbs});
}

} // namespace

int main(int argc, char** argv) {
  std::size_t n = 100000;
  int runs = 7;
  std::string dump, check;
  int positional = 0, dim = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--dump") && i + 1 < argc)
      dump = argv[++i];
    else if (!std::strcmp(argv[i], "--dim") && i + 1 < argc)
      dim = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--check") && i + 1 < argc)
      check = argv[++i];
    else if (positional++ == 0)
      n = std::strtoull(argv[i], nullptr, 10);
    else
      runs = std::atoi(argv[i]);
  }
  std::printf("bench_energy_floor: N = %zu vertices, median of %d alternating runs, 1 and 2 threads\n", n,
              runs);
  Snapshot snap;

  if (dim != 2) { // 3D: cube scene
    const auto pts = vdt::makeScene({"cube", n, 1});
    const vdt::TetComplex mesh = vdt::delaunay3(pts).mesh;
    for (int order = 0; order < 3; ++order) {
      std::vector<glm::dvec3> pos = mesh.points();
      auto tets = mesh.finiteTets();
      if (order == 1)
        hilbertSorted<4>(pos, tets);
      if (order == 2)
        shuffled<4>(pos, tets, 7);
      const vdt::TetSoup soup = vdt::TetSoup::fromTets(pos.size(), tets);
      vdt::EnergyWorkspace3 ws;
      std::vector<glm::dvec3> grad;
      std::vector<double> floorOut;
      const Figures f = measure(
          soup.tets.size(), runs, [&] { return tetFloor(soup, pos, floorOut); },
          [&] { return MeshEnergy3::energyGradient(soup, pos, ws, grad); });
      print(kOrderName3[order], "tet", soup.tets.size(), f);
      if (order == 0) {
        snap.energy3 = MeshEnergy3::energyGradient(soup, pos, ws, snap.grad3);
        snap.elem3 = ws.elementEnergy;
      }
    }
  }
  if (dim != 3) { // 2D: disk scene
    std::vector<glm::dvec2> pts;
    for (const auto& p : vdt::makeScene({"disk", n, 1}))
      pts.push_back({p.x, p.y});
    const vdt::TriangleSoup base = vdt::TriangleSoup::fromMesh(vdt::delaunay2(pts).mesh);
    for (int order = 0; order < 3; ++order) {
      vdt::TriangleSoup soup = base;
      if (order > 0) {
        if (order == 1)
          hilbertSorted<3>(soup.pos, soup.tris);
        else
          shuffled<3>(soup.pos, soup.tris, 7);
        soup.fixed.assign(soup.pos.size(), 0); // unused by the energy
        vdt::buildCornerIncidence<3>(soup.pos.size(), soup.tris, soup.incStart, soup.incCorner);
      }
      vdt::EnergyWorkspace2 ws;
      std::vector<glm::dvec2> grad;
      std::vector<double> floorOut;
      const Figures f = measure(
          soup.tris.size(), runs, [&] { return triFloor(soup, floorOut); },
          [&] { return MeshEnergy2::energyGradient(soup, soup.pos, ws, grad); });
      print(kOrderName2[order], "tri", soup.tris.size(), f);
      if (order == 0) {
        snap.energy2 = MeshEnergy2::energyGradient(soup, soup.pos, ws, snap.grad2);
        snap.elem2 = ws.elementEnergy;
      }
    }
  }

  if (!dump.empty() && dim == 0) {
    std::ofstream f(dump, std::ios::binary);
    f.write(reinterpret_cast<const char*>(&snap.energy3), sizeof(double));
    f.write(reinterpret_cast<const char*>(&snap.energy2), sizeof(double));
    writeVec(f, snap.elem3);
    writeVec(f, snap.grad3);
    writeVec(f, snap.elem2);
    writeVec(f, snap.grad2);
    std::printf("wrote %s\n", dump.c_str());
  }
  if (!check.empty()) {
    std::ifstream f(check, std::ios::binary);
    Snapshot old;
    f.read(reinterpret_cast<char*>(&old.energy3), sizeof(double));
    f.read(reinterpret_cast<char*>(&old.energy2), sizeof(double));
    if (!readVec(f, old.elem3) || !readVec(f, old.grad3) || !readVec(f, old.elem2) ||
        !readVec(f, old.grad2) ||
        (dim != 2 && (old.elem3.size() != snap.elem3.size() || old.grad3.size() != snap.grad3.size())) ||
        (dim != 3 && (old.elem2.size() != snap.elem2.size() || old.grad2.size() != snap.grad2.size()))) {
      std::printf("check: %s is not a dump of this N\n", check.c_str());
      return 2;
    }
    double worst = 0.0;
    if (dim != 2)
      compare("3D", snap.energy3, old.energy3, snap.elem3, old.elem3, snap.grad3, old.grad3, worst);
    if (dim != 3)
      compare("2D", snap.energy2, old.energy2, snap.elem2, old.elem2, snap.grad2, old.grad2, worst);
    std::printf("check %s (worst %.2e, limit 1e-12)\n", worst <= 1e-12 ? "passed" : "FAILED", worst);
    return worst <= 1e-12 ? 0 : 1;
  }
  return 0;
}
