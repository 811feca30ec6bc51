#pragma once
// What each measure the panels show is, in one sentence: the tooltip of a
// statistics row or an inspector column carries it, so a student can hover
// over "energy ratio" or "phi" and read what it means. One table for both
// dimensions and every panel, keyed by the label the panel shows.
#include <string_view>

namespace vdt::ui {

// The sentence for a row label or column header (leading blanks ignored),
// or null when the label needs none.
const char* measureTip(std::string_view label);

} // namespace vdt::ui
