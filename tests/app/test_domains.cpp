// Meshes of real domains, made by Gmsh (tests/tools/gmsh_domain.py), go
// through `vdt optimize` as they are: the boundary (outer boundary, holes,
// cavities) is kept facet for facet with identical coordinates, the area or
// volume is unchanged, no simplex inverts, the energy does not drop, and the
// mesh is (constrained) Delaunay after the run, or its illegal faces are
// counted. --retriangulate gives back the convex hull of the points.
#include "cli_test_util.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>

using vdt_test::runCommand;
using vdt_test::RunResult;
using vdt_test::runVdt;

namespace {

const std::string kTools = std::string(VDT_TEST_DATA) + "/../tools/";

class Domains : public vdt_test::ScratchDirTest {
protected:
  Domains() : ScratchDirTest("vdt_domains_") {}

  std::string gmshDomain(const std::string& shape, const std::string& ext, double size) const {
    const std::string out = path(shape + ext);
    const RunResult r = runCommand("/usr/bin/python3 " + kTools + "gmsh_domain.py " + shape + " " + out +
                                   " --size " + std::to_string(size));
    EXPECT_EQ(r.code, 0) << r.out;
    return out;
  }

  // `vdt optimize --check` into DIR; stats.json.
  nlohmann::json optimize(const std::string& in, const std::string& dirName,
                          const std::string& options) const {
    const RunResult r = runVdt("optimize --in " + in + " --out " + path(dirName) +
                               " --check --quiet --no-pictures " + options);
    EXPECT_EQ(r.code, 0) << r.out;
    if (r.code != 0)
      return nlohmann::json::object();
    return nlohmann::json::parse(read(path(dirName + "/stats.json")));
  }

  // meshio's and Gmsh's view of a tet file (tests/tools/field_volumes.py).
  nlohmann::json fieldVolumes(const std::string& file) const {
    const RunResult r =
        runCommand("/usr/bin/python3 " + kTools + "field_volumes.py " + file + " 2>/dev/null");
    EXPECT_EQ(r.code, 0) << r.out;
    return r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  }
};

// What every run on a domain must keep, whatever the dimension.
void expectDomainKept(const nlohmann::json& s, const std::string& measure, const std::string& what) {
  ASSERT_TRUE(s.contains("boundary")) << what;
  EXPECT_TRUE(s["domain"].get<bool>()) << what;
  EXPECT_TRUE(s["boundary"]["kept"].get<bool>()) << what << ": a boundary facet moved or vanished";
  EXPECT_GT(s["boundary"]["facets"].get<int>(), 0) << what;
  EXPECT_LE(s["boundary"][measure + "_relative_change"].get<double>(), 1e-12) << what;
  EXPECT_EQ(s["after"]["inverted"], 0) << what;
  EXPECT_GE(s["after"]["energy"].get<double>(), s["before"]["energy"].get<double>()) << what;
  EXPECT_GT(s["iterations"].get<int>(), 0) << what;
}

TEST_F(Domains, PlanarDomainsKeepTheirBoundaryAndHolesAndEndConstrainedDelaunay) {
  for (const char* shape : {"plate-holes", "notched-square", "l-shape"}) {
    const std::string in = gmshDomain(shape, ".off", 0.15);
    for (const char* scheme : {"fast", "thesis"}) {
      const std::string what = std::string(shape) + ", " + scheme;
      const nlohmann::json s =
          optimize(in, std::string(shape) + "_" + scheme, std::string("--scheme ") + scheme + " --iters 20");
      expectDomainKept(s, "area", what);
      EXPECT_EQ(s["after"]["simplices"], s["before"]["simplices"]) << what << ": 2D flips keep the count";
      // Every interior edge that is not a boundary edge passes the exact
      // incircle test: the constrained Delaunay mesh of the domain.
      EXPECT_TRUE(s["after"]["delaunay"].get<bool>()) << what;
      EXPECT_NE(read(path(std::string(shape) + "_" + scheme + "/after.off")),
                read(path(std::string(shape) + "_" + scheme + "/before.off")))
          << what << ": no interior vertex moved";
    }
  }
}

// The largest distance from a boundary chord's midpoint to the circle it
// approximates, over the chords whose ends lie within 0.02 of it.
double chordsFromCircle(const vdt::Mesh2& mesh, const glm::dvec2& centre, double radius) {
  double worst = 0.0;
  for (auto e : mesh.edges()) {
    if (!mesh.is_boundary(e))
      continue;
    const auto h = mesh.halfedge_handle(e, 0);
    const auto& a = mesh.point(mesh.from_vertex_handle(h));
    const auto& b = mesh.point(mesh.to_vertex_handle(h));
    const glm::dvec2 pa(a[0], a[1]), pb(b[0], b[1]);
    if (std::abs(glm::length(pa - centre) - radius) < 0.02 &&
        std::abs(glm::length(pb - centre) - radius) < 0.02)
      worst = std::max(worst, std::abs(glm::length(0.5 * (pa + pb) - centre) - radius));
  }
  return worst;
}

// The same for the boundary faces of a tet mesh on a sphere about the origin
// (their centroids).
double facesFromSphere(const vdt::TetMesh& mesh, double radius) {
  std::map<std::array<std::uint32_t, 3>, int> count;
  for (const auto& t : mesh.tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> f;
      int k = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip)
          f[std::size_t(k++)] = t[std::size_t(i)];
      std::sort(f.begin(), f.end());
      ++count[f];
    }
  double worst = 0.0;
  for (const auto& [f, c] : count) {
    if (c != 1)
      continue;
    const glm::dvec3 g = (mesh.points[f[0]] + mesh.points[f[1]] + mesh.points[f[2]]) / 3.0;
    if (glm::length(mesh.points[f[0]]) < radius + 0.02)
      worst = std::max(worst, std::abs(glm::length(g) - radius));
  }
  return worst;
}

