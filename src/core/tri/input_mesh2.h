#pragma once
// A 2D mesh from a file, taken as it is: its triangles are the starting
// mesh and its boundary (the outer boundary and every hole) is kept, where
// a point set gets its convex hull instead.
#include "core/tri/mesh2.h"

#include <cstddef>
#include <string>

namespace vdt {

// Makes a mesh read from `file` ready to be optimised as it is. Vertices
// used by no triangle are removed (the rest keep their order); the count is
// returned so the caller can say so. Throws InputError "FILE: triangle N
// (vertices a, b, c) ..." for the first triangle that is not positively
// oriented (exact orient2d): a flat or inverted triangle has no energy and
// no circumcircle, and no flip or move of vdt's can repair it.
std::size_t prepareInputMesh2(Mesh2& mesh, const std::string& file);

} // namespace vdt
