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
  s.slots.resize(s.tets.size());
  for (std::size_t t = 0; t < s.slots.size(); ++t)
    s.slots[t] = static_cast<std::uint32_t>(t);
  for (std::size_t t = 0; t < s.tets.size(); ++t)
    for (std::uint32_t v : s.tets[t])
      if (v >= vertexCount)
        throw InputError("tet " + std::to_string(t) + " refers to vertex " + std::to_string(v) + " of " +
                         std::to_string(vertexCount));
  s.buildIncidence(vertexCount);
  return s;
}

void TetSoup::updateConnectivity(const TetComplex& complex) {
  if (complex.tetSlots() > (std::size_t{1} << 32))
    throw InputError(std::to_string(complex.tetSlots()) +
                     " tet slots: more than the 2^32 this build supports");
  tets.clear();
  slots.clear();
  for (TetId t = 0; t < complex.tetSlots(); ++t)
    if (complex.isFinite(t)) {
      tets.push_back(complex.tetVertices(t));
      slots.push_back(static_cast<std::uint32_t>(t));
    }
  buildIncidence(complex.vertexCount());
}

void TetSoup::buildIncidence(std::size_t vertexCount) {
  if (tets.size() > (std::size_t{1} << 30))
    throw InputError(std::to_string(tets.size()) + " tets: more than the 2^30 this build supports");
  buildCornerIncidence<4>(vertexCount, tets, incStart, incCorner);
  connectivityStamp = freshConnectivityStamp();
}

} // namespace vdt