TEST_F(Domains, BoundarySlideKeepsAFlatSidedDomainExactlyAndACurvedOneClosely) {
  // The L-shape's sides are straight and axis-aligned: its vertices slide
  // along them and the area does not change at all. The plate's holes are
  // circles: their vertices slide on the smooth curve through the input's
  // polygon, so the area changes by far less than the polygon's own error
  // against the circles (about 2e-3 here).
  const std::string l = gmshDomain("l-shape", ".off", 0.1);
  const nlohmann::json a = optimize(l, "slide_l", "--boundary slide --iters 40");
  ASSERT_TRUE(a.contains("boundary")) << a.dump();
  EXPECT_GT(a["boundary"]["sliding_vertices"].get<int>(), 20);
  EXPECT_FALSE(a["boundary"]["kept"].get<bool>()) << "no boundary vertex slid";
  EXPECT_LE(a["boundary"]["area_relative_change"].get<double>(), 1e-9);
  EXPECT_GE(a["after"]["angle_min_deg"].get<double>(), a["before"]["angle_min_deg"].get<double>());

  const std::string plate = gmshDomain("plate-holes", ".off", 0.1);
  const nlohmann::json s = optimize(plate, "slide", "--boundary slide --iters 40");
  ASSERT_TRUE(s.contains("boundary")) << s.dump();
  EXPECT_GT(s["boundary"]["sliding_vertices"].get<int>(), 40);
  EXPECT_LE(s["boundary"]["area_relative_change"].get<double>(), 2e-4);
  // The holes' vertices stay on their circles (the Gmsh input's are on them
  // exactly): lifted onto the curve after each move, not left on its
  // tangent (which put them 1.3e-3 off).
  const vdt::Mesh2 after = vdt::readMesh2(path("slide/after.off"));
  std::size_t onHoles = 0;
  for (auto v : after.vertices()) {
    const glm::dvec2 p(after.point(v)[0], after.point(v)[1]);
    for (const auto& [centre, radius] : {std::pair{glm::dvec2(0.9, 1.0), 0.4}, {glm::dvec2(2.1, 1.0), 0.3}})
      if (const double off = std::abs(glm::length(p - centre) - radius); off < 0.02) {
        ++onHoles;
        EXPECT_LT(off, 1e-4) << "vertex " << v.idx() << " at (" << p.x << ", " << p.y << ")";
      }
  }
  EXPECT_GT(onHoles, 30u);
  // And the circles are approximated no worse than the input's chords do
  // (without the rule, the uneven chords went 0.0041 -> 0.0058 off them).
  const vdt::Mesh2 before = vdt::readMesh2(path("slide/before.off"));
  for (const auto& [centre, radius] : {std::pair{glm::dvec2(0.9, 1.0), 0.4}, {glm::dvec2(2.1, 1.0), 0.3}})
    EXPECT_LE(chordsFromCircle(after, centre, radius), chordsFromCircle(before, centre, radius) * (1 + 1e-9))
        << "hole of radius " << radius;
  EXPECT_EQ(s["after"]["inverted"], 0);
  EXPECT_GE(s["after"]["angle_min_deg"].get<double>(), s["before"]["angle_min_deg"].get<double>());
  const RunResult thesis =
      runVdt("optimize --in " + plate + " --out " + path("t") + " --scheme thesis --boundary slide --quiet");
  EXPECT_EQ(thesis.code, 2) << thesis.out;
  EXPECT_NE(thesis.out.find("--boundary slide needs the fast scheme"), std::string::npos) << thesis.out;
}

