#pragma once
/// @file io_test_support.h
/// @brief A temporary directory per test and whole-file helpers for the core/io tests.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

namespace gaze::test {

/// @brief A fresh directory under the system temp dir, removed with everything in it at destruction.
class TempDir {
public:
   TempDir() {
      static std::atomic<unsigned> counter{0};
      path_ = std::filesystem::temp_directory_path() /
              ("gaze-io-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1)));
      std::filesystem::create_directories(path_);
   }
   ~TempDir() {
      std::error_code ignored;
      std::filesystem::remove_all(path_, ignored);
   }
   TempDir(const TempDir &) = delete;
   TempDir &operator=(const TempDir &) = delete;

   /// @brief `name` inside the directory.
   std::string file(const std::string &name) const { return (path_ / name).string(); }
   /// @brief Names of the entries in the directory.
   std::vector<std::string> entries() const {
      std::vector<std::string> names;
      for (const auto &entry : std::filesystem::directory_iterator(path_)) names.push_back(entry.path().filename().string());
      return names;
   }

private:
   std::filesystem::path path_;
};

/// @brief The bytes of `path` ("" if it cannot be opened).
inline std::string read_bytes(const std::string &path) {
   std::ifstream in(path, std::ios::binary);
   return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// @brief Replaces `path` with `bytes`.
inline void write_bytes(const std::string &path, const std::string &bytes) {
   std::ofstream out(path, std::ios::binary | std::ios::trunc);
   out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
   ASSERT_TRUE(out.good()) << path;
}

/// @brief `text` with the first occurrence of `from` replaced by `to` (the test fails if absent).
inline std::string replaced(std::string text, const std::string &from, const std::string &to) {
   const std::size_t at = text.find(from);
   EXPECT_NE(at, std::string::npos) << "\"" << from << "\" not found";
   if (at != std::string::npos) text.replace(at, from.size(), to);
   return text;
}

} // namespace gaze::test
