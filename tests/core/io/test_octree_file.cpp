#include "core/io/octree_file_check.h"

#include "core/io/io_detail.h"
#include "core/io/io_test_support.h"
#include "core/test_support.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>

namespace gaze::io {
namespace {

using test::read_bytes;
using test::replaced;
using test::TempDir;
using test::throws_error;
using test::write_bytes;

/// A tree with free and occupied space, pruned and unpruned leaves at several depths, mixed log-odds.
std::unique_ptr<octomap::OcTree> sample_tree(double resolution = 0.0025) {
   auto tree = std::make_unique<octomap::OcTree>(resolution);
   std::mt19937 random(7);
   std::uniform_real_distribution<double> u(-0.05, 0.05);
   octomap::Pointcloud cloud;
   for (int i = 0; i < 150; ++i) cloud.push_back(float(u(random)), float(u(random)), float(0.02 + 0.3 * u(random)));
   tree->insertPointCloud(cloud, octomap::point3d(0.1f, -0.05f, 0.35f));
   for (int i = 0; i < 40; ++i) tree->updateNode(octomap::point3d(float(u(random)), float(u(random)), 0.0f), i % 3 != 0);
   return tree;
}

/// Header as OctoMap writes it, then `data`.
std::string crafted(std::string_view magic, std::uint64_t size, const std::string &data, const std::string &res = "0.01") {
   return std::string(magic) + "\n#\nid OcTree\nsize " + std::to_string(size) + "\nres " + res + "\ndata\n" + data;
}
std::size_t crafted_header_size(std::uint64_t size, std::string_view magic, const std::string &res = "0.01") {
   return crafted(magic, size, "", res).size();
}
constexpr std::string_view kBt = "# Octomap OcTree binary file";
constexpr std::string_view kOt = "# Octomap OcTree file";

/// Sum of leaf log-odds and the leaf count: changes when a tree is pruned or converted.
std::pair<double, std::size_t> fingerprint(const octomap::OcTree &tree) {
   double sum = 0;
   std::size_t leaves = 0;
   for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      sum += it->getLogOdds();
      ++leaves;
   }
   return {sum, leaves};
}

std::string byte_at(std::size_t offset) { return "byte " + std::to_string(offset) + ":"; }

TEST(OctreeFile, FullOtRoundTripKeepsEveryLeafKeyAndLogOddsExactly) {
   TempDir dir;
   const auto tree = sample_tree();
   const std::string path = dir.file("map.ot");
   save_octree_ot(*tree, path);
   const auto loaded = load_octree_ot(path);
   ASSERT_TRUE(loaded);
   EXPECT_EQ(loaded->getResolution(), tree->getResolution());
   EXPECT_EQ(loaded->size(), tree->size());
   std::size_t leaves = 0;
   for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it, ++leaves) {
      const octomap::OcTreeNode *node = loaded->search(it.getKey(), it.getDepth());
      ASSERT_NE(node, nullptr) << "leaf at depth " << it.getDepth() << " missing";
      EXPECT_FALSE(loaded->nodeHasChildren(node));
      EXPECT_EQ(node->getLogOdds(), it->getLogOdds());
   }
   EXPECT_EQ(loaded->getNumLeafNodes(), leaves);
   EXPECT_GT(leaves, 100u);

   const OctreeFileCheckResult check = check_octree_file(path, OctreeFileFormat::full);
   EXPECT_EQ(check.node_count, tree->size());
   EXPECT_EQ(check.leaf_count, leaves);
   EXPECT_EQ(check.max_depth, kOctreeMaxDepth);
}

