#pragma once
// Pieces shared by the text readers (point_io, mesh_io2, mesh_io3), so that every input
// file fails with the same wording: "FILE:LINE: message" and quoted tokens.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vdt::text {

// One read of the whole file: per-line iostreams are several times slower than
// the parsing itself at 10^6 points. Throws InputError "cannot open PATH: REASON"
// or "cannot read PATH: REASON" (a directory opens but does not read on Linux).
// A UTF-8 byte order mark at the start (Windows editors write one) is
// dropped, so that no reader sees it.
std::string readWholeFile(const std::string& path);

// Line 0 stands for "no line" (binary data, a file-wide problem): the message
// then names the file only.
[[noreturn]] void fail(const std::string& file, long line, const std::string& message);

// A token as it may appear in a message: bounded, and without control bytes
// that would garble a terminal when the input is binary.
std::string quote(std::string_view token);

// '\r' counts as blank so that CRLF files read like LF ones.
inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Windows editors put a UTF-8 byte order mark before the first line
// (readWholeFile already drops it).
std::string_view withoutByteOrderMark(std::string_view data);

std::vector<std::string_view> splitBlanks(std::string_view line);

// Hands out lines with '#' comments and surrounding blanks removed, skipping
// the ones left empty; number() is the 1-based line of the last one handed
// out, for messages.
class LineCursor {
public:
  explicit LineCursor(std::string_view data) : data_(data) {}

  bool next(std::string_view& line);
  long number() const { return number_; }

private:
  std::string_view data_;
  std::size_t pos_ = 0;
  long number_ = 0;
};

// std::from_chars: locale-independent (a German locale must not turn "1.5"
// into 1) and much faster than strtod/iostreams. A leading '+' is accepted,
// since people write it and from_chars does not. Throws "'T' is not a number"
// or "'T' is out of the range of a double"; NaN and infinities pass, for
// callers that report them with more context than the token.
double parseDouble(std::string_view token, const std::string& file, long line);

// parseDouble, and "'T' is not a finite number" for NaN and infinities.
double parseFiniteDouble(std::string_view token, const std::string& file, long line);

// The whole token as a long; nullopt otherwise, so that callers can word the
// error for their field. A leading '+' is skipped like in parseDouble, but
// unlike there a '-' after it is not rejected: "+-1" reads as -1.
std::optional<long> scanInteger(std::string_view token);

// scanInteger, or "'T' is not a whole number".
long parseInteger(std::string_view token, const std::string& file, long line);

} // namespace vdt::text
