// The host refuses each broken fixture file with the right status and a message naming the file and
// the fix (RELIABILITY.md, "Faults a run must survive"), and keeps what it loaded before.
#include "fixture_paths.h"

#include "core/common/error.h"
#include "core/plugin/plugin_host.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>

namespace gaze::test {
namespace {

void drop(void *, gaze_log_severity_t, const char *, const char *) {}

/// A host whose log goes nowhere: the refusals are asserted on, not printed.
std::unique_ptr<PluginHost> quiet_host() {
   auto logger = std::make_shared<Logger>();
   logger->set_destination(&drop, nullptr, GAZE_LOG_DEBUG);
   return std::make_unique<PluginHost>(logger);
}

/// Expects loading `path` to throw gaze::Error with `status` and a message holding the path and
/// every one of `words`.
void expect_refused(const std::string &path, gaze_status_t status, std::initializer_list<const char *> words) {
   auto host = quiet_host();
   try {
      host->load(path);
      ADD_FAILURE() << "the host loaded " << path;
   } catch (const Error &e) {
      const std::string what = e.what();
      EXPECT_EQ(e.status(), status) << status_name(e.status()) << ": " << what;
      EXPECT_NE(what.find(path), std::string::npos) << "does not name the file: " << what;
      for (const char *word : words) EXPECT_NE(what.find(word), std::string::npos) << "no \"" << word << "\" in: " << what;
   }
   EXPECT_TRUE(host->components().empty());
}

TEST(HostRefusal, WrongAbiMajorNamesBothVersionsAndSaysRebuild) {
   expect_refused(fixture("fixture_wrong_abi_major"), GAZE_ERROR_ABI_MISMATCH, {"1.0.0", "0.2.0", "rebuild"});
}

TEST(HostRefusal, MissingEntrySymbolSaysWhatToDefine) {
   expect_refused(fixture("fixture_no_entry"), GAZE_ERROR_LOAD, {"gaze_plugin_entry", "GAZE_SDK_PLUGIN"});
}

TEST(HostRefusal, UndefinedSymbolIsCaughtAtLoadTime) {
   expect_refused(fixture("fixture_undefined_symbol"), GAZE_ERROR_LOAD,
                  {"undefined symbol", "gaze_fixture_function_no_library_defines", "--no-undefined"});
}

TEST(HostRefusal, TextFileIsNotASharedObject) {
   expect_refused(fixture("fixture_not_elf"), GAZE_ERROR_LOAD, {"not a shared object", "gaze_add_plugin"});
}

TEST(HostRefusal, MissingFileSaysWhereToLook) {
   expect_refused(fixture_dir() + "/libfixture_that_was_never_built.so", GAZE_ERROR_NOT_FOUND,
                  {"no such file", "GAZE_PLUGIN_PATH"});
}

TEST(HostRefusal, NullEntryFunctionIsNamed) {
   expect_refused(fixture("fixture_null_entry_function"), GAZE_ERROR_PLUGIN_FAULT, {"get_factory", "NULL"});
}

TEST(HostRefusal, NullFactoryFunctionIsNamed) {
   expect_refused(fixture("fixture_null_factory_function"), GAZE_ERROR_PLUGIN_FAULT, {"create_component", "NULL"});
}

TEST(HostRefusal, InitFailureCarriesThePluginsMessage) {
   expect_refused(fixture("fixture_init_fails"), GAZE_ERROR_LOAD,
                  {"init failed", "GAZE_ERROR_IO", "the model file /nonexistent/fixture-model.bin is missing"});
}

TEST(HostRefusal, BadDescriptorIdIsNotReverseDns) {
   expect_refused(fixture("fixture_bad_descriptor"), GAZE_ERROR_PLUGIN_FAULT, {"Bad Descriptor", "reverse-DNS"});
}

TEST(HostRefusal, DuplicateIdNamesBothFilesAndKeepsTheFirst) {
   const std::string first = fixture("fixture_duplicate_id_a");
   const std::string second = fixture("fixture_duplicate_id_b");
   auto host = quiet_host();
   ASSERT_EQ(host->load(first), 1u);
   try {
      host->load(second);
      ADD_FAILURE() << "the host loaded a second gaze.fixture.duplicate";
   } catch (const Error &e) {
      const std::string what = e.what();
      EXPECT_EQ(e.status(), GAZE_ERROR_LOAD);
      EXPECT_NE(what.find(first), std::string::npos) << what;
      EXPECT_NE(what.find(second), std::string::npos) << what;
      EXPECT_NE(what.find("gaze.fixture.duplicate"), std::string::npos) << what;
   }
   ASSERT_EQ(host->components().size(), 1u);
   const ComponentRecord *record = host->find("gaze.fixture.duplicate");
   ASSERT_NE(record, nullptr);
   EXPECT_EQ(record->plugin->path(), first);
   // The survivor still works.
   EXPECT_NE(host->create("gaze.fixture.duplicate", nullptr), nullptr);
}

TEST(HostRefusal, RefusalLeavesTheHostUsable) {
   auto host = quiet_host();
   EXPECT_THROW(host->load(fixture("fixture_wrong_abi_major")), Error);
   EXPECT_THROW(host->load(fixture("fixture_undefined_symbol")), Error);
   EXPECT_EQ(host->load(fixture("fixture_good")), 1u);
   EXPECT_NE(host->create("gaze.fixture.good", nullptr), nullptr);
}

TEST(HostRefusal, BareRelativeFileNameLoadsTheFileNotALibraryFromTheSearchPath) {
   // dlopen("libx.so") would search LD_LIBRARY_PATH; the host must mean the file it was given.
   const std::string previous = std::filesystem::current_path().string();
   std::filesystem::current_path(fixture_dir());
   auto host = quiet_host();
   size_t added = 0;
   EXPECT_NO_THROW(added = host->load("libfixture_good.so"));
   std::filesystem::current_path(previous);
   EXPECT_EQ(added, 1u);
}

TEST(HostDirectory, LoadsTheGoodPluginsAndReportsEveryRefusal) {
   auto host = quiet_host();
   std::string what;
   try {
      host->load(fixture_dir());
      ADD_FAILURE() << "a directory of broken plugins loaded without a refusal";
   } catch (const Error &e) {
      what = e.what();
   }
   for (const char *refused : {"fixture_not_elf", "fixture_no_entry", "fixture_undefined_symbol",
                               "fixture_wrong_abi_major", "fixture_null_entry_function",
                               "fixture_null_factory_function", "fixture_init_fails", "fixture_bad_descriptor",
                               "fixture_duplicate_id_b"})
      EXPECT_NE(what.find(fixture(refused)), std::string::npos) << refused << " is not reported in:\n" << what;
   // One line per refused file.
   size_t lines = 1;
   for (char c : what) lines += c == '\n';
   EXPECT_EQ(lines, 9u) << what;
   // Files that break rules only when called still load: the host cannot tell until then.
   for (const char *loaded : {"gaze.fixture.good", "gaze.fixture.duplicate", "gaze.fixture.returns-nan",
                              "gaze.fixture.wrong-count", "gaze.fixture.throws", "gaze.fixture.segfaults",
                              "gaze.fixture.nondeterministic"})
      EXPECT_NE(host->find(loaded), nullptr) << loaded << " did not load";
   EXPECT_EQ(host->find("gaze.fixture.duplicate")->plugin->path(), fixture("fixture_duplicate_id_a"));
   EXPECT_NE(host->create("gaze.fixture.good", nullptr), nullptr);
}

} // namespace
} // namespace gaze::test