TEST_F(Domains, PlanarRegionsKeepTheEdgesBetweenThem) {
  // Two unit squares sharing the edge x = 1, one physical surface each: the
  // edges along x = 1 are constraints, counted among the facets kept.
  const std::string in = gmshDomain("two-squares", ".msh", 0.1);
  const nlohmann::json s = optimize(in, "o", "--iters 20");
  expectDomainKept(s, "area", "two-squares");
  EXPECT_TRUE(s["after"]["delaunay"].get<bool>());
  const int outer = 4 * 10 + 2 * 10; // 10 edges a unit side, 6 sides
  EXPECT_EQ(s["boundary"]["facets"].get<int>(), outer + 10) << "the 10 interface edges";
}

TEST_F(Domains, ThePlanarMeshIsTheFilesUntilTheFirstIteration) {
  const std::string in = gmshDomain("notched-square", ".off", 0.15);
  const nlohmann::json s = optimize(in, "zero", "--iters 0");
  EXPECT_EQ(s["iterations"], 0);
  const RunResult e = runVdt("eval " + in + " 2>/dev/null");
  ASSERT_EQ(e.code, 0) << e.out;
  const nlohmann::json q = nlohmann::json::parse(e.out);
  EXPECT_EQ(s["before"]["energy"], q["energy"]);
  EXPECT_EQ(s["before"]["simplices"], q["simplices"]);
}

TEST_F(Domains, RetriangulateFillsTheNotchWithTheConvexHull) {
  const std::string in = gmshDomain("notched-square", ".off", 0.15);
  const nlohmann::json kept = optimize(in, "kept", "--iters 2");
  const nlohmann::json hull = optimize(in, "hull", "--iters 2 --retriangulate");
  EXPECT_FALSE(hull["domain"].get<bool>());
  // The notch is 0.1 x 0.5 of the unit square.
  EXPECT_NEAR(kept["boundary"]["area_before"].get<double>(), 0.95, 1e-12);
  EXPECT_NEAR(hull["boundary"]["area_before"].get<double>(), 1.0, 1e-12);
}

TEST_F(Domains, TriangulateGivesTheConstrainedDelaunayMeshOfAPlanarDomain) {
  const std::string in = gmshDomain("plate-holes", ".off", 0.2);
  const RunResult r = runVdt("triangulate --in " + in + " --out " + path("cdt.off"));
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json a = nlohmann::json::parse(runVdt("eval " + in + " 2>/dev/null").out);
  const nlohmann::json b = nlohmann::json::parse(runVdt("eval " + path("cdt.off") + " 2>/dev/null").out);
  EXPECT_TRUE(b["delaunay"].get<bool>());
  EXPECT_EQ(b["inverted"], 0);
  EXPECT_EQ(b["simplices"], a["simplices"]);
  EXPECT_GE(b["energy"].get<double>(), a["energy"].get<double>()) << "each flip raises the energy";
}

