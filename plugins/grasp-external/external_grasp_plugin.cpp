// gaze.grasp.external: a third party's grasp planner, any language, run as a child process per plan
// with protocol gaze.grasp-external/1 (docs/grasp-external.md): one JSON request on its stdin (the
// query, Γ with normals, the hand), one JSON response on its stdout (ranked grasps, or an error),
// checked field by field before a grasp reaches the host.
#include "plugins/grasp-external/child_process.h"
#include "plugins/grasp-external/request.h"
#include "plugins/grasp-external/response.h"

#include <gaze/sdk/cloud.hpp>
#include <gaze/sdk/plugin.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using gaze::sdk::Config;
using gaze::sdk::Error;
namespace fs = std::filesystem;

const char *const kFeatures[] = {nullptr};

const gaze_param_descriptor_t kParams[] = {
   {"command", GAZE_PARAM_JSON, "[]", 0.0, 0.0, nullptr,
    "the planner's argv, an array of strings (argv[0] a path or a name on PATH); empty: the shipped example "
    "planner, python3 antipodal_planner.py (share/gaze/examples/external-planner beside an installed plugin, "
    "else the source tree's docs/examples/external-planner)"},
   {"time_limit", GAZE_PARAM_NUMBER, "60", 1e-3, 86400.0, nullptr,
    "seconds the planner may run; a query's time_limit, when > 0, takes the smaller. Past it the planner's "
    "process group is killed"},
   {"hand", GAZE_PARAM_STRING, "\"\"", 0.0, 0.0, nullptr,
    "the gaze.hand/1 file sent to the planner; empty: the shipped DLR-HIT II-like hand (share/gaze/hands "
    "beside an installed plugin, else the source tree's data/hands)"},
   {"working_directory", GAZE_PARAM_STRING, "\"\"", 0.0, 0.0, nullptr,
    "the planner's working directory; empty: the host's"},
   {"max_output_bytes", GAZE_PARAM_INTEGER, "67108864", 1.0, 1099511627776.0, nullptr,
    "the most the planner may write to stdout; more kills it"},
   {"max_grasps", GAZE_PARAM_INTEGER, "10", 1.0, 100000.0, nullptr,
    "grasps kept when the query's max_grasps is 0 (the best after ranking)"},
};

/// P/<relative> when this plugin is installed as P/lib/gaze/plugins/x.so and that file exists,
/// else `source_tree` when it exists; empty otherwise.
std::string shipped_file(const fs::path &relative, const char *source_tree) {
   Dl_info info{};
   std::error_code ignored;
   if (dladdr(reinterpret_cast<const void *>(&shipped_file), &info) != 0 && info.dli_fname) {
      const fs::path installed = fs::path(info.dli_fname).parent_path() / ".." / ".." / ".." / relative;
      if (fs::is_regular_file(installed, ignored)) return installed.lexically_normal().string();
   }
   return fs::is_regular_file(source_tree, ignored) ? std::string(source_tree) : std::string();
}

std::string string_of(const Config &config, const char *key) {
   return config.contains(key) && config[key].is_string() ? config[key].get<std::string>() : std::string();
}

std::vector<std::string> command_of(const Config &config, const std::string &working_directory) {
   const Config &value = config.contains("command") ? config["command"] : Config::array();
   if (!value.is_array()) throw Error(GAZE_ERROR_CONFIG, "config key \"command\": expected an array of strings (argv), got " + value.dump());
   std::vector<std::string> argv;
   for (size_t i = 0; i < value.size(); ++i) {
      if (!value[i].is_string())
         throw Error(GAZE_ERROR_CONFIG, "config key \"command\"[" + std::to_string(i) + "]: expected a string, got " + value[i].dump());
      argv.push_back(value[i].get<std::string>());
      if (argv.back().find('\0') != std::string::npos)
         throw Error(GAZE_ERROR_CONFIG, "config key \"command\"[" + std::to_string(i) + "]: holds a NUL character");
   }
   if (argv.empty()) {
      const std::string example = shipped_file("share/gaze/examples/external-planner/antipodal_planner.py", GAZE_GRASP_EXTERNAL_EXAMPLE);
      if (example.empty())
         throw Error(GAZE_ERROR_CONFIG, "config key \"command\": required (the shipped example planner, its default, is not installed)");
      argv = {"python3", example};
   }
   if (argv[0].empty()) throw Error(GAZE_ERROR_CONFIG, "config key \"command\"[0]: the program is an empty string");
   if (gaze::external::find_program(argv[0], working_directory).empty())
      throw Error(GAZE_ERROR_CONFIG, "config key \"command\": cannot run " + gaze::external::command_text(argv) + ": no executable \"" +
                                         argv[0] + "\"" + (argv[0].find('/') == std::string::npos ? " on PATH" : ""));
   return argv;
}

