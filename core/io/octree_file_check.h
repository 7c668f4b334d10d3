#pragma once
/// @file octree_file_check.h
/// @brief OctoMap files for the occupancy map Λ: a bounded, non-recursive validator for `.bt` and `.ot`,
/// loaders that hand OctoMap only bytes the validator accepted, and atomic writers.
///
/// OctoMap's own readers recurse without a depth limit (a crafted `.bt` overflows the stack) and fill
/// the tree with garbage from a truncated file (docs/RELIABILITY.md), so every byte is checked here
/// first. Formats, limits and what is refused: docs/file-formats.md.

#include <octomap/OcTree.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace gaze::io {

/// @brief The two OctoMap file formats.
enum class OctreeFileFormat {
   binary, ///< `.bt`: "# Octomap OcTree binary file"; 2 bits per child (free, occupied, inner); lossy
   full,   ///< `.ot`: "# Octomap OcTree file"; per node a float log-odds and a child bitmask; lossless
};

/// @brief "binary (.bt)" or "full (.ot)".
const char *octree_file_format_name(OctreeFileFormat format) noexcept;

/// @brief Depth of OctoMap's finest voxels; the root is depth 0. A node at this depth has no children.
constexpr unsigned kOctreeMaxDepth = 16;

/// @brief Limits for check_octree_bytes().
struct OctreeFileCheckRequest {
   /// @brief Most nodes a file may hold (default 2^28, about 10 GB as an OcTree); a larger file is
   /// refused before OctoMap allocates anything.
   std::uint64_t max_nodes = std::uint64_t(1) << 28;
};

/// @brief What the validator found in a well-formed file.
struct OctreeFileCheckResult {
   OctreeFileFormat format = OctreeFileFormat::full; ///< the format checked
   double resolution = 0;                            ///< "res": voxel edge length at depth 16, metres
   std::uint64_t node_count = 0;                     ///< nodes in the tree, equal to the header's "size"
   std::uint64_t leaf_count = 0;                     ///< nodes without children
   std::uint64_t occupied_leaf_count = 0;            ///< `.bt` only: leaves coded occupied
   unsigned max_depth = 0;                           ///< depth of the deepest node (root = 0)
   std::size_t data_offset = 0;                      ///< first byte of the node data (after "data\n")
   std::size_t data_size = 0;                        ///< bytes of node data; the file ends right after them
};

/// @brief Validates an OctoMap file held in memory, without recursion (an explicit stack of at most
/// kOctreeMaxDepth frames) and with a bounds check before every read.
///
/// Checks: the magic line of `format`; a header of comment lines and exactly one each of "id OcTree",
/// "size N", "res R" (finite, > 0), then "data"; the node stream: no child below depth 16, no inner node
/// without children, finite log-odds (`.ot`), at most `request.max_nodes` nodes, the data ending exactly
/// where the tree ends, and the node count equal to "size".
/// @return the header values and counts. `bytes` is borrowed for the call.
/// @note Throws GAZE_ERROR_IO "<name>: byte N: …" or "<name>: line N: …" at the first problem.
OctreeFileCheckResult check_octree_bytes(std::string_view bytes, OctreeFileFormat format, const std::string &name,
                                         const OctreeFileCheckRequest &request = {});

/// @brief Reads `path` and runs check_octree_bytes() on it.
/// @note Throws GAZE_ERROR_NOT_FOUND when the file does not exist, GAZE_ERROR_IO otherwise.
OctreeFileCheckResult check_octree_file(const std::string &path, OctreeFileFormat format,
                                        const OctreeFileCheckRequest &request = {});

/// @brief Validates `bytes` (check_octree_bytes()) and only then lets OctoMap parse the same bytes into a
/// new tree; nothing is returned on any failure. `name` is used in messages; `bytes` is borrowed.
/// @return a new tree the caller owns. Throws as check_octree_bytes().
std::unique_ptr<octomap::OcTree> parse_octree(std::string_view bytes, OctreeFileFormat format, const std::string &name,
                                              const OctreeFileCheckRequest &request = {});

/// @brief Loads a full `.ot` checkpoint: every node and its log-odds exactly as saved.
///
/// The file is read once, validated, and only then parsed by OctoMap from the same bytes; on any failure
/// nothing is returned. The tree's sensor model and clamping thresholds are OctoMap's defaults (a `.ot`
/// does not store them); the resolution is the header's.
/// @return a new tree the caller owns. Throws as check_octree_file().
std::unique_ptr<octomap::OcTree> load_octree_ot(const std::string &path, const OctreeFileCheckRequest &request = {});

/// @brief Loads a `.bt` view file: leaves get the clamping bounds (free or occupied), inner nodes the
/// maximum of their children, as OctoMap's readBinary does. Validated first, as load_octree_ot().
/// @return a new tree the caller owns. Throws as check_octree_file().
std::unique_ptr<octomap::OcTree> load_octree_bt(const std::string &path, const OctreeFileCheckRequest &request = {});

/// @brief Writes the checkpoint `.ot` of `tree` (all nodes, float log-odds; the tree is not changed)
/// atomically: an interrupted write leaves any previous file at `path` intact.
/// @note The header is the one AbstractOcTree::write produces, except that "res" is written with the
/// shortest digits that read back exactly (OctoMap's stream default keeps 6 significant digits).
/// Throws GAZE_ERROR_IO naming `path`.
void save_octree_ot(const octomap::OcTree &tree, const std::string &path);

/// @brief Writes a `.bt` for viewing (octovis), as writeBinaryConst() does: the tree is neither
/// converted to maximum likelihood nor pruned. Atomic, like save_octree_ot().
/// @note `.bt` is lossy: it keeps only free / occupied per leaf. Use save_octree_ot() for checkpoints.
void save_octree_bt(const octomap::OcTree &tree, const std::string &path);

} // namespace gaze::io
