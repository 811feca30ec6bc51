#include "optim/energy/tet_soup.h"

#include "core/base/errors.h"
#include "optim/energy/corner_incidence.h"

#include <string>

namespace vdt {

TetSoup TetSoup::fromComplex(const TetComplex& complex) {
  TetSoup s;
  s.updateConnectivity(complex);
  return s;
}

TetSoup TetSoup::fromTets(std::size_t vertexCount, std::span<const std::array<std::uint32_t, 4>> tets) {
  TetSoup s;
  s.tets.assign(tets.begin(), tets.end());
  for (std::size_t t = 0; t < s.tets.size(); ++t)
    for (std::uint32_t v : s.tets[t])
      if (v >= vertexCount)
        throw InputError("tet " + std::to_string(t) + " refers to vertex " + std::to_string(v) + " of " +
                         std::to_string(vertexCount));
  s.buildIncidence(vertexCount);
  return s;
}

void TetSoup::updateConnectivity(const TetComplex& complex) {
  tets = complex.finiteTets();
  buildIncidence(complex.vertexCount());
}

void TetSoup::buildIncidence(std::size_t vertexCount) {
  if (tets.size() > (std::size_t{1} << 30))
    throw InputError(std::to_string(tets.size()) + " tets: more than the 2^30 this build supports");
  buildCornerIncidence<4>(vertexCount, tets, incStart, incCorner);
}

} // namespace vdt
