#pragma once
// Reading Triangle's .poly: a planar straight-line graph (points, segments,
// holes) for the constrained Delaunay triangulation (cdt2.h).
#include "core/tri/pslg.h"

#include <string>

namespace vdt {

// ".poly" in any case.
bool isPolyPath(const std::string& path);

// Triangle's format, section after section, '#' comments and blank lines
// anywhere:
//   <#points> <dimension = 2> <#attributes> <#boundary markers (0 or 1)>
//   <point #> <x> <y> [attributes] [boundary marker]        (#points lines)
//   <#segments> <#boundary markers (0 or 1)>
//   <segment #> <endpoint> <endpoint> [boundary marker]     (#segments lines)
//   <#holes>
//   <hole #> <x> <y>                                        (#holes lines)
//   [<#regions>, then <region #> <x> <y> <attribute> [<maximum area>] lines]
// Missing header fields take Triangle's defaults (dimension 2, no
// attributes, no markers). #points = 0 means the points are in the .node
// file of the same name (same layout as the point section). Points,
// segments and holes are numbered consecutively from 0 or 1, as the first of
// each section says, and segments refer to points by the points' numbers.
// Attributes, markers and regions are checked and dropped: vdt neither
// refines nor labels. Throws InputError "FILE:LINE: ..." on any malformed
// line: a wrong number of fields, a field that is not a (finite) number,
// numbering that skips, an endpoint that is no point's number, a segment
// from a point to itself, a file that ends before a header's count is
// reached, or anything after the last section.
Pslg readPoly(const std::string& path);

} // namespace vdt
