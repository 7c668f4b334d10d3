#pragma once
/// @file mesh_file.h
/// @brief Triangle meshes from OBJ, STL (binary and ASCII) and PLY files, validated; OBJ and binary
/// STL writers. PLY is read through core/io (parse_ply), which reads faces but writes only vertices,
/// so meshes get their own PLY writer here (ASCII, vertices and faces).
///
/// What every reader refuses with GAZE_ERROR_IO "<name>: line N: …" (text) or "<name>: byte N: …"
/// (binary): an empty file, a non-finite vertex coordinate, a face index outside the vertices, a
/// face with fewer than 3 vertices, a truncated or overlong binary STL, malformed keywords and
/// numbers, and a file with no (non-degenerate) triangle. PLY errors come from core/io's parser with
/// its line or byte; a non-finite PLY vertex is named by its index. A missing file is
/// GAZE_ERROR_NOT_FOUND. Degenerate triangles (a repeated index, zero area) are dropped and counted.
/// Units are whatever the file holds; gaze expects metres.

#include "core/objects/triangle_mesh.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace gaze {

/// @brief What a mesh reader found besides the mesh.
struct MeshReadReport {
   std::string format;                 ///< "obj", "stl-binary", "stl-ascii", "ply-ascii", "ply-binary_little_endian", …
   size_t faces = 0;                   ///< faces (polygons, STL facets) in the file
   size_t degenerate_triangles = 0;    ///< dropped: a repeated vertex index or zero area
   size_t skipped_lines = 0;           ///< OBJ: lines other than v and f (vt, vn, o, g, s, usemtl, …)
   size_t merged_vertices = 0;         ///< STL: corners merged into a shared vertex (same coordinates)
};

/// @brief A mesh and its report.
struct MeshReadResult {
   TriangleMesh mesh;
   MeshReadReport report;
};

/// @brief Parses Wavefront OBJ held in memory: `v x y z [w]` and `f i[/t][/n] …` lines (polygons
/// fan-triangulated, 1-based or negative relative indices, referring to vertices defined before the
/// face); every other line is skipped and counted. `name` is used in messages.
MeshReadResult parse_obj(std::string_view bytes, const std::string &name);

/// @brief Parses STL held in memory, binary (80-byte header, count, 50 bytes per triangle) or ASCII
/// (`solid … facet normal … outer loop … vertex … endloop endfacet … endsolid`). It is ASCII when it
/// starts with "solid", holds no NUL byte and its size is not that of the binary file its header
/// would describe. Corners with the same coordinates become one vertex.
MeshReadResult parse_stl(std::string_view bytes, const std::string &name);

/// @brief Parses a PLY mesh held in memory with core/io's parse_ply (faces fan-triangulated).
MeshReadResult parse_ply_mesh(std::string_view bytes, const std::string &name);

/// @brief Reads `path` and parses it by its extension: .obj, .stl, .ply (any case).
/// @throws Error GAZE_ERROR_NOT_FOUND when it does not exist, GAZE_ERROR_INVALID_ARGUMENT for
/// another extension, GAZE_ERROR_IO as the parsers.
MeshReadResult load_mesh(const std::string &path);

/// @brief OBJ text: a comment line, `v` lines (shortest round-trip floats), `f` lines (1-based).
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT for a mesh that fails check_mesh().
std::string format_obj(const TriangleMesh &mesh);

/// @brief Writes format_obj() to `path` atomically. Throws as format_obj() and GAZE_ERROR_IO naming `path`.
void save_obj(const TriangleMesh &mesh, const std::string &path);

/// @brief Binary STL bytes: an 80-byte header (not starting with "solid"), the count, each triangle's
/// unit normal (zero if degenerate) and corners. @throws Error as format_obj().
std::string format_stl(const TriangleMesh &mesh);

/// @brief Writes format_stl() to `path` atomically. Throws as format_stl() and GAZE_ERROR_IO naming `path`.
void save_stl(const TriangleMesh &mesh, const std::string &path);

/// @brief ASCII PLY 1.0: `vertex` (float x y z) and `face` (uchar count, uint indices) elements,
/// readable by parse_ply_mesh(), MeshLab and Blender. @throws Error as format_obj().
std::string format_ply_mesh(const TriangleMesh &mesh);

/// @brief Writes format_ply_mesh() to `path` atomically. Throws as format_ply_mesh() and GAZE_ERROR_IO.
void save_ply_mesh(const TriangleMesh &mesh, const std::string &path);

/// @brief Writes `mesh` as OBJ, STL or PLY by the extension of `path` (case-insensitive).
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT naming `path` for another extension, else as the writer.
void save_mesh(const TriangleMesh &mesh, const std::string &path);

} // namespace gaze