std::string working_directory_of(const Config &config) {
   const std::string dir = string_of(config, "working_directory");
   std::error_code ignored;
   if (!dir.empty() && !fs::is_directory(dir, ignored))
      throw Error(GAZE_ERROR_CONFIG, "config key \"working_directory\": \"" + dir + "\" is not a directory");
   return dir;
}

/// The hand file: its JSON as sent, and its model for the counts and the joint limits.
struct Hand {
   nlohmann::json description;
   std::unique_ptr<gaze::HandModel> model;
};

Hand hand_of(const Config &config) {
   std::string path = string_of(config, "hand");
   if (path.empty()) path = shipped_file("share/gaze/hands/dlr_hit2_like.json", GAZE_GRASP_EXTERNAL_HAND_FILE);
   if (path.empty()) throw Error(GAZE_ERROR_CONFIG, "config key \"hand\": required (the shipped hand, its default, is not installed)");
   std::ifstream in(path);
   if (!in) throw Error(GAZE_ERROR_CONFIG, "config key \"hand\": cannot open \"" + path + "\"");
   Hand hand;
   try {
      hand.description = nlohmann::json::parse(in);
      hand.model = std::make_unique<gaze::HandModel>(gaze::HandModel::from_json(hand.description, path));
   } catch (const std::exception &e) {
      throw Error(GAZE_ERROR_CONFIG, "config key \"hand\": " + path + ": " + e.what());
   }
   return hand;
}

std::string seconds_text(double s) {
   std::ostringstream out;
   out << s;
   return out.str();
}

std::string signal_name(int signal) {
   const char *name = sigabbrev_np(signal);
   return name ? std::string("SIG") + name : "signal " + std::to_string(signal);
}

class ExternalGraspSynthesizer final : public gaze::sdk::GraspSynthesizer {
public:
   static const gaze_component_descriptor_t descriptor;

   ExternalGraspSynthesizer(const gaze_host_t *host, const Config &config)
       : GraspSynthesizer(host), working_directory_(working_directory_of(config)),
         command_(command_of(config, working_directory_)), hand_(hand_of(config)),
         time_limit_(config.value("time_limit", 60.0)),
         max_output_bytes_(config.value("max_output_bytes", static_cast<uint64_t>(64u << 20))),
         max_grasps_(config.value("max_grasps", 10u)) {}

