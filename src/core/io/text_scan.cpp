#include "core/io/text_scan.h"

#include "core/base/errors.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include <sys/stat.h>

namespace vdt::text {
namespace {

std::string reason(int err) {
  return std::error_code(err, std::generic_category()).message();
}

} // namespace

std::string readWholeFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
    throw InputError("cannot open " + path + ": " + reason(errno));
  std::string data;
  // Straight into the string when the size is known (no second copy of a
  // 50 MB file). Not fseek/ftell: on a directory ftell answers LONG_MAX.
  struct stat st {};
  if (::fstat(::fileno(f), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    data.resize(static_cast<std::size_t>(st.st_size));
    data.resize(std::fread(data.data(), 1, data.size(), f));
  }
  // Then until EOF: pipes have no size, and a file may have grown.
  char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
    data.append(buffer, n);
  int err = errno;
  bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad)
    throw InputError("cannot read " + path + ": " + reason(err));
  // Here, once, for every format: each one starts with text (binary PLY and
  // .msh too, in their headers).
  if (withoutByteOrderMark(data).size() != data.size())
    data.erase(0, 3);
  return data;
}

void fail(const std::string& file, long line, const std::string& message) {
  if (line > 0)
    throw InputError(file, line, message);
  throw InputError(file + ": " + message);
}

std::string quote(std::string_view token) {
  std::string shown(token.substr(0, 40));
  if (token.size() > 40)
    shown += "...";
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      c = '?';
  return "'" + shown + "'";
}

std::string_view withoutByteOrderMark(std::string_view data) {
  if (data.substr(0, 3) == "\xEF\xBB\xBF")
    data.remove_prefix(3);
  return data;
}

std::vector<std::string_view> splitBlanks(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && isBlank(line[i]))
      ++i;
    if (i == line.size())
      return tokens;
    std::size_t start = i;
    while (i < line.size() && !isBlank(line[i]))
      ++i;
    tokens.push_back(line.substr(start, i - start));
  }
}

bool LineCursor::next(std::string_view& line) {
  while (pos_ < data_.size()) {
    std::size_t end = data_.find('\n', pos_);
    if (end == std::string_view::npos)
      end = data_.size();
    std::string_view text = data_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++number_;
    if (std::size_t hash = text.find('#'); hash != std::string_view::npos)
      text = text.substr(0, hash);
    while (!text.empty() && isBlank(text.back()))
      text.remove_suffix(1);
    while (!text.empty() && isBlank(text.front()))
      text.remove_prefix(1);
    if (!text.empty()) {
      line = text;
      return true;
    }
  }
  return false;
}

double parseDouble(std::string_view token, const std::string& file, long line) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin != end && (*begin == '+' || *begin == '-'))
      fail(file, line, quote(token) + " is not a number");
  }
  double value = 0;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range)
    fail(file, line, quote(token) + " is out of the range of a double");
  if (ec != std::errc() || ptr != end)
    fail(file, line, quote(token) + " is not a number");
  return value;
}

double parseFiniteDouble(std::string_view token, const std::string& file, long line) {
  const double value = parseDouble(token, file, line);
  if (!std::isfinite(value))
    fail(file, line, quote(token) + " is not a finite number");
  return value;
}

std::optional<long> scanInteger(std::string_view token) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin != end && *begin == '+')
    ++begin;
  long value = 0;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || begin == end || *begin == '+')
    return std::nullopt;
  return value;
}

long parseInteger(std::string_view token, const std::string& file, long line) {
  const std::optional<long> value = scanInteger(token);
  if (!value)
    fail(file, line, quote(token) + " is not a whole number");
  return *value;
}

} // namespace vdt::text
