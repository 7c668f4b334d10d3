#include "core/plugin/config_schema.h"

#include "core/test_support.h"

namespace gaze {
namespace {

const char *const kChoices[] = {"finger", "sensor", nullptr};
const char *const kNoFeatures[] = {nullptr};
const gaze_param_descriptor_t kParams[] = {
   {"alpha", GAZE_PARAM_NUMBER, "0.1", 0.0, 1.0, nullptr, "a probability"},
   {"budget", GAZE_PARAM_INTEGER, "7", 1, 34, nullptr, "views"},
   {"clamped", GAZE_PARAM_BOOLEAN, "true", 0, 0, nullptr, ""},
   {"normal_orientation", GAZE_PARAM_STRING, "\"finger\"", 0, 0, kChoices, ""},
   {"extra", GAZE_PARAM_JSON, "{\"a\": [1, 2]}", 0, 0, nullptr, ""},
};
const gaze_component_descriptor_t kDescriptor = {GAZE_ABI_VERSION_INIT, GAZE_KIND_UTILITY, "gaze.test.schema", "Schema",
                                                 "gaze", "1.0.0", "test", kNoFeatures, kParams, 5};

TEST(ConfigSchema, FillsDefaultsForAbsentKeys) {
   const nlohmann::json config = effective_config(kDescriptor, nullptr);
   EXPECT_DOUBLE_EQ(config.at("alpha").get<double>(), 0.1);
   EXPECT_EQ(config.at("budget").get<int>(), 7);
   EXPECT_TRUE(config.at("clamped").get<bool>());
   EXPECT_EQ(config.at("normal_orientation").get<std::string>(), "finger");
   EXPECT_EQ(config.at("extra").at("a").size(), 2u);
   EXPECT_EQ(effective_config(kDescriptor, ""), config);
   EXPECT_EQ(effective_config(kDescriptor, "{}"), config);
}

TEST(ConfigSchema, KeepsGivenValues) {
   const nlohmann::json config = effective_config(kDescriptor, R"({"alpha": 1, "budget": 2.0, "normal_orientation": "sensor"})");
   EXPECT_DOUBLE_EQ(config.at("alpha").get<double>(), 1.0);
   EXPECT_EQ(config.at("budget").get<double>(), 2.0);
   EXPECT_EQ(config.at("normal_orientation"), "sensor");
}

TEST(ConfigSchema, RefusesUnknownKeysNamingThemAndTheKnownOnes) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"gaze.test.schema", "unknown config key \"alfa\"", "known keys: alpha, budget"},
                                  [] { effective_config(kDescriptor, R"({"alfa": 0.2})"); }));
}

TEST(ConfigSchema, RefusesWrongTypesAndRanges) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"\"alpha\"", "expected a number"},
                                  [] { effective_config(kDescriptor, R"({"alpha": "high"})"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"\"alpha\"", "outside [0, 1]"},
                                  [] { effective_config(kDescriptor, R"({"alpha": 1.5})"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"\"budget\"", "expected an integer"},
                                  [] { effective_config(kDescriptor, R"({"budget": 2.5})"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"\"budget\"", "outside [1, 34]"},
                                  [] { effective_config(kDescriptor, R"({"budget": 35})"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"\"clamped\"", "true or false"},
                                  [] { effective_config(kDescriptor, R"({"clamped": 1})"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"\"normal_orientation\"", "not one of \"finger\", \"sensor\""},
                                  [] { effective_config(kDescriptor, R"({"normal_orientation": "palm"})"); }));
}

TEST(ConfigSchema, RefusesMalformedJsonAndNonObjects) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"not valid JSON", "byte"}, [] { effective_config(kDescriptor, "{\"alpha\": "); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"must be a JSON object"}, [] { effective_config(kDescriptor, "[1, 2]"); }));
}

TEST(ConfigSchema, DescribesParamsAsJson) {
   const nlohmann::json params = params_as_json(kDescriptor);
   ASSERT_EQ(params.size(), 5u);
   EXPECT_EQ(params[0].at("name"), "alpha");
   EXPECT_EQ(params[0].at("type"), "number");
   EXPECT_EQ(params[1].at("max"), 34.0);
   EXPECT_EQ(params[3].at("choices").size(), 2u);
   EXPECT_EQ(params[4].at("default").at("a")[1], 2);
}

TEST(ConfigSchema, FindsMalformedParamDescriptors) {
   EXPECT_NO_THROW(check_param_descriptors(kDescriptor));
   gaze_param_descriptor_t bad[] = {{"x", GAZE_PARAM_NUMBER, "2.0", 0.0, 1.0, nullptr, ""}};
   gaze_component_descriptor_t d = kDescriptor;
   d.params = bad;
   d.param_count = 1;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"\"x\"", "default does not fit"}, [&] { check_param_descriptors(d); }));
   bad[0] = {"x", GAZE_PARAM_NUMBER, "not json", 0.0, 1.0, nullptr, ""};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"default is not JSON"}, [&] { check_param_descriptors(d); }));
   gaze_param_descriptor_t twice[] = {kParams[0], kParams[0]};
   d.params = twice;
   d.param_count = 2;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"declared twice"}, [&] { check_param_descriptors(d); }));
   d.params = nullptr;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"params is NULL"}, [&] { check_param_descriptors(d); }));
}

} // namespace
} // namespace gaze