// A square with an octagonal hole and random points inside, as a PSLG.
std::string plateWithHolePoly() {
  std::string points, segments;
  int n = 0;
  auto point = [&](double x, double y) { // every digit, so the area below is exact
    std::ostringstream line;
    line << std::setprecision(17) << ++n << " " << x << " " << y << "\n";
    points += line.str();
  };
  for (auto [x, y] : {std::pair{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}, {0.0, 4.0}})
    point(x, y);
  for (int k = 0; k < 8; ++k)
    point(2.0 + std::cos(k * M_PI / 4.0), 2.0 + std::sin(k * M_PI / 4.0));
  for (int k = 0; k < 4; ++k)
    segments +=
        std::to_string(k + 1) + " " + std::to_string(k + 1) + " " + std::to_string((k + 1) % 4 + 1) + "\n";
  for (int k = 0; k < 8; ++k)
    segments +=
        std::to_string(k + 5) + " " + std::to_string(k + 5) + " " + std::to_string((k + 1) % 8 + 5) + "\n";
  std::uint32_t state = 12345;
  auto uniform = [&] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / double(1u << 24);
  };
  for (int added = 0; added < 300;) {
    const double x = 0.05 + 3.9 * uniform(), y = 0.05 + 3.9 * uniform();
    if (std::hypot(x - 2.0, y - 2.0) > 1.1) { // outside the hole, off its edges
      point(x, y);
      ++added;
    }
  }
  return std::to_string(n) + " 2 0 0\n" + points + "12 0\n" + segments + "1\n1 2 2\n";
}