TEST(OctreeFile, BinaryBtRoundTripKeepsOccupancyClassesAndLeavesTheTreeUnchanged) {
   TempDir dir;
   const auto tree = sample_tree();
   const auto before = fingerprint(*tree);
   const std::size_t size_before = tree->size();
   const std::string path = dir.file("map.bt");
   save_octree_bt(*tree, path);
   EXPECT_EQ(fingerprint(*tree), before) << "writeBinary-style pruning or max-likelihood changed the tree";
   EXPECT_EQ(tree->size(), size_before);

   const auto loaded = load_octree_bt(path);
   ASSERT_TRUE(loaded);
   EXPECT_EQ(loaded->size(), tree->size());
   octomap::OcTree max_likelihood(*tree);
   max_likelihood.toMaxLikelihood();
   std::size_t occupied = 0;
   for (auto it = max_likelihood.begin_leafs(), end = max_likelihood.end_leafs(); it != end; ++it) {
      const octomap::OcTreeNode *node = loaded->search(it.getKey(), it.getDepth());
      ASSERT_NE(node, nullptr);
      EXPECT_EQ(loaded->isNodeOccupied(node), max_likelihood.isNodeOccupied(*it));
      EXPECT_EQ(node->getLogOdds(), it->getLogOdds());
      occupied += max_likelihood.isNodeOccupied(*it);
   }
   EXPECT_GT(occupied, 0u);
   EXPECT_EQ(check_octree_file(path, OctreeFileFormat::binary).occupied_leaf_count, occupied);
}

TEST(OctreeFile, OctoMapsOwnReadersOpenWhatWeWrite) {
   // octovis opens files with these same calls.
   TempDir dir;
   const auto tree = sample_tree();
   save_octree_ot(*tree, dir.file("map.ot"));
   save_octree_bt(*tree, dir.file("map.bt"));
   std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(dir.file("map.ot")));
   auto *full = dynamic_cast<octomap::OcTree *>(any.get());
   ASSERT_NE(full, nullptr);
   EXPECT_EQ(full->size(), tree->size());
   octomap::OcTree binary(0.1);
   ASSERT_TRUE(binary.readBinary(dir.file("map.bt")));
   EXPECT_EQ(binary.size(), tree->size());
   EXPECT_EQ(binary.getResolution(), tree->getResolution());
}

TEST(OctreeFile, ResolutionRoundTripsExactlyUnlikeOctoMapsSixDigitHeader) {
   TempDir dir;
   const double resolution = 0.0123456789;
   const auto tree = sample_tree(resolution);
   std::ostringstream theirs;
   tree->write(theirs);
   EXPECT_NE(theirs.str().find("res 0.0123457\n"), std::string::npos) << "OctoMap's header keeps 6 digits";
   save_octree_ot(*tree, dir.file("map.ot"));
   save_octree_bt(*tree, dir.file("map.bt"));
   EXPECT_EQ(load_octree_ot(dir.file("map.ot"))->getResolution(), resolution);
   EXPECT_EQ(load_octree_bt(dir.file("map.bt"))->getResolution(), resolution);
}

TEST(OctreeFile, EmptyTreeRoundTripsAsSizeZeroWithoutData) {
   TempDir dir;
   octomap::OcTree empty(0.0025);
   save_octree_ot(empty, dir.file("empty.ot"));
   save_octree_bt(empty, dir.file("empty.bt"));
   EXPECT_EQ(load_octree_ot(dir.file("empty.ot"))->size(), 0u);
   EXPECT_EQ(load_octree_bt(dir.file("empty.bt"))->size(), 0u);
   EXPECT_EQ(check_octree_file(dir.file("empty.ot"), OctreeFileFormat::full).data_size, 0u);
}

TEST(OctreeFile, RefusesMissingAndEmptyFiles) {
   TempDir dir;
   EXPECT_TRUE(throws_error(GAZE_ERROR_NOT_FOUND, {"nope.ot", "no such file"}, [&] { load_octree_ot(dir.file("nope.ot")); }));
   write_bytes(dir.file("empty.bt"), "");
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"empty.bt", "byte 0:", "empty"}, [&] { load_octree_bt(dir.file("empty.bt")); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"is a directory"}, [&] { load_octree_ot(dir.file("")); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"/dev/zero", "not a regular file"}, [&] { load_octree_bt("/dev/zero"); }));
   write_bytes(dir.file("empty.ot"), "");
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"empty.ot", "byte 0:", "empty"}, [&] { load_octree_ot(dir.file("empty.ot")); }));
}

