#include "core/tet/tet_groups.h"

#include "core/tet/tet_numbering.h"

#include <algorithm>
#include <array>
#include <vector>

namespace vdt {

std::size_t carryGroups(const TetMesh& file, TetMesh& mesh) {
  mesh.names = file.names;
  if (mesh.region.size() != mesh.tets.size() && !file.region.empty())
    mesh.region.assign(mesh.tets.size(), file.region.front());
  using Face = std::array<std::uint32_t, 3>;
  std::vector<Face> faces;
  faces.reserve(4 * mesh.tets.size());
  for (const auto& t : mesh.tets)
    for (const auto& f : kFaceVertex) {
      Face k{t[static_cast<std::size_t>(f[0])], t[static_cast<std::size_t>(f[1])],
             t[static_cast<std::size_t>(f[2])]};
      std::sort(k.begin(), k.end());
      faces.push_back(k);
    }
  std::sort(faces.begin(), faces.end());
  mesh.faces.clear();
  mesh.faceTag.clear();
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < file.faces.size(); ++i) {
    Face k = file.faces[i];
    std::sort(k.begin(), k.end());
    if (std::binary_search(faces.begin(), faces.end(), k)) {
      mesh.faces.push_back(file.faces[i]);
      mesh.faceTag.push_back(i < file.faceTag.size() ? file.faceTag[i] : 0);
    } else {
      ++dropped;
    }
  }
  return dropped;
}

} // namespace vdt
