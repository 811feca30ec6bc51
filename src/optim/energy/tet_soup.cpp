#include "optim/energy/tet_soup.h"

#include "core/base/errors.h"
#include "optim/energy/corner_incidence.h"
#include "optim/energy/parallel_blocks.h"

#include <string>
#include <vector>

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
  // The finite tets in slot order, in parallel blocks of slots: each
  // block's count, then each block's tets from where the counts before it
  // end.
  const IndexBlocks blocks(complex.tetSlots(), 65536, 8);
  std::vector<std::size_t> offset(blocks.count + 1, 0);
  blocks.forEach([&](std::size_t b) {
    std::size_t finite = 0; // counted here, not in offset: its entries share a cache line
    for (std::size_t t = blocks.begin(b); t < blocks.end(b); ++t)
      finite += complex.isFinite(static_cast<TetId>(t)) ? 1 : 0;
    offset[b + 1] = finite;
  });
  for (std::size_t b = 0; b < blocks.count; ++b)
    offset[b + 1] += offset[b];
  tets.resize(offset[blocks.count]);
  slots.resize(offset[blocks.count]);
  blocks.forEach([&](std::size_t b) {
    std::size_t at = offset[b];
    for (std::size_t t = blocks.begin(b); t < blocks.end(b); ++t)
      if (complex.isFinite(static_cast<TetId>(t))) {
        tets[at] = complex.tetVertices(static_cast<TetId>(t));
        slots[at++] = static_cast<std::uint32_t>(t);
      }
  });
  buildIncidence(complex.vertexCount());
}

void TetSoup::buildIncidence(std::size_t vertexCount) {
  if (tets.size() > (std::size_t{1} << 30))
    throw InputError(std::to_string(tets.size()) + " tets: more than the 2^30 this build supports");
  buildCornerIncidence<4>(vertexCount, tets, incStart, incCorner);
  connectivityStamp = freshConnectivityStamp();
}

} // namespace vdt
