#include "plugins/camera-replay/session.h"

#include <gaze/sdk/plugin.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>

namespace gaze::camera_replay {

namespace {

using nlohmann::json;
using gaze::sdk::Error;

/// Largest accepted deviation of |q| from 1 (the host's rule, gaze/types.h).
constexpr double kUnitTolerance = 1e-3;

/// Reads one session.json, so every message starts with its path.
class IndexReader {
public:
   explicit IndexReader(const std::string &index_path) : index_path_(index_path) {}

   [[noreturn]] void refuse(const std::string &where, const std::string &problem) const {
      throw Error(GAZE_ERROR_IO, index_path_ + ": " + (where.empty() ? "" : where + ": ") + problem);
   }

   /// Refuses keys of `object` other than `known`.
   void only_keys(const json &object, const std::string &where, std::initializer_list<const char *> known) const {
      for (const auto &item : object.items()) {
         bool ok = false;
         for (const char *k : known) ok = ok || item.key() == k;
         if (ok) continue;
         std::string list;
         for (const char *k : known) list += std::string(list.empty() ? "" : ", ") + k;
         refuse(join(where, item.key()), "unknown key (known keys here: " + list + ")");
      }
   }

   const json &member(const json &object, const std::string &where, const char *key) const {
      const auto it = object.find(key);
      if (it == object.end()) refuse(join(where, key), "missing");
      return *it;
   }

   const json &object(const json &value, const std::string &where) const {
      if (!value.is_object()) refuse(where, "expected an object, got " + brief(value));
      return value;
   }

   double number(const json &value, const std::string &where) const {
      // JSON has no NaN: a NaN written by a careless encoder arrives as null and is refused here.
      if (!value.is_number()) refuse(where, "expected a number, got " + brief(value));
      const double d = value.get<double>();
      if (!std::isfinite(d)) refuse(where, "is not finite");
      return d;
   }

   std::uint64_t unsigned_integer(const json &value, const std::string &where, std::uint64_t max) const {
      if (!value.is_number_unsigned() || value.get<std::uint64_t>() > max)
         refuse(where, "expected an integer in [0, " + std::to_string(max) + "], got " + brief(value));
      return value.get<std::uint64_t>();
   }

   std::string string(const json &value, const std::string &where) const {
      if (!value.is_string() || value.get<std::string>().empty())
         refuse(where, "expected a non-empty string, got " + brief(value));
      return value.get<std::string>();
   }

   gaze_intrinsics_t intrinsics(const json &value, const std::string &where) const {
      object(value, where);
      only_keys(value, where, {"width", "height", "fx", "fy", "cx", "cy", "min_range", "max_range"});
      gaze_intrinsics_t k{};
      k.width = static_cast<std::uint32_t>(unsigned_integer(member(value, where, "width"), join(where, "width"), kMaxImageSide));
      k.height = static_cast<std::uint32_t>(unsigned_integer(member(value, where, "height"), join(where, "height"), kMaxImageSide));
      if (k.width == 0) refuse(join(where, "width"), "must be positive");
      if (k.height == 0) refuse(join(where, "height"), "must be positive");
      const auto positive = [&](const char *key) {
         const double d = number(member(value, where, key), join(where, key));
         if (!(d > 0)) refuse(join(where, key), "must be positive");
         return d;
      };
      k.fx = positive("fx");
      k.fy = positive("fy");
      k.cx = number(member(value, where, "cx"), join(where, "cx"));
      k.cy = number(member(value, where, "cy"), join(where, "cy"));
      k.min_range = number(member(value, where, "min_range"), join(where, "min_range"));
      k.max_range = number(member(value, where, "max_range"), join(where, "max_range"));
      if (!(k.min_range >= 0)) refuse(join(where, "min_range"), "must not be negative");
      if (!(k.min_range < k.max_range)) refuse(join(where, "max_range"), "must be greater than min_range");
      return k;
   }

   gaze_pose_t pose(const json &value, const std::string &where) const {
      object(value, where);
      only_keys(value, where, {"position", "orientation"});
      const std::vector<double> p = numbers(member(value, where, "position"), join(where, "position"), 3);
      const std::vector<double> q = numbers(member(value, where, "orientation"), join(where, "orientation"), 4);
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!(std::fabs(norm - 1.0) <= kUnitTolerance)) {
         std::ostringstream os;
         os << "|q| = " << norm << " is not a unit quaternion (x y z w, |q| within 1e-3 of 1)";
         refuse(join(where, "orientation"), os.str());
      }
      // Kept as written, so the frame's camera_pose is the recorded one bit for bit.
      return {{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}};
   }

