#pragma once
// How writeMesh2/writeMesh3 write a Gmsh .msh file (gmsh_msh.h); other
// formats ignore it. Gmsh 4.1 ASCII is what Gmsh itself writes by default;
// 2.2 is for older tools (FEniCS' dolfin-convert, many solvers' importers).
namespace vdt {

struct MshOptions {
  enum class Version { V41, V22 };
  Version version = Version::V41;
  // Native little-endian binary, as Gmsh writes it (Mesh.Binary=1).
  bool binary = false;
};

} // namespace vdt