TEST(OctreeFile, RefusesABtWhoseChildBitstreamIsDeeperThan16LevelsWithoutRecursing) {
   TempDir dir;
   // Each node: child 0 "has children" (code 11 in bits 0-1 of the first byte), nothing else.
   for (std::size_t levels : {20u, 2000000u}) {
      std::string data;
      for (std::size_t i = 0; i < levels; ++i) data += std::string("\x03\x00", 2);
      data += std::string("\x02\x00", 2); // an occupied leaf at the bottom
      const std::string bytes = crafted(kBt, levels + 2, data);
      const std::string path = dir.file("deep.bt");
      write_bytes(path, bytes);
      // The node at depth 15 marks its child at depth 16 as inner: refused at that byte.
      const std::size_t offending = crafted_header_size(levels + 2, kBt) + 15 * 2;
      EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"deep.bt", byte_at(offending).c_str(), "deeper than 16 levels"},
                               [&] { load_octree_bt(path); }));
   }
}

TEST(OctreeFile, RefusesAnOtNodeWithChildrenAtDepth16) {
   std::string data;
   float value = 0.5f;
   for (int depth = 0; depth <= 17; ++depth) {
      data.append(reinterpret_cast<const char *>(&value), sizeof value);
      data += '\x01';
   }
   const std::string bytes = crafted(kOt, 18, data);
   const std::size_t offending = crafted_header_size(18, kOt) + 16 * 5 + 4;
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"deep.ot", byte_at(offending).c_str(), "deeper than 16 levels"},
                            [&] { check_octree_bytes(bytes, OctreeFileFormat::full, "deep.ot"); }));
}

TEST(OctreeFile, RefusesTruncatedBtAndOtAtTheEndOfTheFile) {
   TempDir dir;
   const auto tree = sample_tree();
   save_octree_bt(*tree, dir.file("map.bt"));
   save_octree_ot(*tree, dir.file("map.ot"));
   for (const char *name : {"map.bt", "map.ot"}) {
      const std::string full = read_bytes(dir.file(name));
      for (std::size_t cut : {std::size_t(1), std::size_t(3), full.size() / 2}) {
         const std::string path = dir.file(std::string("cut-") + name);
         write_bytes(path, full.substr(0, full.size() - cut));
         const std::string at = byte_at(full.size() - cut);
         const auto load = [&] {
            if (std::string(name) == "map.bt") load_octree_bt(path);
            else load_octree_ot(path);
         };
         EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"cut-", at.c_str(), "truncated"}, load)) << name << " cut " << cut;
      }
   }
   // Cut inside the header.
   const std::string header_only = read_bytes(dir.file("map.bt")).substr(0, 40);
   write_bytes(dir.file("header.bt"), header_only);
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"header.bt", "byte 40:", "without a 'data' line"},
                            [&] { load_octree_bt(dir.file("header.bt")); }));
}

TEST(OctreeFile, RefusesAHeaderThatLiesAboutTheSize) {
   TempDir dir;
   const auto tree = sample_tree();
   for (OctreeFileFormat format : {OctreeFileFormat::binary, OctreeFileFormat::full}) {
      const std::string path = dir.file(format == OctreeFileFormat::binary ? "map.bt" : "map.ot");
      if (format == OctreeFileFormat::binary) save_octree_bt(*tree, path);
      else save_octree_ot(*tree, path);
      const std::string size_line = "size " + std::to_string(tree->size()) + "\n";
      for (std::size_t lie : {tree->size() + 1, tree->size() - 1}) {
         write_bytes(path, replaced(read_bytes(path), size_line, "size " + std::to_string(lie) + "\n"));
         const std::string says = "says size " + std::to_string(lie);
         EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"line 5:", says.c_str(), "holds"}, [&] {
            if (format == OctreeFileFormat::binary) load_octree_bt(path);
            else load_octree_ot(path);
         }));
         write_bytes(path, replaced(read_bytes(path), "size " + std::to_string(lie) + "\n", size_line));
      }
      // A size above the node limit is refused from the header alone.
      OctreeFileCheckRequest small;
      small.max_nodes = 10;
      EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"line 5:", "exceeds the limit of 10"},
                               [&] { check_octree_file(path, format, small); }));
   }
}

