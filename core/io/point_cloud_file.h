#pragma once
/// @file point_cloud_file.h
/// @brief PCD and PLY point cloud files (the object cloud Γ, captured views): writers and validating
/// readers of our own, PCL-free. PCL 1.13's PCD loader crashes on an empty file (docs/RELIABILITY.md),
/// so files are checked here; what we write still opens in PCL and octovis/MeshLab.
/// Formats, limits and what is refused: docs/file-formats.md.

#include <gaze/types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gaze::io {

/// @brief A point cloud as stored in a file: plain arrays, no PCL types.
struct PointCloudData {
   /// @brief x y z per point, metres. NaN marks a missing point (sensor data); readers keep it.
   std::vector<float> xyz;
   /// @brief nx ny nz per point, or empty.
   std::vector<float> normals;
   /// @brief PCL's scalar curvature (surface variation λ0 / (λ0 + λ1 + λ2)) per point, or empty.
   std::vector<float> curvature;
   /// @brief Rows of an organized cloud (PCD HEIGHT); 1 for an unorganized one. Width = points / height.
   std::uint32_t height = 1;
   /// @brief Sensor origin and orientation in the cloud's frame (PCD VIEWPOINT), quaternion x y z w.
   gaze_pose_t viewpoint = {{0, 0, 0}, {0, 0, 0, 1}};

   /// @brief Number of points.
   std::size_t size() const { return xyz.size() / 3; }
};

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT, naming `what`, unless xyz holds whole points, normals and
/// curvature are empty or match it, height divides the point count and the viewpoint is a finite pose
/// with a unit quaternion. Point values may be NaN.
void check_point_cloud_data(const PointCloudData &cloud, const std::string &what);

/// @brief How a PCD body is stored.
enum class PcdEncoding {
   ascii,             ///< one point per line
   binary,            ///< packed little-endian records
   binary_compressed, ///< LZF, column-major; recognised but not read or written
};

/// @brief "ascii", "binary" or "binary_compressed".
const char *pcd_encoding_name(PcdEncoding encoding) noexcept;

/// @brief What a PCD reader found besides the cloud.
struct PcdReadResult {
   PointCloudData cloud;                    ///< x y z always; normals and curvature when the file has them
   PcdEncoding encoding = PcdEncoding::ascii; ///< the file's DATA
   std::size_t non_finite_points = 0;       ///< points with a NaN or infinite coordinate (kept in `cloud`)
   std::size_t non_finite_normals = 0;      ///< points with a non-finite normal component
   std::size_t non_finite_curvatures = 0;   ///< points with a non-finite curvature
   std::vector<std::string> skipped_fields; ///< FIELDS read past and dropped (rgb, intensity, …)
};

/// @brief Parses a PCD file held in memory; `name` is used in messages. `bytes` is borrowed for the call.
///
/// Refused with GAZE_ERROR_IO "<name>: line N: …" or "<name>: byte N: …": an empty file; header lines
/// missing (VERSION, FIELDS, SIZE, TYPE, WIDTH, HEIGHT, POINTS, DATA), unknown, repeated or out of order;
/// SIZE / TYPE / COUNT entries not matching FIELDS or invalid (x, y, z, normals and curvature must be
/// F with count 1); WIDTH × HEIGHT ≠ POINTS; a non-finite VIEWPOINT or a non-unit quaternion; data
/// shorter or longer than POINTS records (with the byte or line where it ends); a token that is not a
/// number; DATA binary_compressed ("not supported").
PcdReadResult parse_pcd(std::string_view bytes, const std::string &name);

/// @brief Reads and parses a PCD file (see parse_pcd()). Throws GAZE_ERROR_NOT_FOUND if it does not exist.
PcdReadResult load_pcd(const std::string &path);

/// @brief The PCD text of `cloud`: FIELDS x y z [normal_x normal_y normal_z] [curvature], all F 4,
/// VIEWPOINT from cloud.viewpoint, ascii or binary. Throws as check_point_cloud_data().
/// @note An empty cloud gives a header with POINTS 0 and no data, which PCL loads.
std::string format_pcd(const PointCloudData &cloud, PcdEncoding encoding);

/// @brief Writes format_pcd() to `path` atomically (temporary file, fsync, rename).
/// Throws GAZE_ERROR_INVALID_ARGUMENT for a bad cloud or binary_compressed, GAZE_ERROR_IO naming `path`.
void save_pcd(const PointCloudData &cloud, const std::string &path, PcdEncoding encoding = PcdEncoding::binary);

/// @brief How a PLY body is stored.
enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

/// @brief "ascii", "binary_little_endian" or "binary_big_endian".
const char *ply_format_name(PlyFormat format) noexcept;

/// @brief What a PLY reader found besides the vertices.
struct PlyReadResult {
   PointCloudData cloud;                        ///< vertex x y z; nx ny nz and curvature when present
   PlyFormat format = PlyFormat::ascii;         ///< the file's format line
   std::vector<std::uint32_t> triangles;        ///< 3 vertex indices per triangle; polygons fan-triangulated
   std::size_t face_count = 0;                  ///< faces in the file
   std::size_t non_finite_points = 0;           ///< vertices with a non-finite coordinate (kept)
   std::size_t non_finite_normals = 0;          ///< vertices with a non-finite normal component
   std::vector<std::string> skipped_properties; ///< vertex and face properties read past and dropped
   std::vector<std::string> skipped_elements;   ///< elements other than vertex and face, read past
};

/// @brief Parses a PLY file held in memory; `name` is used in messages. `bytes` is borrowed for the call.
///
/// Refused with GAZE_ERROR_IO "<name>: line N: …" or "<name>: byte N: …": a first line other than "ply";
/// a format other than ascii / binary_little_endian / binary_big_endian 1.0; unknown header lines or
/// property types; no vertex element or no x, y, z; element counts that the data does not hold
/// (truncated at byte N / line N) or data left over; list lengths or values that are not numbers or out of
/// their type's range; faces with fewer than 3 vertices or an index outside [0, vertex count).
/// A "comment VIEWPOINT tx ty tz qw qx qy qz" line (as save_ply() writes) sets cloud.viewpoint.
PlyReadResult parse_ply(std::string_view bytes, const std::string &name);

/// @brief Reads and parses a PLY file (see parse_ply()). Throws GAZE_ERROR_NOT_FOUND if it does not exist.
PlyReadResult load_ply(const std::string &path);

/// @brief The PLY text of `cloud`: element vertex with float x y z [nx ny nz] [curvature] and the
/// viewpoint as a comment line. Throws as check_point_cloud_data().
std::string format_ply(const PointCloudData &cloud, PlyFormat format);

/// @brief Writes format_ply() to `path` atomically. Throws as format_ply() and GAZE_ERROR_IO naming `path`.
void save_ply(const PointCloudData &cloud, const std::string &path,
              PlyFormat format = PlyFormat::binary_little_endian);

} // namespace gaze::io
