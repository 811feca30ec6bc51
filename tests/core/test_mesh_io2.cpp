#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/io/mesh_io2.h"

#include "temp_dir_test.h"
#include <OpenMesh/Core/System/omstream.hh>

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

namespace fs = std::filesystem;
using vdt::InputError;
using vdt::Mesh2;

namespace {

using Triple = std::array<int, 3>;

// Faces up to rotation (orientation is kept: a flipped triangle differs).
std::set<Triple> faceSet(const Mesh2& mesh) {
  std::set<Triple> faces;
  for (auto f : mesh.faces()) {
    Triple t{};
    int k = 0;
    for (auto v : mesh.fv_range(f))
      t[static_cast<std::size_t>(k++)] = v.idx();
    while (t[0] > t[1] || t[0] > t[2])
      t = {t[1], t[2], t[0]};
    faces.insert(t);
  }
  return faces;
}

std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

// Coordinates whose shortest exact form needs up to 17 digits, a subnormal
// and a negative zero; counter-clockwise triangles, as every reader returns
// them.
Mesh2 sampleMesh() {
  Mesh2 m;
  auto a = m.add_vertex({0.1, 1.0 / 3.0, 0});
  auto b = m.add_vertex({1.0 + 1e-7, 2.0 / 3.0, 0});
  auto c = m.add_vertex({0.7, 0.12345678901234568, 0});
  auto d = m.add_vertex({-1.0 / 7.0, 1e-7, 0});
  auto e = m.add_vertex({4.9406564584124654e-324, -0.0, 0});
  auto f = m.add_vertex({1e300, -2.5e-310, 0});
  m.add_face(a, c, b);
  m.add_face(a, d, c);
  m.add_face(d, e, c);
  m.add_face(e, f, c);
  return m;
}

class MeshIo2 : public vdt::testing::TempDirTest {
protected:
  std::string errorOf(const std::string& name, const std::string& content) {
    const std::string path = write(name, content);
    try {
      vdt::readMesh2(path);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError for " << name << ":\n" << content;
    return {};
  }
};

void expectError(const std::string& message, const std::string& where, const std::string& what) {
  EXPECT_NE(message.find(where), std::string::npos) << message;
  EXPECT_NE(message.find(what), std::string::npos) << message;
}

void expectSameMesh(const Mesh2& a, const Mesh2& b) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  for (auto v : a.vertices())
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(bits(a.point(v)[k]), bits(b.point(Mesh2::VertexHandle(v.idx()))[k]))
          << "vertex " << v.idx() << " coordinate " << k;
  EXPECT_EQ(faceSet(a), faceSet(b));
}

TEST_F(MeshIo2, RoundTripIsBitExactInEveryFormat) {
  const Mesh2 mesh = sampleMesh();
  for (const char* name : {"m.off", "m.obj", "m.ply", "upper.OFF", "upper.Obj", "upper.PLY"}) {
    SCOPED_TRACE(name);
    const std::string path = (dir_ / name).string();
    vdt::writeMesh2(path, mesh);
    const Mesh2 back = vdt::readMesh2(path);
    expectSameMesh(mesh, back);
    EXPECT_EQ(back.n_faces(), 4u);
  }
  EXPECT_EQ(listing().size(), 6u); // no temporaries left
}

// Issue 13: a BOM gave "'\xEF\xBB\xBFOFF' is not an OFF keyword" (the BOM
// invisible) and rejected PLY; text_scan's readWholeFile now drops it for
// every format.
TEST_F(MeshIo2, ByteOrderMarkIsSkippedInEveryFormat) {
  const Mesh2 mesh = sampleMesh();
  for (const char* name : {"m.off", "m.obj", "m.ply", "m.msh"}) {
    SCOPED_TRACE(name);
    const std::string path = (dir_ / name).string();
    vdt::writeMesh2(path, mesh);
    const std::string withBom = write(std::string("bom_") + name, "\xEF\xBB\xBF" + slurp(path));
    expectSameMesh(mesh, vdt::readMesh2(withBom));
  }
}

TEST_F(MeshIo2, IsMesh2Path) {
  EXPECT_TRUE(vdt::isMesh2Path("a.off"));
  EXPECT_TRUE(vdt::isMesh2Path("dir.x/a.OBJ"));
  EXPECT_TRUE(vdt::isMesh2Path("a.Ply"));
  EXPECT_FALSE(vdt::isMesh2Path("a.mesh"));
  EXPECT_FALSE(vdt::isMesh2Path("a.off.gz"));
  EXPECT_FALSE(vdt::isMesh2Path("off"));
  EXPECT_FALSE(vdt::isMesh2Path("a.xyz"));
}

TEST_F(MeshIo2, WritingSkipsDeletedElements) {
  Mesh2 mesh = sampleMesh();
  mesh.delete_vertex(Mesh2::VertexHandle(5)); // also deletes the face (e, c, f)
  const std::string path = (dir_ / "deleted.off").string();
  vdt::writeMesh2(path, mesh);
  mesh.garbage_collection();
  expectSameMesh(mesh, vdt::readMesh2(path));
}

TEST_F(MeshIo2, ReadsOffVariants) {
  // Counts on the keyword line, comments, face colours, a COFF vertex colour.
  Mesh2 m = vdt::readMesh2(write("a.off", "OFF 4 2 0\n# square\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                                          "3 0 1 2 255 0 0\n3 0 2 3 # no colour\n"));
  EXPECT_EQ(m.n_vertices(), 4u);
  EXPECT_EQ(faceSet(m), (std::set<Triple>{{0, 1, 2}, {0, 2, 3}}));
  m = vdt::readMesh2(write("b.off", "COFF\n3 1 3\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n"));
  EXPECT_EQ(m.n_faces(), 1u);
  m = vdt::readMesh2(write("c.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")); // keyword is optional
  EXPECT_EQ(m.n_faces(), 1u);
}

TEST_F(MeshIo2, ReadsObjWithSlashesAndNegativeIndices) {
  Mesh2 m = vdt::readMesh2(write("a.obj", "# comment\nmtllib x.mtl\no square\nv 0 0 0\nv 1 0 0\nv 1 1 0\n"
                                          "vt 0 0\nvn 0 0 1\ng g1\nusemtl m\ns off\nf 1/1/1 2/1/1 3/1/1\n"
                                          "v 0 1 0\nf -4//1 -2//1 -1//1\n"));
  EXPECT_EQ(m.n_vertices(), 4u);
  EXPECT_EQ(faceSet(m), (std::set<Triple>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(m.point(Mesh2::VertexHandle(2)), Mesh2::Point(1, 1, 0));
}

TEST_F(MeshIo2, ReadsAsciiPlyWithOtherPropertiesAndElements) {
  Mesh2 m = vdt::readMesh2(write("a.ply",
                                 "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\n"
                                 "element vertex 4\r\nproperty float y\r\nproperty uchar red\r\n"
                                 "property double x\r\nelement face 2\r\nproperty uchar flags\r\n"
                                 "property list uchar uint vertex_index\r\nelement edge 1\r\n"
                                 "property int a\r\nproperty int b\r\nend_header\r\n"
                                 "0 9 0\r\n0 9 0.5\r\n1 9 1\r\n1 9 0\r\n7 3 0 1 2\r\n7 3 0 2 3\r\n0 1\r\n"));
  EXPECT_EQ(m.n_vertices(), 4u);
  EXPECT_EQ(m.point(Mesh2::VertexHandle(1)), Mesh2::Point(0.5, 0, 0));
  EXPECT_EQ(faceSet(m), (std::set<Triple>{{0, 1, 2}, {0, 2, 3}}));
  // An element without properties occupies no data, whatever its count says.
  m = vdt::readMesh2(write("b.ply",
                           "ply\nformat ascii 1.0\nelement foo 999999999999999\nelement vertex 3\n"
                           "property float x\nproperty float y\nelement face 1\n"
                           "property list uchar int vertex_indices\nend_header\n0 0\n1 0\n0 1\n3 0 1 2\n"));
  EXPECT_EQ(m.n_faces(), 1u);
}

// Binary PLY as other tools write it: x y z as double or float, little or big endian.
std::string binaryPly(bool bigEndian, bool doubles, const Mesh2& mesh) {
  std::string out = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex " + std::to_string(mesh.n_vertices()) + "\n";
  for (const char* c : {"x", "y", "z"})
    out += std::string("property ") + (doubles ? "double " : "float ") + c + "\n";
  out += "element face " + std::to_string(mesh.n_faces()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, std::size_t n) {
    std::string bytes(static_cast<const char*>(p), n);
    if (bigEndian != (std::endian::native == std::endian::big))
      bytes.assign(bytes.rbegin(), bytes.rend());
    out += bytes;
  };
  for (auto v : mesh.vertices())
    for (int k = 0; k < 3; ++k) {
      const double d = mesh.point(v)[k];
      const float f = static_cast<float>(d);
      doubles ? put(&d, 8) : put(&f, 4);
    }
  for (auto f : mesh.faces()) {
    out += '\3';
    for (auto v : mesh.fv_range(f)) {
      const std::int32_t i = v.idx();
      put(&i, 4);
    }
  }
  return out;
}

TEST_F(MeshIo2, ReadsBinaryPly) {
  const Mesh2 mesh = sampleMesh();
  expectSameMesh(mesh, vdt::readMesh2(write("le.ply", binaryPly(false, true, mesh))));
  expectSameMesh(mesh, vdt::readMesh2(write("be.ply", binaryPly(true, true, mesh))));
  Mesh2 small;
  auto a = small.add_vertex({0.5, 0.25, 0});
  auto b = small.add_vertex({1.5, 0.25, 0});
  auto c = small.add_vertex({0.5, -2, 0});
  small.add_face(a, c, b);
  expectSameMesh(small, vdt::readMesh2(write("f.ply", binaryPly(true, false, small))));
  std::string cut = binaryPly(false, true, mesh);
  cut.resize(cut.size() - 5);
  expectError(errorOf("cut.ply", cut), "cut.ply", "ends before");
}

TEST_F(MeshIo2, CorruptFilesThrowInputErrorNamingThem) {
  expectError(errorOf("trunc.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n"),
              "trunc.off:2:", "the header says 4 vertices but the file has only 2");
  expectError(errorOf("nofaces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
              "nofaces.off:2:", "2 faces but the file has only 1");
  expectError(errorOf("garbage.off", "\x7f"
                                     "ELF\x01\x02garbage\n"),
              "garbage.off:1:", "");
  expectError(errorOf("word.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"),
              "word.off:4:", "'zero' is not a number");
  expectError(errorOf("empty.off", ""), "empty.off", "empty");
  expectError(errorOf("extra.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n"),
              "extra.off:7:", "after the last face");
  expectError(errorOf("bin.off", "OFF BINARY\n"), "bin.off:1:", "binary OFF");
  expectError(errorOf("x.obj", "v 0 0 0\nv 1 0 0\nv 0 1\nf 1 2 3\n"), "x.obj:3:", "'v x y z'");
  expectError(errorOf("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "zero.obj:4:", "start at 1");
  expectError(errorOf("x.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                               "0 0\n1 0\n0 1\n3 0 1\n"),
              "x.ply:12:", "ends before");
  expectError(errorOf("nohead.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "nohead.ply", "end_header");
  expectError(errorOf("notply.ply", "OFF\n"), "notply.ply:1:", "not a PLY file");
  expectError(errorOf("type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty real x\nend_header\n"),
              "type.ply:4:", "'real' is not a PLY property type");
}

TEST_F(MeshIo2, MissingFileAndUnknownExtension) {
  const std::string missing = (dir_ / "missing.off").string();
  try {
    vdt::readMesh2(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open " + missing + ": No such file or directory");
  }
  expectError(errorOf("m.stl", "solid x\n"), "m.stl", ".off, .obj, .ply");
}

TEST_F(MeshIo2, RejectsWhatAMesh2CannotHold) {
  expectError(errorOf("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"),
              "quad.off:7:", "a face with 4 vertices; only triangle meshes are supported");
  expectError(errorOf("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"),
              "quad.obj:5:", "4 vertices");
  expectError(errorOf("z.off", "OFF\n3 1 0\n0 0 0\n1 0 0.5\n0 1 0\n3 0 1 2\n"),
              "z.off:4:", "3D meshes are not supported by readMesh2");
  expectError(errorOf("z.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                               "end_header\n0 0 0\n1 0 0\n0 1 1\n3 0 1 2\n"),
              "z.ply:12:", "3D meshes are not supported by readMesh2");
  expectError(errorOf("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "points.off", "no triangles");
  expectError(errorOf("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
              "range.off:6:", "refers to vertex 3");
  expectError(errorOf("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"),
              "range.obj:4:", "refers to vertex -1");
  expectError(errorOf("twice.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"),
              "twice.off:6:", "same vertex twice");
  expectError(errorOf("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
              "nan.obj:2:", "not a finite number");
}

TEST_F(MeshIo2, NonManifoldFaceIsRejectedQuietly) {
  // Three triangles on the edge 0-1.
  const std::string text = "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n1 1 0\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  const bool wasEnabled = omerr().is_enabled();
  ::testing::internal::CaptureStderr();
  const std::string message = errorOf("nm.off", text);
  const std::string stderrText = ::testing::internal::GetCapturedStderr();
  expectError(message, "nm.off:10:", "non-manifold");
  EXPECT_EQ(stderrText, "");                   // OpenMesh's own "complex edge" chatter is silenced
  EXPECT_EQ(omerr().is_enabled(), wasEnabled); // and its stream restored
}

TEST_F(MeshIo2, FailedWriteLeavesTheExistingFileIntact) {
  const std::string path = (dir_ / "keep.off").string();
  const std::string old = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  write("keep.off", old);

  // A write that fails part-way (the file size limit fails like a full disk).
  Mesh2 big;
  for (int i = 0; i < 2000; ++i)
    big.add_vertex({i / 3.0, i / 7.0, 0});
  for (int i = 0; i + 2 < 2000; i += 3)
    big.add_face(Mesh2::VertexHandle(i), Mesh2::VertexHandle(i + 1), Mesh2::VertexHandle(i + 2));
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto previous = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    vdt::writeMesh2(path, big);
  } catch (const InputError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  expectError(message, "cannot write " + path, "File too large");
  EXPECT_EQ(slurp(path), old);
  EXPECT_EQ(listing(), std::set<std::string>{"keep.off"});

  // A mesh that cannot be written faithfully.
  Mesh2 bad = sampleMesh();
  bad.set_point(Mesh2::VertexHandle(2), {std::numeric_limits<double>::quiet_NaN(), 0, 0});
  EXPECT_THROW(vdt::writeMesh2(path, bad), InputError);
  EXPECT_THROW(vdt::writeMesh2((dir_ / "keep.stl").string(), sampleMesh()), InputError);
  EXPECT_THROW(vdt::writeMesh2((dir_ / "no" / "x.off").string(), sampleMesh()), InputError);
  EXPECT_EQ(slurp(path), old);
  EXPECT_EQ(listing(), std::set<std::string>{"keep.off"});
}

} // namespace

namespace {

int orientationOf(const Mesh2& m, Mesh2::FaceHandle f) {
  std::vector<glm::dvec2> p;
  for (auto v : m.fv_range(f))
    p.push_back(vdt::pos2(m, v));
  return vdt::predicates::orient2d(p[0], p[1], p[2]);
}

} // namespace

TEST_F(MeshIo2, ClockwiseFilesReadCounterClockwiseWithTheirVertexOrder) {
  // The unit square as two clockwise triangles after a degenerate one on
  // its edge, which does not decide but is reversed with the others (it
  // shares their edges).
  const std::string cw = "OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n3 0 1 4\n3 0 2 1\n3 0 3 2\n";
  const Mesh2 m = vdt::readMesh2(write("cw.off", cw));
  ASSERT_EQ(m.n_faces(), 3u);
  EXPECT_EQ(orientationOf(m, Mesh2::FaceHandle(0)), 0);
  EXPECT_EQ(orientationOf(m, Mesh2::FaceHandle(1)), 1);
  EXPECT_EQ(orientationOf(m, Mesh2::FaceHandle(2)), 1);
  EXPECT_EQ(faceSet(m), (std::set<Triple>{{0, 4, 1}, {0, 1, 2}, {0, 2, 3}}));
  // A counter-clockwise file is kept as it is.
  const Mesh2 ccw =
      vdt::readMesh2(write("ccw.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"));
  EXPECT_EQ(faceSet(ccw), (std::set<Triple>{{0, 1, 2}, {0, 2, 3}}));
}

TEST_F(MeshIo2, MixedOrientationsAreRefusedNamingBothTriangles) {
  // Two triangles that share no edge, so only the orientation test sees it.
  const std::string mixed = "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 5 4\n";
  expectError(errorOf("mixed.off", mixed), "mixed.off:10: triangle 1 is clockwise",
              "first triangle, 0 at " + (dir_ / "mixed.off").string() + ":9, is counter-clockwise");
}