TEST_F(Domains, APolyGraphWithAHoleIsMeshedAndImprovedInsideItsSegments) {
  write("plate.poly", plateWithHolePoly());
  const nlohmann::json s = optimize(path("plate.poly"), "poly", "--iters 30");
  expectDomainKept(s, "area", "plate.poly");
  EXPECT_TRUE(s["after"]["delaunay"].get<bool>());
  // The square less the regular octagon of circumradius 1 (area 2√2).
  EXPECT_NEAR(s["boundary"]["area_before"].get<double>(), 16.0 - 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(s["boundary"]["facets"], 12);
}

TEST_F(Domains, SolidsKeepTheirSurfaceAndCavitiesAndOpenInGmshAndMeshio) {
  for (const char* shape : {"torus", "box-cavity", "cylinder-cavity", "l-bracket"}) {
    const std::string in = gmshDomain(shape, ".mesh", 0.3);
    const nlohmann::json s = optimize(in, shape, "--iters 15");
    expectDomainKept(s, "volume", shape);
    EXPECT_EQ(s["repair"]["rebuilds"], 0) << shape << ": a rebuild would fill the holes";
    // Never worse (issue 12): neither the moves nor the flips after them
    // leave a dihedral angle outside the input's extremes (a rounding's slack:
    // the floor compares cosines, the report gives degrees).
    EXPECT_GE(s["after"]["dihedral_min_deg"].get<double>(),
              s["before"]["dihedral_min_deg"].get<double>() - 1e-9)
        << shape;
    EXPECT_LE(s["after"]["dihedral_max_deg"].get<double>(),
              s["before"]["dihedral_max_deg"].get<double>() + 1e-9)
        << shape;
    // Faces left illegal are counted, and only then is the mesh not Delaunay.
    EXPECT_EQ(s["after"]["delaunay"].get<bool>(), s["after"]["not_delaunay_faces"].get<int>() == 0) << shape;
    const nlohmann::json v = fieldVolumes(path(std::string(shape) + "/after.mesh"));
    EXPECT_EQ(v["meshio"]["tets"], s["after"]["simplices"]) << shape;
    EXPECT_EQ(v["meshio"]["negative"], 0) << shape;
    EXPECT_EQ(v["gmsh"]["negative"], 0) << shape;
  }
}

TEST_F(Domains, BoundarySlideKeepsAFlatFacedSolidExactlyAndACurvedOneClosely) {
  // The L-bracket's faces are flat: vertices slide within them and along
  // its edges, and the volume stays to 1e-9. The box's cavity is a sphere:
  // its vertices slide on the smooth surface through the input's faces.
  const std::string bracket = gmshDomain("l-bracket", ".mesh", 0.25);
  const nlohmann::json b = optimize(bracket, "slide_bracket", "--boundary slide --iters 30");
  ASSERT_TRUE(b.contains("boundary")) << b.dump();
  EXPECT_GT(b["boundary"]["sliding_vertices"].get<int>(), 30);
  EXPECT_FALSE(b["boundary"]["kept"].get<bool>()) << "no boundary vertex slid";
  EXPECT_LE(b["boundary"]["volume_relative_change"].get<double>(), 1e-9);

  const std::string in = gmshDomain("box-cavity", ".mesh", 0.25);
  const nlohmann::json s = optimize(in, "slide3", "--boundary slide --iters 30");
  ASSERT_TRUE(s.contains("boundary")) << s.dump();
  EXPECT_GT(s["boundary"]["sliding_vertices"].get<int>(), 50);
  EXPECT_LE(s["boundary"]["volume_relative_change"].get<double>(), 1e-3);
  EXPECT_EQ(s["after"]["inverted"], 0);
  EXPECT_GE(s["after"]["dihedral_min_deg"].get<double>(),
            s["before"]["dihedral_min_deg"].get<double>() - 1e-9);
  EXPECT_GT(s["after"]["energy"].get<double>(), s["before"]["energy"].get<double>());
  // A sphere's faces end no further from it than the input's are (without
  // the rule: 0.003450 -> 0.003479 here, in 30 iterations).
  const std::string sphere = gmshDomain("sphere", ".mesh", 0.12);
  optimize(sphere, "slide_sphere", "--boundary slide --iters 30");
  const double before = facesFromSphere(vdt::readMesh3(path("slide_sphere/before.mesh")), 1.0);
  const double after = facesFromSphere(vdt::readMesh3(path("slide_sphere/after.mesh")), 1.0);
  EXPECT_GT(before, 0.0);
  EXPECT_LE(after, before * (1 + 1e-9));
}

TEST_F(Domains, PolishRaisesTheWorstTetOfAGmshSolidAndKeepsItsSurface) {
  // --polish gives up the Delaunay property (said on stderr and in
  // stats.json) for the worst tets; the boundary, the volume and the
  // never-worse rule hold as in any run.
  const std::string in = gmshDomain("box-cavity", ".mesh", 0.25);
  const RunResult r =
      runVdt("optimize --in " + in + " --out " + path("polished") + " --check --no-pictures --polish");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("no longer Delaunay"), std::string::npos) << r.out;
  const nlohmann::json s = nlohmann::json::parse(read(path("polished/stats.json")));
  expectDomainKept(s, "volume", "box-cavity --polish");
  EXPECT_GT(s["after"]["dihedral_min_deg"].get<double>(),
            s["before"]["dihedral_min_deg"].get<double>() + 5.0);
  EXPECT_LT(s["after"]["dihedral_max_deg"].get<double>(), s["before"]["dihedral_max_deg"].get<double>());
  EXPECT_DOUBLE_EQ(s["polish"]["min_dihedral_after"].get<double>(),
                   s["after"]["dihedral_min_deg"].get<double>());
  EXPECT_LT(s["polish"]["outside_target_after"].get<int>(), s["polish"]["outside_target_before"].get<int>());
  const nlohmann::json v = fieldVolumes(path("polished/after.mesh"));
  EXPECT_EQ(v["meshio"]["negative"], 0);
  EXPECT_EQ(v["gmsh"]["negative"], 0);
}

TEST_F(Domains, TheThesisSchemeKeepsASolidTorus) {
  const std::string in = gmshDomain("torus", ".mesh", 0.35);
  const nlohmann::json s = optimize(in, "thesis", "--scheme thesis --iters 3");
  expectDomainKept(s, "volume", "torus, thesis");
  EXPECT_EQ(s["repair"]["rebuilds"], 0);
}

