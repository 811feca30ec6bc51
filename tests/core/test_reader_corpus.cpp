// Every file of the hostile-input corpus (tests/data/corpus/FORMAT/, which
// the fuzzers' findings join: fuzz/, scripts/fuzz.sh) read by the readers of
// its extension: each gives a result or an InputError, never another
// exception; under ASan + UBSan (CI: scripts/sanitize.sh) never a memory
// error or undefined behaviour either. What each file must say is checked
// by the test named after its case (test_reliability.cpp, test_mesh_io*.cpp).
#include "core/base/errors.h"
#include "core/io/gmsh_msh.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"
#include "core/io/point_io.h"
#include "core/io/poly_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Reader = std::function<void(const std::string&)>;

// The readers a file of this extension reaches (lower case), as the CLI
// picks them; empty for a file no reader takes (.stl).
std::vector<Reader> readersFor(const std::string& ext) {
  if (ext == ".xyz" || ext == ".txt" || ext == ".node")
    return {[](const std::string& p) { (void)vdt::readPoints(p); }};
  if (ext == ".off" || ext == ".obj" || ext == ".ply")
    return {[](const std::string& p) { (void)vdt::readMesh2(p); }};
  if (ext == ".mesh" || ext == ".ele")
    return {[](const std::string& p) { (void)vdt::readMesh3(p); }};
  if (ext == ".poly")
    return {[](const std::string& p) { (void)vdt::readPoly(p); }};
  if (ext == ".msh")
    return {[](const std::string& p) { (void)vdt::gmsh::readMsh(p); },
            [](const std::string& p) { (void)vdt::readMesh2(p); },
            [](const std::string& p) { (void)vdt::readMesh3(p); },
            [](const std::string& p) { (void)vdt::isMesh3File(p); }};
  return {};
}

TEST(ReaderCorpus, EveryFileReadsOrIsAnInputError) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(std::string(VDT_TEST_DATA) + "/corpus"))
    if (entry.is_regular_file())
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  int reads = 0;
  for (const fs::path& file : files) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const Reader& read : readersFor(ext)) {
      ++reads;
      try {
        read(file.string());
      } catch (const vdt::InputError&) {
        // the contract for bad input
      } catch (const std::exception& e) {
        ADD_FAILURE() << file << ": not an InputError: " << e.what();
      }
    }
  }
  EXPECT_GE(reads, 30) << "the corpus is missing";
}

} // namespace
