#pragma once
// Reading a Validation (validate2, validate3) in tests: its problems as one
// failure message, and whether a problem names what a test broke.
#include "core/base/validation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace vdt::testing {

// Every listed problem, one a line.
inline std::string allProblems(const Validation& v) {
  std::string s;
  for (const auto& p : v.problems)
    s += p + "\n";
  return s;
}

// Does a listed problem contain `words`?
inline bool mentions(const Validation& v, const std::string& words) {
  return std::any_of(v.problems.begin(), v.problems.end(),
                     [&](const std::string& p) { return p.find(words) != std::string::npos; });
}

// Failure unless the check failed with a problem containing `words`; the
// message lists the problems found.
inline ::testing::AssertionResult catches(const Validation& v, const std::string& words) {
  if (v.ok)
    return ::testing::AssertionFailure() << "passed, expected a problem naming \"" << words << "\"";
  if (!mentions(v, words))
    return ::testing::AssertionFailure() << "no problem names \"" << words << "\":\n" << allProblems(v);
  return ::testing::AssertionSuccess();
}

// Success, or a failure listing the problems.
inline ::testing::AssertionResult passes(const Validation& v) {
  if (v.ok)
    return ::testing::AssertionSuccess();
  auto f = ::testing::AssertionFailure();
  for (const auto& p : v.problems)
    f << p << "; ";
  return f;
}

} // namespace vdt::testing
