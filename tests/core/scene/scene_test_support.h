#pragma once
/// @file scene_test_support.h
/// @brief Refusal checks and temporary files for the scene tests.

#include "core/common/error.h"
#include "core/scene/scene_file.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace gaze::test {

/// Passes when parse_scene(scene) throws gaze::Error GAZE_ERROR_CONFIG whose message starts with
/// `path` + ":" and contains `fragment`.
inline ::testing::AssertionResult scene_refused(const nlohmann::json &scene, const std::string &path,
                                                const std::string &fragment = "") {
   try {
      parse_scene(scene);
   } catch (const Error &e) {
      const std::string what = e.what();
      if (e.status() != GAZE_ERROR_CONFIG) return ::testing::AssertionFailure() << "status " << status_name(e.status()) << ": " << what;
      if (what.rfind(path + ":", 0) != 0) return ::testing::AssertionFailure() << "does not start with " << path << ": " << what;
      if (what.find(fragment) == std::string::npos) return ::testing::AssertionFailure() << "lacks \"" << fragment << "\": " << what;
      return ::testing::AssertionSuccess();
   }
   return ::testing::AssertionFailure() << "accepted " << scene.dump();
}

inline ::testing::AssertionResult scene_refused(const char *text, const std::string &path, const std::string &fragment = "") {
   return scene_refused(nlohmann::json::parse(text), path, fragment);
}

inline ::testing::AssertionResult scene_refused(const std::string &text, const std::string &path, const std::string &fragment = "") {
   return scene_refused(nlohmann::json::parse(text), path, fragment);
}

/// A fresh folder under the temp dir, removed with the object.
class TempFolder {
public:
   explicit TempFolder(const std::string &name) : path_(std::filesystem::temp_directory_path() / name) {
      std::filesystem::remove_all(path_);
      std::filesystem::create_directories(path_);
   }
   ~TempFolder() {
      std::error_code ignored;
      std::filesystem::remove_all(path_, ignored);
   }
   TempFolder(const TempFolder &) = delete;
   TempFolder &operator=(const TempFolder &) = delete;
   /// Writes `text` to `relative` inside the folder (creating sub-folders) and returns its path.
   std::string write(const std::string &relative, const std::string &text) const {
      const std::filesystem::path file = path_ / relative;
      std::filesystem::create_directories(file.parent_path());
      std::ofstream(file) << text;
      return file.string();
   }
   const std::filesystem::path &path() const { return path_; }

private:
   std::filesystem::path path_;
};

} // namespace gaze::test
