#pragma once
// Counters of the QuickHull construction beyond Delaunay3Stats, for tests
// and the timing figures (visibility tests per point).
#include "core/tet/delaunay3_quickhull.h"

#include <cstddef>

namespace vdt {

struct QuickHullCounters {
  std::size_t visibilityTests = 0; // exact facet-visibility tests, in total
  std::size_t partitionTests = 0;  // of those, spent assigning points to outside sets
  std::size_t walkOrientTests = 0; // orient3d calls guiding the partition (not counted above)
  std::size_t reassignments = 0;   // points moved to a new facet after theirs was deleted
  std::size_t processedPoints = 0; // farthest points added to the hull (initial simplex excluded)
  std::size_t facetsCreated = 0;   // tets allocated, ghosts included
  std::size_t largestVisibleSet = 0;
  // Points that saw no new facet after their facet was deleted and were
  // found by scanning every facet. QuickHull's partition lemma says this
  // never happens; a nonzero count means a predicate inconsistency.
  std::size_t fallbackScans = 0;
};

// quickhullDelaunay3, also reporting its counters.
TetComplex quickhullDelaunay3(std::span<const glm::dvec3> points, Delaunay3Stats* stats,
                              QuickHullCounters* counters);

} // namespace vdt
