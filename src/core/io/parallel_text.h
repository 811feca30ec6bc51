#pragma once
// Text of many items (a mesh's vertices, its faces) formatted in parallel
// chunks and appended in order: the same text as one loop makes, in about
// half the time on two cores (turning 10^6 doubles into their shortest text
// is most of what writing a large mesh costs).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>
#include <string>
#include <vector>

namespace vdt::text {

// Appends format(s, i) for i in [0, n) to `out`, in order; format appends
// item i to s and may be called from any thread. bytesPerItem: a guess that
// sizes each chunk's text.
template <class Format>
void appendInParallel(std::string& out, std::size_t n, std::size_t bytesPerItem, const Format& format) {
  constexpr std::size_t kChunk = 32768;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<std::string> text(chunks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const auto& range) {
    for (std::size_t c = range.begin(); c != range.end(); ++c) {
      std::string& s = text[c];
      const std::size_t end = std::min(n, (c + 1) * kChunk);
      s.reserve((end - c * kChunk) * bytesPerItem);
      for (std::size_t i = c * kChunk; i < end; ++i)
        format(s, i);
    }
  });
  std::size_t size = out.size();
  for (const std::string& s : text)
    size += s.size();
  out.reserve(size);
  for (const std::string& s : text)
    out += s;
}

} // namespace vdt::text
