#include "core/io/octree_file_check.h"

#include "core/common/error.h"
#include "core/io/io_detail.h"

#include <array>
#include <cmath>
#include <istream>
#include <limits>
#include <streambuf>

namespace gaze::io {

namespace {

using detail::fail_at_byte;
using detail::fail_at_line;

constexpr std::string_view kFullMagic = "# Octomap OcTree file";
constexpr std::string_view kBinaryMagic = "# Octomap OcTree binary file";

std::string_view magic_of(OctreeFileFormat format) {
   return format == OctreeFileFormat::full ? kFullMagic : kBinaryMagic;
}

bool starts_with(std::string_view text, std::string_view prefix) {
   return text.size() >= prefix.size() && text.compare(0, prefix.size(), prefix) == 0;
}

struct Header {
   double resolution = 0;
   std::uint64_t size = 0;
   std::uint64_t size_line = 0;
   std::size_t data_offset = 0;
};

Header parse_header(std::string_view bytes, OctreeFileFormat format, const std::string &name,
                    const OctreeFileCheckRequest &request) {
   if (bytes.empty()) fail_at_byte(name, 0, "the file is empty (0 bytes), expected an OctoMap header");
   detail::LineReader lines(bytes);
   detail::Line line;
   lines.next(line);
   const std::string_view magic = magic_of(format);
   if (!starts_with(line.text, magic)) {
      if (format == OctreeFileFormat::binary && starts_with(line.text, kFullMagic))
         fail_at_line(name, 1, "this is a full .ot octree file, not a binary .bt file; load it with load_octree_ot");
      if (format == OctreeFileFormat::full && starts_with(line.text, kBinaryMagic))
         fail_at_line(name, 1, "this is a binary .bt octree file, not a full .ot file; load it with load_octree_bt");
      if (format == OctreeFileFormat::binary && bytes.size() >= 4 && bytes.compare(0, 4, std::string_view("\3\0\0\0", 4)) == 0)
         fail_at_byte(name, 0, "legacy binary .bt without a text header; convert it with OctoMap's convert_octree");
      fail_at_line(name, 1, "does not start with \"" + std::string(magic) + "\" (found " + detail::quoted(line.text) + ")");
   }

   Header header;
   bool have_id = false, have_size = false, have_res = false;
   std::uint64_t id_line = 0, res_line = 0;
   while (lines.next(line)) {
      const std::string_view text = detail::trim(line.text);
      if (text.empty() || text[0] == '#') continue;
      const std::vector<std::string_view> words = detail::split_words(text);
      const std::string_view keyword = words[0];
      const auto expect_one_value = [&] {
         if (words.size() != 2)
            fail_at_line(name, line.number, "'" + std::string(keyword) + "' needs exactly one value, found " +
                                               std::to_string(words.size() - 1));
      };
      const auto refuse_duplicate = [&](bool seen, std::uint64_t first) {
         if (seen)
            fail_at_line(name, line.number, "second '" + std::string(keyword) + "' line (the first is line " +
                                               std::to_string(first) + ")");
      };
      if (keyword == "data") {
         if (words.size() != 1) fail_at_line(name, line.number, "'data' must be alone on its line");
         if (!line.terminated) fail_at_byte(name, bytes.size(), "the file ends inside the 'data' line (truncated)");
         if (!have_id) fail_at_line(name, line.number, "the header has no 'id' line before 'data'");
         if (!have_size) fail_at_line(name, line.number, "the header has no 'size' line before 'data'");
         if (!have_res) fail_at_line(name, line.number, "the header has no 'res' line before 'data'");
         header.data_offset = lines.offset();
         return header;
      }
      if (keyword == "id") {
         expect_one_value();
         refuse_duplicate(have_id, id_line);
         if (words[1] != "OcTree")
            fail_at_line(name, line.number, "tree type " + detail::quoted(words[1]) + " is not supported; only OcTree");
         have_id = true;
         id_line = line.number;
      } else if (keyword == "size") {
         expect_one_value();
         refuse_duplicate(have_size, header.size_line);
         if (!detail::parse_u64(words[1], header.size))
            fail_at_line(name, line.number, "size " + detail::quoted(words[1]) + " is not a non-negative integer");
         if (header.size > request.max_nodes)
            fail_at_line(name, line.number, "size " + std::to_string(header.size) + " exceeds the limit of " +
                                               std::to_string(request.max_nodes) + " nodes");
         have_size = true;
         header.size_line = line.number;
      } else if (keyword == "res") {
         expect_one_value();
         refuse_duplicate(have_res, res_line);
         if (!detail::parse_double(words[1], header.resolution) || !std::isfinite(header.resolution) ||
             !(header.resolution > 0))
            fail_at_line(name, line.number, "resolution " + detail::quoted(words[1]) + " is not a finite number > 0");
         have_res = true;
         res_line = line.number;
      } else {
         fail_at_line(name, line.number, "unknown header keyword " + detail::quoted(keyword) +
                                            " (expected id, size, res, data or a # comment)");
      }
   }
   fail_at_byte(name, bytes.size(), "the header ends without a 'data' line (truncated?)");
}

/// One inner node on the walker's explicit stack: its depth and how many of its inner children are
/// still to be read. Children are stored depth-first in child order, so the counts suffice.
struct Frame {
   unsigned depth;
   unsigned pending;
};

/// `.bt`: per inner node two bytes; child i uses bits 2(i mod 4), 2(i mod 4)+1 of byte i / 4.
/// Code (high bit, low bit): 00 unknown (no child), 01 free leaf, 10 occupied leaf, 11 inner.
void walk_binary(std::string_view bytes, std::size_t pos, const std::string &name, const OctreeFileCheckRequest &request,
                 OctreeFileCheckResult &result) {
   std::array<Frame, kOctreeMaxDepth> stack{};
   std::size_t top = 0;
   result.node_count = 1; // the root
   unsigned depth = 0;
   for (;;) {
      if (bytes.size() - pos < 2)
         fail_at_byte(name, bytes.size(),
                      "truncated: a node at depth " + std::to_string(depth) + " needs 2 bytes from byte " +
                         std::to_string(pos) + ", the file ends after " + std::to_string(bytes.size() - pos));
      unsigned inner = 0, present = 0;
      for (unsigned child = 0; child < 8; ++child) {
         const std::size_t at = pos + child / 4;
         const unsigned code = (static_cast<unsigned char>(bytes[at]) >> (2 * (child % 4))) & 3u;
         if (code == 0) continue;
         ++present;
         if (code == 3) {
            if (depth + 1 >= kOctreeMaxDepth)
               fail_at_byte(name, at,
                            "child " + std::to_string(child) + " of a node at depth " + std::to_string(depth) +
                               " is marked as having children: the child bitstream goes deeper than " +
                               std::to_string(kOctreeMaxDepth) + " levels");
            ++inner;
         } else {
            ++result.leaf_count;
            if (code == 2) ++result.occupied_leaf_count;
         }
      }
      if (present == 0)
         fail_at_byte(name, pos,
                      depth == 0 ? "the root has no children (OctoMap would read it as one occupied voxel the size "
                                   "of the map); an empty tree has size 0 and no data"
                                 : "a node at depth " + std::to_string(depth) +
                                      " is marked as having children but has none");
      result.node_count += present;
      if (result.node_count > request.max_nodes)
         fail_at_byte(name, pos, "more than the limit of " + std::to_string(request.max_nodes) + " nodes");
      if (depth + 1 > result.max_depth) result.max_depth = depth + 1;
      pos += 2;
      stack[top++] = Frame{depth, inner};
      // Next node in depth-first order: the next pending inner child of the deepest unfinished node.
      while (top > 0 && stack[top - 1].pending == 0) --top;
      if (top == 0) break;
      --stack[top - 1].pending;
      depth = stack[top - 1].depth + 1;
   }
   if (pos != bytes.size())
      fail_at_byte(name, pos, std::to_string(bytes.size() - pos) + " trailing bytes after the end of the tree");
}

/// `.ot`: per node a little-endian float log-odds and a byte whose bit i says child i exists.
void walk_full(std::string_view bytes, std::size_t pos, const std::string &name, const OctreeFileCheckRequest &request,
               OctreeFileCheckResult &result) {
   constexpr std::size_t kNodeBytes = sizeof(float) + 1;
   std::array<Frame, kOctreeMaxDepth + 1> stack{};
   std::size_t top = 0;
   unsigned depth = 0;
   for (;;) {
      if (bytes.size() - pos < kNodeBytes)
         fail_at_byte(name, bytes.size(),
                      "truncated: a node at depth " + std::to_string(depth) + " needs 5 bytes from byte " +
                         std::to_string(pos) + ", the file ends after " + std::to_string(bytes.size() - pos));
      const float value = detail::load_scalar<float>(bytes.data() + pos, detail::ByteOrder::little);
      if (!std::isfinite(value))
         fail_at_byte(name, pos, "log-odds of a node at depth " + std::to_string(depth) + " is not finite (" +
                                    detail::format_float(value) + ")");
      const unsigned mask = static_cast<unsigned char>(bytes[pos + sizeof(float)]);
      if (mask != 0 && depth >= kOctreeMaxDepth)
         fail_at_byte(name, pos + sizeof(float),
                      "a node at depth " + std::to_string(depth) + " has children: the tree goes deeper than " +
                         std::to_string(kOctreeMaxDepth) + " levels");
      ++result.node_count;
      if (result.node_count > request.max_nodes)
         fail_at_byte(name, pos, "more than the limit of " + std::to_string(request.max_nodes) + " nodes");
      if (depth > result.max_depth) result.max_depth = depth;
      unsigned children = 0;
      for (unsigned bit = 0; bit < 8; ++bit) children += (mask >> bit) & 1u;
      if (children == 0) ++result.leaf_count;
      pos += kNodeBytes;
      stack[top++] = Frame{depth, children};
      while (top > 0 && stack[top - 1].pending == 0) --top;
      if (top == 0) break;
      --stack[top - 1].pending;
      depth = stack[top - 1].depth + 1;
   }
   if (pos != bytes.size())
      fail_at_byte(name, pos, std::to_string(bytes.size() - pos) + " trailing bytes after the end of the tree");
}

/// A read-only stream buffer over validated bytes, so OctoMap parses exactly what was checked.
class ByteViewBuffer : public std::streambuf {
public:
   ByteViewBuffer(const char *data, std::size_t size) {
      char *begin = const_cast<char *>(data); // get area only; never written through
      setg(begin, begin, begin + size);
   }
   std::size_t remaining() const { return static_cast<std::size_t>(egptr() - gptr()); }
};

} // namespace

std::unique_ptr<octomap::OcTree> parse_octree(std::string_view bytes, OctreeFileFormat format, const std::string &name,
                                              const OctreeFileCheckRequest &request) {
   const OctreeFileCheckResult check = check_octree_bytes(bytes, format, name, request);
   auto tree = std::make_unique<octomap::OcTree>(check.resolution);
   if (check.node_count > 0) {
      ByteViewBuffer buffer(bytes.data() + check.data_offset, check.data_size);
      std::istream in(&buffer);
      if (format == OctreeFileFormat::full) tree->readData(in);
      else tree->readBinaryData(in);
      if (!in || buffer.remaining() != 0)
         fail(GAZE_ERROR_INTERNAL, name + ": OctoMap stopped " + std::to_string(buffer.remaining()) +
                                      " bytes before the end of a validated tree");
   }
   if (tree->size() != check.node_count)
      fail(GAZE_ERROR_INTERNAL, name + ": OctoMap read " + std::to_string(tree->size()) + " nodes, the validator " +
                                   std::to_string(check.node_count));
   return tree;
}

namespace {

void save_octree(const octomap::OcTree &tree, const std::string &path, OctreeFileFormat format) {
   const std::string type = tree.getTreeType();
   if (type != "OcTree")
      fail(GAZE_ERROR_INVALID_ARGUMENT, path + ": tree type " + type + " cannot be saved; only OcTree");
   const double resolution = tree.getResolution();
   if (!std::isfinite(resolution) || !(resolution > 0))
      fail(GAZE_ERROR_INVALID_ARGUMENT, path + ": tree resolution " + detail::format_double(resolution) + " is not > 0");
   const octomap::OcTreeNode *root = tree.getRoot();
   if (format == OctreeFileFormat::binary && root && !tree.nodeHasChildren(root))
      fail(GAZE_ERROR_INVALID_ARGUMENT, path + ": the tree's root is a leaf, which .bt cannot represent "
                                               "(OctoMap reads it back as occupied); save it as .ot");
   detail::write_file_atomically(path, [&](std::ostream &out) {
      out << magic_of(format) << "\n# written by gaze; OctoMap requires the first line unchanged\n#\n";
      out << "id " << type << "\n";
      out << "size " << tree.size() << "\n";
      out << "res " << detail::format_double(resolution) << "\n";
      out << "data\n";
      if (format == OctreeFileFormat::full) tree.writeData(out);
      else tree.writeBinaryData(out);
   });
}

} // namespace

const char *octree_file_format_name(OctreeFileFormat format) noexcept {
   return format == OctreeFileFormat::full ? "full (.ot)" : "binary (.bt)";
}

OctreeFileCheckResult check_octree_bytes(std::string_view bytes, OctreeFileFormat format, const std::string &name,
                                         const OctreeFileCheckRequest &request) {
   const Header header = parse_header(bytes, format, name, request);
   OctreeFileCheckResult result;
   result.format = format;
   result.resolution = header.resolution;
   result.data_offset = header.data_offset;
   result.data_size = bytes.size() - header.data_offset;
   if (header.size == 0) {
      // OctoMap writes no node data for an empty tree (and its .ot reader would read garbage for one).
      if (result.data_size != 0)
         fail_at_byte(name, header.data_offset,
                      "the header says size 0 but " + std::to_string(result.data_size) + " bytes of data follow");
      return result;
   }
   if (format == OctreeFileFormat::full) walk_full(bytes, header.data_offset, name, request, result);
   else walk_binary(bytes, header.data_offset, name, request, result);
   if (result.node_count != header.size)
      fail_at_line(name, header.size_line,
                   "the header says size " + std::to_string(header.size) + " but the data holds " +
                      std::to_string(result.node_count) + " nodes");
   return result;
}

OctreeFileCheckResult check_octree_file(const std::string &path, OctreeFileFormat format,
                                        const OctreeFileCheckRequest &request) {
   const std::string bytes = detail::read_file_bytes(path);
   return check_octree_bytes(bytes, format, path, request);
}

std::unique_ptr<octomap::OcTree> load_octree_ot(const std::string &path, const OctreeFileCheckRequest &request) {
   return parse_octree(detail::read_file_bytes(path), OctreeFileFormat::full, path, request);
}

std::unique_ptr<octomap::OcTree> load_octree_bt(const std::string &path, const OctreeFileCheckRequest &request) {
   return parse_octree(detail::read_file_bytes(path), OctreeFileFormat::binary, path, request);
}

void save_octree_ot(const octomap::OcTree &tree, const std::string &path) {
   save_octree(tree, path, OctreeFileFormat::full);
}

void save_octree_bt(const octomap::OcTree &tree, const std::string &path) {
   save_octree(tree, path, OctreeFileFormat::binary);
}

} // namespace gaze::io
