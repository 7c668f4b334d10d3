#include "core/plugin/plugin_host.h"

#include "core/plugin/search_path.h"
#include "core/test_support.h"

#include <cstdlib>
#include <filesystem>

namespace gaze {
namespace {

TEST(PluginHost, LoadsTheRandomUtilityFromItsFile) {
   PluginHost host;
   EXPECT_EQ(host.load(GAZE_TEST_RANDOM_PLUGIN), 1u);
   const ComponentRecord *record = host.find("gaze.utility.random");
   ASSERT_NE(record, nullptr);
   EXPECT_EQ(record->descriptor->kind, GAZE_KIND_UTILITY);
   EXPECT_EQ(record->features, "deterministic reentrant");
   EXPECT_EQ(record->plugin->path(), GAZE_TEST_RANDOM_PLUGIN);
   EXPECT_NE(record->params_json.find("\"seed\""), std::string::npos);
}

TEST(PluginHost, LoadsADirectoryAndSkipsFilesAlreadyLoaded) {
   PluginHost host;
   EXPECT_GE(host.load(GAZE_TEST_PLUGIN_DIR), 1u);
   const size_t count = host.components().size();
   EXPECT_EQ(host.load(GAZE_TEST_PLUGIN_DIR), 0u);
   EXPECT_EQ(host.load(GAZE_TEST_RANDOM_PLUGIN), 0u);
   EXPECT_EQ(host.components().size(), count);
}

TEST(PluginHost, RefusesMissingFilesNamingThePath) {
   PluginHost host;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_NOT_FOUND, {"/no/such/plugin.so", "no such file"},
                                  [&] { host.load("/no/such/plugin.so"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"empty"}, [&] { host.load(""); }));
}

TEST(PluginHost, CreatesWithDefaultsAndRefusesUnknownIdsListingTheLoadedOnes) {
   PluginHost host;
   host.load(GAZE_TEST_RANDOM_PLUGIN);
   auto instance = host.create("gaze.utility.random", nullptr);
   ASSERT_NE(instance, nullptr);
   EXPECT_EQ(instance->config_json(), "{\"seed\":0}");
   EXPECT_TRUE(instance->has_feature(GAZE_FEATURE_REENTRANT));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_NOT_FOUND, {"\"gaze.utility.nope\"", "loaded: gaze.utility.random"},
                                  [&] { host.create("gaze.utility.nope", "{}"); }));
}

TEST(PluginHost, RefusesBadConfigsBeforeThePluginSeesThem) {
   PluginHost host;
   host.load(GAZE_TEST_RANDOM_PLUGIN);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"gaze.utility.random", "unknown config key \"sed\""},
                                  [&] { host.create("gaze.utility.random", R"({"sed": 1})"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"\"seed\"", "expected an integer"},
                                  [&] { host.create("gaze.utility.random", R"({"seed": "x"})"); }));
}

TEST(SearchPath, PutsGazePluginPathFirstThenTheDirectoryBesideTheCore) {
   ::setenv("GAZE_PLUGIN_PATH", "/tmp/a:/tmp/b::/tmp/a", 1);
   const std::vector<std::string> dirs = default_plugin_directories();
   ::unsetenv("GAZE_PLUGIN_PATH");
   ASSERT_GE(dirs.size(), 3u);
   EXPECT_EQ(dirs[0], "/tmp/a");
   EXPECT_EQ(dirs[1], "/tmp/b");
   EXPECT_TRUE(std::filesystem::path(dirs[2]).is_absolute());
   EXPECT_NE(dirs[2].find("gaze/plugins"), std::string::npos);
}

} // namespace
} // namespace gaze