TEST_F(Domains, RetriangulateFillsTheTorusHole) {
  const std::string in = gmshDomain("torus", ".mesh", 0.35);
  const nlohmann::json kept = optimize(in, "kept", "--iters 1");
  const nlohmann::json hull = optimize(in, "hull", "--iters 1 --retriangulate");
  EXPECT_FALSE(hull["domain"].get<bool>());
  EXPECT_GT(hull["boundary"]["volume_before"].get<double>(),
            1.1 * kept["boundary"]["volume_before"].get<double>());
}

TEST_F(Domains, AGmshSolidKeepsItsPhysicalGroupsInEveryMshFlavour) {
  const std::string in = gmshDomain("box-cavity", ".msh", 0.3);
  const auto groups = [&](const std::string& file) {
    const RunResult r = runCommand("/usr/bin/python3 " + kTools + "msh_groups.py " + file + " 2>/dev/null");
    EXPECT_EQ(r.code, 0) << r.out;
    return r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  };
  const nlohmann::json given = groups(in);
  ASSERT_EQ(given["gmsh"]["2:100"].get<int>(), given["meshio"]["2:100"].get<int>());
  for (const char* flavour : {"--msh-version 4.1", "--msh-version 2.2 --msh-binary"}) {
    const std::string out = std::string("o") + std::to_string(std::string(flavour).size());
    const nlohmann::json s = optimize(in, out, std::string("--iters 5 --format msh ") + flavour);
    expectDomainKept(s, "volume", flavour);
    const nlohmann::json written = groups(path(out + "/after.msh"));
    for (const char* reader : {"gmsh", "meshio"}) {
      // The boundary surface, kept triangle for triangle, keeps its group;
      // every tet is in the one volume group, whose tets flips changed.
      EXPECT_EQ(written[reader]["2:100"], given[reader]["2:100"]) << flavour << ", " << reader;
      EXPECT_EQ(written[reader]["3:1"], s["after"]["simplices"]) << flavour << ", " << reader;
    }
    EXPECT_EQ(written["names"], given["names"]) << flavour;
    EXPECT_EQ(read(path(out + "/after.msh")).substr(0, 15),
              std::string(flavour).find("2.2") != std::string::npos ? "$MeshFormat\n2.2" : "$MeshFormat\n4.1")
        << flavour;
  }
}

TEST_F(Domains, RegionsKeepTheirInterfaceAndTheirVolumes) {
  // Two unit boxes sharing a face, one physical volume each (1 and 2).
  const std::string in = gmshDomain("two-regions", ".msh", 0.25);
  const nlohmann::json s = optimize(in, "o", "--iters 10 --format msh");
  // The facets kept include the interface triangles, not only the boundary.
  expectDomainKept(s, "volume", "two-regions");
  ASSERT_EQ(s["boundary"]["regions"].size(), 2u);
  for (const auto& r : s["boundary"]["regions"]) {
    EXPECT_NEAR(r["volume_before"].get<double>(), 1.0, 1e-12) << r;
    EXPECT_LE(r["volume_relative_change"].get<double>(), 1e-12) << r;
  }
  const RunResult g = runCommand("/usr/bin/python3 " + kTools + "msh_groups.py " + path("o/after.msh"));
  ASSERT_EQ(g.code, 0) << g.out;
  const nlohmann::json groups = nlohmann::json::parse(g.out);
  for (const char* reader : {"gmsh", "meshio"})
    EXPECT_EQ(groups[reader]["3:1"].get<int>() + groups[reader]["3:2"].get<int>(), s["after"]["simplices"])
        << reader;
  EXPECT_EQ(groups["names"]["3:2"], "region2");
}

TEST_F(Domains, ASurfaceThatIsNotClosedIsExit2NamingTheFile) {
  // Two tets that share only the edge 1-2: the boundary is not a manifold there.
  write("bowtie.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n6\n0 0 0 0\n1 0 0 0\n0 1 0 0\n"
                       "0 0 1 0\n1 1 -1 0\n1 1 1 0\nTetrahedra\n2\n1 2 3 4 0\n2 3 6 5 0\n");
  const RunResult r = runVdt("optimize --in " + path("bowtie.mesh") + " --out " + path("o") + " --quiet");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(path("bowtie.mesh") + ": "), std::string::npos) << r.out;
}

} // namespace