TEST(OctreeFile, RefusesTrailingBytesNonFiniteValuesAndBadHeaders) {
   TempDir dir;
   const auto tree = sample_tree();
   save_octree_ot(*tree, dir.file("map.ot"));
   const std::string good = read_bytes(dir.file("map.ot"));
   const OctreeFileCheckResult check = check_octree_bytes(good, OctreeFileFormat::full, "map.ot");
   const auto refuses = [&](const std::string &bytes, std::initializer_list<const char *> fragments) {
      return throws_error(GAZE_ERROR_IO, fragments, [&] { check_octree_bytes(bytes, OctreeFileFormat::full, "x.ot"); });
   };
   EXPECT_TRUE(refuses(good + "xyz", {"x.ot", byte_at(good.size()).c_str(), "3 trailing bytes"}));

   std::string nan_root = good;
   const float nan = std::numeric_limits<float>::quiet_NaN();
   std::memcpy(&nan_root[check.data_offset], &nan, sizeof nan);
   EXPECT_TRUE(refuses(nan_root, {byte_at(check.data_offset).c_str(), "not finite"}));

   EXPECT_TRUE(refuses(replaced(good, "id OcTree", "id ColorOcTree"), {"line 4:", "'ColorOcTree'", "only OcTree"}));
   for (const char *res : {"res 0\n", "res -0.01\n", "res nan\n", "res 1e999\n", "res 0x1p-8\n", "res\n"})
      EXPECT_TRUE(refuses(replaced(good, "res 0.0025\n", res), {"line 6:"})) << res;
   EXPECT_TRUE(refuses(replaced(good, "res 0.0025\n", "res 0.0025\nfoo 1\n"), {"line 7:", "unknown header keyword 'foo'"}));
   EXPECT_TRUE(refuses(replaced(good, "res 0.0025\n", "res 0.0025\nres 0.0025\n"), {"line 7:", "second 'res'"}));
   EXPECT_TRUE(refuses(replaced(good, "res 0.0025\n", ""), {"no 'res' line"}));
   EXPECT_TRUE(refuses(replaced(good, "# Octomap", "# Octamap"), {"line 1:", "does not start with"}));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"line 1:", "full .ot", "load it with load_octree_ot"},
                            [&] { check_octree_bytes(good, OctreeFileFormat::binary, "map.ot"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"byte 0:", "legacy"}, [&] {
      check_octree_bytes(std::string("\x03\x00\x00\x00junk", 8), OctreeFileFormat::binary, "old.bt");
   }));
}

TEST(OctreeFile, RefusesBtInnerNodesWithoutChildrenAndALeafRoot) {
   // Root: child 0 inner; that child: no children at all.
   const std::string hollow = crafted(kBt, 2, std::string("\x03\x00\x00\x00", 4));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {byte_at(crafted_header_size(2, kBt) + 2).c_str(), "has none"},
                            [&] { check_octree_bytes(hollow, OctreeFileFormat::binary, "hollow.bt"); }));
   const std::string leaf_root = crafted(kBt, 1, std::string("\x00\x00", 2));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"root has no children"},
                            [&] { check_octree_bytes(leaf_root, OctreeFileFormat::binary, "root.bt"); }));
   const std::string size0_with_data = crafted(kBt, 0, std::string("\x02\x00", 2));
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"says size 0"},
                            [&] { check_octree_bytes(size0_with_data, OctreeFileFormat::binary, "zero.bt"); }));
   // A minimal valid file: the root with one occupied and one free leaf (codes 10 and 01).
   const OctreeFileCheckResult ok =
      check_octree_bytes(crafted(kBt, 3, std::string("\x06\x00", 2)), OctreeFileFormat::binary, "ok.bt");
   EXPECT_EQ(ok.node_count, 3u);
   EXPECT_EQ(ok.occupied_leaf_count, 1u);
}

