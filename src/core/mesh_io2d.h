#pragma once
// 2D triangle meshes as .off, .obj, .ply through OpenMesh IO.
#include "mesh2d.h"
#include <string>

namespace vdt {

// Reads a triangle mesh; throws InputError (naming the file) when it cannot be
// read, has non-triangular faces, or has a vertex with z != 0.
Mesh2 readMesh2(const std::string& path);

// Writes atomically (see atomic_file.h); the format follows the extension.
// Throws InputError for an unknown extension or a failed write.
void writeMesh2(const Mesh2& mesh, const std::string& path);

// True for the extensions readMesh2/writeMesh2 accept (.off, .obj, .ply).
bool isMesh2Path(const std::string& path);

} // namespace vdt
