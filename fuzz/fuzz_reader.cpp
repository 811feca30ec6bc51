// One libFuzzer harness per reader and format, built from this file with
// VDT_FUZZ_READER (which reader) and VDT_FUZZ_EXT (the file's extension);
// fuzz/CMakeLists.txt lists them. The readers take paths, so the input is
// written to a file in a per-process folder (in /dev/shm when there is one)
// and read back. An InputError is the contract for bad input; anything else
// (a crash, another exception, a sanitizer report, a leak) is a finding.
//
// Formats with a companion file (.ele + .node, .poly + .node) take it from
// the same input: the bytes up to the first NUL are the main file, the rest
// (if there is a NUL) the .node file beside it.
#include "core/base/errors.h"
#include "core/io/gmsh_msh.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"
#include "core/io/point_io.h"
#include "core/io/poly_io.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#define VDT_FUZZ_POINTS 1
#define VDT_FUZZ_MESH2 2
#define VDT_FUZZ_MESH3 3
#define VDT_FUZZ_POLY 4
#define VDT_FUZZ_GMSH 5 // gmsh::readMsh itself, the parser both .msh readers share

#ifndef VDT_FUZZ_READER
#error "define VDT_FUZZ_READER and VDT_FUZZ_EXT"
#endif

namespace {

std::filesystem::path workDir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path base = std::filesystem::is_directory("/dev/shm")
                                     ? std::filesystem::path("/dev/shm")
                                     : std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("vdt-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    // Not at exit: libFuzzer leaves through _Exit on a finding, and the
    // folder is small; scripts/fuzz.sh removes what is left.
    return d;
  }();
  return dir;
}

void writeFile(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
    std::abort();
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path dir = workDir();
  const std::filesystem::path main = dir / ("in" VDT_FUZZ_EXT);
  const std::filesystem::path node = dir / "in.node";
  std::filesystem::remove(node);
  if constexpr (std::string_view(VDT_FUZZ_EXT) == ".ele" || std::string_view(VDT_FUZZ_EXT) == ".poly") {
    const std::size_t nul = input.find('\0');
    if (nul != std::string_view::npos) {
      writeFile(node, input.substr(nul + 1));
      input = input.substr(0, nul);
    }
  }
  writeFile(main, input);
  try {
#if VDT_FUZZ_READER == VDT_FUZZ_POINTS
    (void)vdt::readPoints(main.string());
#elif VDT_FUZZ_READER == VDT_FUZZ_MESH2
    (void)vdt::readMesh2(main.string());
#elif VDT_FUZZ_READER == VDT_FUZZ_MESH3
    (void)vdt::readMesh3(main.string());
    (void)vdt::isMesh3File(main.string());
#elif VDT_FUZZ_READER == VDT_FUZZ_POLY
    (void)vdt::readPoly(main.string());
#elif VDT_FUZZ_READER == VDT_FUZZ_GMSH
    (void)vdt::gmsh::readMsh(main.string());
#else
#error "unknown VDT_FUZZ_READER"
#endif
  } catch (const vdt::InputError&) {
    // The contract: bad input is an InputError (exit 2 in the CLI).
  }
  return 0;
}