   void plan(const gaze_grasp_query_t &query, const gaze_grasp_sink_t &sink) override {
      const gaze::sdk::CloudCopy cloud = gaze::sdk::query_cloud(*this, query);
      if (cloud.empty()) return;  // no grasp on an empty cloud: the planner is not started
      const gaze::external::HandShape shape = hand_shape(query);
      gaze::external::RequestHeader header;
      header.seed = query.seed;
      header.max_grasps = query.max_grasps > 0 ? query.max_grasps : max_grasps_;
      header.time_limit = query.time_limit > 0 ? std::min(query.time_limit, time_limit_) : time_limit_;

      gaze::external::ChildRequest run;
      run.argv = command_;
      run.working_directory = working_directory_;
      run.input = gaze::external::write_request(header, cloud, hand_.description, shape);
      run.time_limit = header.time_limit;
      run.max_output_bytes = static_cast<size_t>(std::min<uint64_t>(max_output_bytes_, SIZE_MAX));
      gaze::external::ChildResult result;
      try {
         result = gaze::external::run_child(run);
      } catch (const std::runtime_error &e) {
         throw Error(GAZE_ERROR_FAILED, e.what());
      }
      const std::string planner = "the planner " + gaze::external::command_text(command_);
      check_ending(result, planner, header.time_limit);
      if (!result.error_tail.empty()) log(GAZE_LOG_DEBUG, planner + " wrote to stderr: " + result.error_tail);

      gaze::external::Response response;
      try {
         response = gaze::external::read_response(result.output, shape, header.max_grasps);
      } catch (const gaze::external::ProtocolError &e) {
         throw Error(GAZE_ERROR_FAILED, planner + " answered a malformed response: " + e.what());
      }
      if (response.is_error) throw Error(GAZE_ERROR_FAILED, planner + " answered an error: " + response.error);
      if (response.dropped > 0)
         log(GAZE_LOG_INFO, planner + " answered " + std::to_string(response.dropped) + " grasps beyond max_grasps (" +
                                std::to_string(header.max_grasps) + "); the lowest ranked were left out");
      for (size_t i = 0; i < response.grasps.size(); ++i) {
         const gaze::external::GraspView view(response.grasps[i]);
         const gaze_status_t status = sink.push(&sink, &view.get());
         if (status != GAZE_OK) throw Error(status, "the host refused grasp " + std::to_string(i) + " of " + planner);
      }
   }

private:
   /// The hand the request describes: the world's when the query has a world with one (it must match
   /// the hand file, whose JSON the planner gets), else the hand file's.
   gaze::external::HandShape hand_shape(const gaze_grasp_query_t &query) const {
      gaze::external::HandShape shape{hand_.model->name(), static_cast<uint32_t>(hand_.model->joint_count()),
                                      static_cast<uint32_t>(hand_.model->link_count()), hand_.model.get()};
      const gaze_host_world_t *world = world_service();
      if (!query.world || !world || !world->hand_info) return shape;
      gaze_hand_info_t info{};
      char text[1024] = {0};
      gaze_message_t message = {text, sizeof text};
      const gaze_status_t status = world->hand_info(host(), query.world, &info, &message);
      if (status == GAZE_ERROR_NOT_AVAILABLE) return shape;  // the world has no hand
      if (status != GAZE_OK) throw Error(status, std::string("hand_info: ") + (text[0] ? text : "the host gave no message"));
      if (info.joint_count != shape.joint_count || info.link_count != shape.link_count)
         throw Error(GAZE_ERROR_CONFIG, "config key \"hand\": the hand \"" + shape.name + "\" has " + std::to_string(shape.joint_count) +
                                            " joints and " + std::to_string(shape.link_count) + " links, the world's hand \"" +
                                            (info.name ? info.name : "") + "\" " + std::to_string(info.joint_count) + " and " +
                                            std::to_string(info.link_count) + ": set \"hand\" to the world's hand file");
      if (info.name) shape.name = info.name;
      return shape;
   }

   /// Throws unless the planner exited with status 0.
   void check_ending(const gaze::external::ChildResult &result, const std::string &planner, double time_limit) const {
      const std::string tail = result.error_tail.empty() ? std::string(" (its stderr is empty)")
                                                         : "; its stderr ends:\n" + result.error_tail;
      switch (result.end) {
      case gaze::external::ChildEnd::timed_out:
         throw Error(GAZE_ERROR_FAILED, planner + " timed out after " + seconds_text(time_limit) + " s and was killed" + tail);
      case gaze::external::ChildEnd::output_limit:
         throw Error(GAZE_ERROR_FAILED, planner + " wrote more than max_output_bytes (" + std::to_string(max_output_bytes_) +
                                            ") to stdout and was killed");
      case gaze::external::ChildEnd::signalled:
         throw Error(GAZE_ERROR_FAILED, planner + " was ended by " + signal_name(result.signal) + tail);
      case gaze::external::ChildEnd::exited:
         if (result.exit_code != 0)
            throw Error(GAZE_ERROR_FAILED, planner + " exited with status " + std::to_string(result.exit_code) + tail);
         return;
      }
   }

   std::string working_directory_;
   std::vector<std::string> command_;
   Hand hand_;
   double time_limit_;
   uint64_t max_output_bytes_;
   uint32_t max_grasps_;
};

const gaze_component_descriptor_t ExternalGraspSynthesizer::descriptor = {
   GAZE_ABI_VERSION_INIT,
   GAZE_KIND_GRASP_SYNTHESIZER,
   "gaze.grasp.external",
   "External grasp planner",
   "gaze",
   "1.0.0",
   "Runs a third party's grasp planner, in any language, as a child process per plan with protocol "
   "gaze.grasp-external/1: a JSON request (the cloud with normals, the hand) on its stdin, ranked grasps as "
   "JSON on its stdout, checked field by field, within a time limit.",
   kFeatures,
   kParams,
   sizeof kParams / sizeof kParams[0],
};

} // namespace

GAZE_SDK_PLUGIN(ExternalGraspSynthesizer)
