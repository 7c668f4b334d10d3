#pragma once
/// @file obj_reader.h
/// @brief The geometry of Wavefront OBJ files: vertices and faces, nothing else.

#include "core/objects/triangle_mesh.h"

#include <istream>
#include <string>

namespace gaze::camera_sim {

/// @brief Reads `v x y z [w]` and `f a b c ...` lines (indices 1-based or negative, forms `i`,
/// `i/t`, `i//n`, `i/t/n`; polygons fan-triangulated); other statements (vt, vn, o, g, usemtl, s, …)
/// are skipped. Throws std::runtime_error "<name>:<line>: <what>" for a malformed number, an index out
/// of range, a face with fewer than three corners, a non-finite coordinate, or no triangles at all.
TriangleMesh parse_obj(std::istream &in, const std::string &name);

/// @brief parse_obj() of the file `path`; throws std::runtime_error when it cannot be opened.
TriangleMesh read_obj(const std::string &path);

} // namespace gaze::camera_sim