TEST(OctreeFile, NodeLimitIsEnforcedWhileWalking) {
   // Header "size" within the limit, data holding more: stopped at the limit, not at the end.
   std::string data = std::string("\xff\xff", 2);
   for (int i = 0; i < 8; ++i) data += std::string("\xaa\xaa", 2); // 8 inner children with 8 occupied leaves each
   OctreeFileCheckRequest request;
   request.max_nodes = 20;
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"more than the limit of 20 nodes"}, [&] {
      check_octree_bytes(crafted(kBt, 10, data), OctreeFileFormat::binary, "many.bt", request);
   }));
   EXPECT_EQ(check_octree_bytes(crafted(kBt, 73, data), OctreeFileFormat::binary, "many.bt").node_count, 73u);
}

TEST(OctreeFile, SavesAtomicallyAndLeavesThePreviousFileOnFailure) {
   TempDir dir;
   const std::string path = dir.file("map.ot");
   const auto tree = sample_tree();
   save_octree_ot(*tree, path);
   const std::string before = read_bytes(path);
   EXPECT_THROW(detail::write_file_atomically(path,
                                              [](std::ostream &out) {
                                                 out << "half a file";
                                                 throw std::runtime_error("interrupted");
                                              }),
                std::runtime_error);
   EXPECT_EQ(read_bytes(path), before);
   EXPECT_EQ(dir.entries(), std::vector<std::string>{"map.ot"}) << "temporary file left behind";
   EXPECT_TRUE(throws_error(GAZE_ERROR_IO, {"no-such-dir/map.ot", "cannot create"},
                            [&] { save_octree_bt(*tree, dir.file("no-such-dir/map.ot")); }));
}

TEST(OctreeFile, MutatedFilesAreRefusedOrLoadedNeverCrash) {
   // A seeded mutation smoke test: every variant must either validate (and then load through OctoMap)
   // or be refused with gaze::Error. Run it under GAZE_SANITIZE for full effect.
   TempDir dir;
   const auto tree = sample_tree();
   save_octree_bt(*tree, dir.file("map.bt"));
   save_octree_ot(*tree, dir.file("map.ot"));
   std::mt19937 random(42);
   int loaded = 0, refused = 0;
   for (OctreeFileFormat format : {OctreeFileFormat::binary, OctreeFileFormat::full}) {
      const std::string good = read_bytes(dir.file(format == OctreeFileFormat::binary ? "map.bt" : "map.ot"));
      for (int trial = 0; trial < 600; ++trial) {
         std::string bytes = good;
         const int edits = 1 + int(random() % 4);
         for (int e = 0; e < edits; ++e) {
            const std::size_t at = random() % bytes.size();
            switch (random() % 4) {
            case 0: bytes[at] = char(random()); break;
            case 1: bytes[at] = char(bytes[at] ^ (1 << (random() % 8))); break;
            case 2: bytes.erase(at, 1 + random() % 8); break;
            default: bytes.insert(at, 1 + random() % 4, char(random())); break;
            }
            if (bytes.empty()) bytes = "x";
         }
         std::unique_ptr<octomap::OcTree> tree_read;
         try {
            tree_read = parse_octree(bytes, format, "mutant");
         } catch (const Error &e) {
            EXPECT_EQ(e.status(), GAZE_ERROR_IO) << e.what();
            ++refused;
            continue;
         }
         ASSERT_TRUE(tree_read);
         ++loaded;
      }
   }
   EXPECT_GT(refused, 0);
   EXPECT_GT(loaded, 0) << "every mutant refused: the test no longer reaches OctoMap";
}

} // namespace
} // namespace gaze::io
