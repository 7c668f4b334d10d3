// libFuzzer entry point for the core/io readers: the first byte picks the reader, the rest is the file.
// Every input must either be accepted or refused with gaze::Error; anything else (a crash, a sanitizer
// report, another exception) is a bug. Accepted octrees are also parsed by OctoMap (parse_octree), so
// the fuzzer checks that the validator never lets OctoMap see bytes it mishandles.
//
// Not part of the default build. With clang (libFuzzer):
//   clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -I. -Icapi/include \
//     tests/fuzz/fuzz_io_files.cpp core/io/*.cpp core/common/pose_check.cpp -loctomap -loctomath -o fuzz_io
//   ./fuzz_io -max_len=65536 corpus/
// With g++ (replays files named on the command line): add -DGAZE_FUZZ_STANDALONE_MAIN.

#include "core/common/error.h"
#include "core/io/octree_file_check.h"
#include "core/io/point_cloud_file.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
   if (size == 0) return 0;
   const std::string_view bytes(reinterpret_cast<const char *>(data) + 1, size - 1);
   gaze::io::OctreeFileCheckRequest request;
   request.max_nodes = 1 << 20; // keep the fuzzer's memory bounded
   try {
      switch (data[0] % 4) {
      case 0: gaze::io::parse_octree(bytes, gaze::io::OctreeFileFormat::binary, "fuzz.bt", request); break;
      case 1: gaze::io::parse_octree(bytes, gaze::io::OctreeFileFormat::full, "fuzz.ot", request); break;
      case 2: gaze::io::parse_pcd(bytes, "fuzz.pcd"); break;
      default: gaze::io::parse_ply(bytes, "fuzz.ply"); break;
      }
   } catch (const gaze::Error &) {
      // refused: the expected outcome for most inputs
   }
   return 0;
}

#ifdef GAZE_FUZZ_STANDALONE_MAIN
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

int main(int argc, char **argv) {
   for (int i = 1; i < argc; ++i) {
      std::ifstream in(argv[i], std::ios::binary);
      const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(file.data()), file.size());
      std::cout << argv[i] << ": ok\n";
   }
   return 0;
}
#endif
