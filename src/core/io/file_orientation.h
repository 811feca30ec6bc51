#pragma once
// The orientation a mesh file holds its simplices in, worded once for the
// 2D and the 3D readers: a file may hold them either way round, all the
// same; the first simplex that is not flat decides, and one that disagrees
// is an InputError naming both.
#include "core/base/errors.h"

#include <cstddef>
#include <string>

namespace vdt {

// The sign (+1, -1; 0 when all are flat) of `count` simplices whose signs
// sign(k) gives. Throws InputError "WHERE: ELEMENT N is WORDS(s) but the
// file's first ELEMENT, N0 at WHERE0, is WORDS(s0); a mesh's ELEMENTS must
// all have one orientation", N counted from `base`.
template <class Sign, class Where, class Words>
int fileOrientation(std::size_t count, Sign&& sign, Where&& where, const char* element, const char* elements,
                    std::size_t base, Words&& words) {
  int first = 0;
  std::size_t firstAt = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const int s = sign(k);
    if (s == 0)
      continue;
    if (first == 0) {
      first = s;
      firstAt = k;
    } else if (s != first) {
      throw InputError(std::string(where(k)) + ": " + element + " " + std::to_string(k + base) + " " +
                       words(s) + " but the file's first " + element + ", " + std::to_string(firstAt + base) +
                       " at " + where(firstAt) + ", " + words(first) + "; a mesh's " + elements +
                       " must all have one orientation");
    }
  }
  return first;
}

} // namespace vdt
