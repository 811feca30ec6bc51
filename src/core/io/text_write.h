#pragma once
// Numbers as text for the mesh writers (mesh_io2.cpp, mesh_io3*.cpp), the
// counterpart of text_scan.h's parsing: locale-independent, and a double
// reads back to the same double.
#include <string>

namespace vdt::text {

// The shortest text that reads back to the same double ("0.1", not %.17g's
// "0.10000000000000001").
void appendNumber(std::string& out, double v);
void appendInteger(std::string& out, long long v);

} // namespace vdt::text