   FrameEntry frame(const json &value, const std::string &where, const std::filesystem::path &folder) const {
      object(value, where);
      only_keys(value, where, {"pose", "view", "seed", "depth_png", "depth_scale", "depth_raw", "cloud_pcd"});
      FrameEntry entry;
      int sources = 0;
      for (FrameStorage s : {FrameStorage::depth_png, FrameStorage::depth_raw, FrameStorage::cloud_pcd})
         if (value.contains(storage_key(s))) {
            ++sources;
            entry.storage = s;
         }
      if (sources != 1)
         refuse(where, "needs exactly one of depth_png, depth_raw, cloud_pcd (has " + std::to_string(sources) + ")");
      const std::string key = storage_key(entry.storage);
      entry.file = string(value[key], join(where, key));
      const std::filesystem::path file(entry.file);
      entry.path = (file.is_absolute() ? file : folder / file).string();
      if (entry.storage == FrameStorage::depth_png) {
         entry.depth_scale = number(member(value, where, "depth_scale"), join(where, "depth_scale"));
         if (!(entry.depth_scale > 0)) refuse(join(where, "depth_scale"), "must be positive (metres per PNG unit)");
      } else if (value.contains("depth_scale")) {
         refuse(join(where, "depth_scale"), "belongs to depth_png frames only");
      }
      if (value.contains("pose")) {
         entry.pose = pose(value["pose"], join(where, "pose"));
         entry.has_pose = true;
      } else if (entry.storage != FrameStorage::cloud_pcd) {
         refuse(join(where, "pose"), "missing (only a cloud_pcd frame may take its pose from the file's VIEWPOINT)");
      }
      if (value.contains("view"))
         entry.view = static_cast<std::uint32_t>(unsigned_integer(value["view"], join(where, "view"), 0xffffffffu));
      if (value.contains("seed"))
         entry.seed = unsigned_integer(value["seed"], join(where, "seed"), std::numeric_limits<std::uint64_t>::max());
      return entry;
   }

private:
   static std::string join(const std::string &where, const std::string &key) { return where.empty() ? key : where + "." + key; }

   static std::string brief(const json &value) {
      std::string text = value.dump();
      return text.size() > 40 ? text.substr(0, 37) + "..." : text;
   }

   std::vector<double> numbers(const json &value, const std::string &where, std::size_t count) const {
      if (!value.is_array() || value.size() != count)
         refuse(where, "expected an array of " + std::to_string(count) + " numbers, got " + brief(value));
      std::vector<double> out;
      for (std::size_t i = 0; i < count; ++i) out.push_back(number(value[i], where + "[" + std::to_string(i) + "]"));
      return out;
   }

   std::string index_path_;
};

} // namespace

const char *storage_key(FrameStorage storage) noexcept {
   switch (storage) {
   case FrameStorage::depth_png: return "depth_png";
   case FrameStorage::depth_raw: return "depth_raw";
   case FrameStorage::cloud_pcd: return "cloud_pcd";
   }
   return "?";
}

std::string session_index_path(const std::string &path) {
   std::error_code ec;
   if (std::filesystem::is_directory(path, ec)) return (std::filesystem::path(path) / "session.json").string();
   return path;
}

SessionIndex parse_session_index(const std::string &text, const std::string &index_path) {
   const IndexReader reader(index_path);
   const json root = json::parse(text, nullptr, false);
   if (root.is_discarded()) reader.refuse("", "not valid JSON");
   reader.object(root, "the top level");
   reader.only_keys(root, "", {"format", "intrinsics", "frames", "source"});
   const json &format = reader.member(root, "", "format");
   if (format != kSessionFormat)
      reader.refuse("format", format.dump() + " is not \"" + std::string(kSessionFormat) + "\"");
   SessionIndex session;
   session.index_path = index_path;
   const std::filesystem::path folder = std::filesystem::path(index_path).parent_path();
   session.folder = folder.string();
   session.intrinsics = reader.intrinsics(reader.member(root, "", "intrinsics"), "intrinsics");
   const json &frames = reader.member(root, "", "frames");
   if (!frames.is_array()) reader.refuse("frames", "expected an array of frames");
   for (std::size_t i = 0; i < frames.size(); ++i)
      session.frames.push_back(reader.frame(frames[i], "frames[" + std::to_string(i) + "]", folder));
   return session;
}

SessionIndex load_session_index(const std::string &path) {
   const std::string index_path = session_index_path(path);
   std::error_code ec;
   if (!std::filesystem::exists(index_path, ec)) throw Error(GAZE_ERROR_NOT_FOUND, index_path + ": no such file");
   if (std::filesystem::is_directory(index_path, ec)) throw Error(GAZE_ERROR_IO, index_path + ": is a directory");
   std::ifstream in(index_path, std::ios::binary);
   if (!in.is_open()) throw Error(GAZE_ERROR_IO, index_path + ": cannot be opened");
   std::ostringstream text;
   text << in.rdbuf();
   if (in.bad()) throw Error(GAZE_ERROR_IO, index_path + ": read error");
   return parse_session_index(text.str(), index_path);
}

} // namespace gaze::camera_replay
