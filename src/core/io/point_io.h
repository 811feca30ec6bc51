#pragma once
// Reading point sets: .xyz / .txt (2 or 3 numbers a line, separated by
// spaces, tabs or commas; '#' starts a comment) and TetGen .node.
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace vdt {

struct PointSet {
  std::vector<glm::dvec3> points;
  int dim = 2; // 2 when every point has 2 coordinates or every z is 0, else 3
};

// Throws InputError naming the file and the line on any malformed input
// (non-numeric fields, a wrong number of fields, NaN/inf, mixed 2D and 3D
// lines, a .node header that disagrees with its body, an empty file).
PointSet readPoints(const std::string& path);

// Throws the InputError readPoints gives for a path whose extension is not
// a point file's, without reading it.
void requirePointPath(const std::string& path);

} // namespace vdt
