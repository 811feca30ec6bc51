#pragma once
// A planar straight-line graph: points, segments between them that a
// triangulation must contain, and hole points (Triangle's .poly). The domain
// is what the segments enclose, less the regions that contain a hole point.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <string>
#include <vector>

namespace vdt {

struct Pslg {
  std::vector<glm::dvec2> points;
  std::vector<std::array<std::uint32_t, 2>> segments; // 0-based indices into points
  std::vector<glm::dvec2> holes;

  // Where it came from, so that errors found while triangulating (crossing
  // segments) name the file, the line and the numbers its author wrote.
  // Empty / 0 for a PSLG built in code.
  std::string source;
  std::vector<long> segmentLine; // line of each segment in source; empty if unknown
  std::uint32_t pointBase = 0;   // the file's number of points[0] (Triangle allows 0 or 1)
  std::uint32_t segmentBase = 0; // the file's number of segments[0]
  std::vector<long> holeLine;    // line of each hole in source; empty if unknown
  std::uint32_t holeBase = 0;    // the file's number of holes[0]
};

} // namespace vdt
