#include "core/validator/validation_world.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace gaze::validator {

namespace {

constexpr double kRadius = 0.04, kHeight = 0.12;
const char *const kShippedHand = "hands/dlr_hit2_like.json";

std::string &chosen_hand() {
   static std::string path;
   return path;
}

/// The half of the can's side facing `eye` and the table grid around it, as world points.
std::vector<float> can_on_table(const gaze_vec3_t &eye) {
   std::vector<float> xyz;
   const double facing = std::atan2(eye.y, eye.x);
   for (int k = 0; k <= 40; ++k) {
      const double a = facing - M_PI / 2 + M_PI * k / 40;
      for (int j = 0; j <= 40; ++j)
         xyz.insert(xyz.end(), {static_cast<float>(kRadius * std::cos(a)), static_cast<float>(kRadius * std::sin(a)),
                                static_cast<float>(kHeight * j / 40)});
   }
   for (int i = -40; i <= 40; ++i)
      for (int j = -40; j <= 40; ++j) {
         const double x = 0.005 * i, y = 0.005 * j;
         if (std::hypot(x, y) > kRadius) xyz.insert(xyz.end(), {static_cast<float>(x), static_cast<float>(y), 0.0f});
      }
   return xyz;
}

World *build() {
   WorldConfig config;
   config.resolution = 0.01;
   config.workspace_min = {-0.25, -0.25, -0.02};
   config.workspace_max = {0.25, 0.25, 0.35};
   config.perception.voxel_size = 0.01;
   // At 1 cm merge voxels the default cluster tolerance (one voxel) splits the can into fragments
   // below cluster.min_size and Γ stays empty: join diagonal neighbours and accept the small can.
   config.perception.cluster.tolerance = 0.025;
   config.perception.cluster.min_size = 10;
   config.hand = validation_hand();
   auto *world = new World(config);
   for (const gaze_vec3_t &eye : {gaze_vec3_t{0.45, 0.0, 0.25}, gaze_vec3_t{-0.2, 0.4, 0.3}}) {
      const std::vector<float> xyz = can_on_table(eye);
      gaze_cloud_t cloud{};
      cloud.count = xyz.size() / 3;
      cloud.stride = 3 * sizeof(float);
      cloud.positions = xyz.data();
      cloud.sensor_origin = eye;
      world->integrate_cloud(cloud);
   }
   return world;
}

} // namespace

void set_validation_hand(const std::string &path) { chosen_hand() = path; }

const std::string &validation_hand() {
   if (chosen_hand().empty()) chosen_hand() = default_validation_hand();
   return chosen_hand();
}

std::string default_validation_hand() {
   namespace fs = std::filesystem;
   std::vector<fs::path> candidates;
   if (const char *env = std::getenv("GAZE_DATA_PATH")) {
      std::stringstream entries(env);
      for (std::string entry; std::getline(entries, entry, ':');)
         if (!entry.empty()) candidates.push_back(fs::path(entry) / kShippedHand);
   }
   std::error_code error;
   const fs::path exe = fs::read_symlink("/proc/self/exe", error);
   if (!error) candidates.push_back(exe.parent_path() / ".." / "share" / "gaze" / kShippedHand);
   candidates.push_back(fs::path(GAZE_VALIDATOR_SOURCE_DATA) / kShippedHand);
   for (const fs::path &candidate : candidates)
      if (fs::is_regular_file(candidate, error)) return fs::weakly_canonical(candidate, error).string();
   return "";
}

const World &validation_world() {
   static const World *const world = build();  // never destroyed: checks may run until exit
   return *world;
}

} // namespace gaze::validator
