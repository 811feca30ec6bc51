#include "core/io/text_write.h"

#include <charconv>

namespace vdt::text {

void appendNumber(std::string& out, double v) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

void appendInteger(std::string& out, long long v) {
  char buffer[24];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

} // namespace vdt::text
