#include "core/io/point_cloud_file.h"

#include "core/common/error.h"
#include "core/common/pose_check.h"
#include "core/io/io_detail.h"

#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>

namespace gaze::io {

namespace {

using detail::fail_at_byte;
using detail::fail_at_line;
using detail::quoted;

std::string str(std::string_view text) { return std::string(text); }
std::string num(std::uint64_t value) { return std::to_string(value); }

/// A double rounded to float; beyond float's range ±inf (a plain cast would be undefined there).
float to_float(double value) {
   constexpr float kInf = std::numeric_limits<float>::infinity();
   if (std::fabs(value) > double(std::numeric_limits<float>::max())) return value > 0 ? kInf : -kInf;
   return static_cast<float>(value);
}

bool finite3(const float *v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

/// "tx ty tz qw qx qy qz" (PCD VIEWPOINT order) → pose, or a reason it is not one.
std::optional<std::string> parse_viewpoint(const std::vector<std::string_view> &words, std::size_t first,
                                           gaze_pose_t &pose) {
   if (words.size() != first + 7)
      return "VIEWPOINT needs 7 values (tx ty tz qw qx qy qz), found " + num(words.size() - first);
   double v[7];
   for (std::size_t i = 0; i < 7; ++i) {
      if (!detail::parse_double(words[first + i], v[i])) return "VIEWPOINT value " + quoted(words[first + i]) + " is not a number";
      if (!std::isfinite(v[i])) return "VIEWPOINT value " + quoted(words[first + i]) + " is not finite";
   }
   const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
   if (std::fabs(norm - 1.0) > kQuaternionNormTolerance)
      return "VIEWPOINT quaternion (qw qx qy qz) has norm " + detail::format_double(norm) + ", expected unit length";
   pose.position = {v[0], v[1], v[2]};
   pose.orientation = {v[4], v[5], v[6], v[3]};
   return std::nullopt;
}

/// The viewpoint as PCD writes it: tx ty tz qw qx qy qz.
std::string viewpoint_text(const gaze_pose_t &pose) {
   const double values[7] = {pose.position.x,    pose.position.y,    pose.position.z,   pose.orientation.w,
                             pose.orientation.x, pose.orientation.y, pose.orientation.z};
   std::string text;
   for (double value : values) {
      if (!text.empty()) text += ' ';
      text += detail::format_double(value);
   }
   return text;
}

void count_non_finite(const PointCloudData &cloud, std::size_t &points, std::size_t &normals, std::size_t *curvatures) {
   const std::size_t n = cloud.size();
   for (std::size_t i = 0; i < n; ++i) {
      if (!finite3(&cloud.xyz[3 * i])) ++points;
      if (!cloud.normals.empty() && !finite3(&cloud.normals[3 * i])) ++normals;
      if (curvatures && !cloud.curvature.empty() && !std::isfinite(cloud.curvature[i])) ++*curvatures;
   }
}

// ---------------------------------------------------------------------------------------------- PCD

enum PcdKey { kVersion, kFields, kSize, kType, kCount, kWidth, kHeight, kViewpoint, kPoints, kData, kPcdKeyCount };
constexpr std::array<const char *, kPcdKeyCount> kPcdKeyNames = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                                                 "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
constexpr std::array<bool, kPcdKeyCount> kPcdKeyRequired = {true, true, true, true, false,
                                                            true, true, false, true, true};
constexpr const char *kPcdOrder = "VERSION FIELDS SIZE TYPE [COUNT] WIDTH HEIGHT [VIEWPOINT] POINTS DATA";

struct PcdField {
   std::string name;
   unsigned size = 4;
   char type = 'F';
   std::uint64_t count = 1;
   std::uint64_t byte_offset = 0;  ///< within a binary record
   std::uint64_t token_offset = 0; ///< within an ASCII line
};

/// Where each field we keep lives, as an index into the field list.
struct PcdLayout {
   int x = -1, y = -1, z = -1, nx = -1, ny = -1, nz = -1, curvature = -1;
};

double read_binary_value(const char *p, const PcdField &field) {
   using detail::ByteOrder;
   using detail::load_scalar;
   switch (field.type) {
   case 'F': return field.size == 4 ? load_scalar<float>(p, ByteOrder::little) : load_scalar<double>(p, ByteOrder::little);
   case 'I':
      switch (field.size) {
      case 1: return load_scalar<std::int8_t>(p, ByteOrder::little);
      case 2: return load_scalar<std::int16_t>(p, ByteOrder::little);
      case 4: return load_scalar<std::int32_t>(p, ByteOrder::little);
      default: return static_cast<double>(load_scalar<std::int64_t>(p, ByteOrder::little));
      }
   default:
      switch (field.size) {
      case 1: return load_scalar<std::uint8_t>(p, ByteOrder::little);
      case 2: return load_scalar<std::uint16_t>(p, ByteOrder::little);
      case 4: return load_scalar<std::uint32_t>(p, ByteOrder::little);
      default: return static_cast<double>(load_scalar<std::uint64_t>(p, ByteOrder::little));
      }
   }
}

} // namespace

void check_point_cloud_data(const PointCloudData &cloud, const std::string &what) {
   const auto refuse = [&](const std::string &problem) { fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": " + problem); };
   if (cloud.xyz.size() % 3 != 0) refuse("xyz holds " + num(cloud.xyz.size()) + " floats, not a multiple of 3");
   const std::size_t n = cloud.size();
   if (!cloud.normals.empty() && cloud.normals.size() != cloud.xyz.size())
      refuse("normals hold " + num(cloud.normals.size()) + " floats for " + num(n) + " points (expected 0 or " +
             num(3 * n) + ")");
   if (!cloud.curvature.empty() && cloud.curvature.size() != n)
      refuse("curvature holds " + num(cloud.curvature.size()) + " values for " + num(n) + " points");
   if (cloud.height == 0) refuse("height is 0 (use 1 for an unorganized cloud)");
   if (n == 0 && cloud.height != 1) refuse("an empty cloud must have height 1");
   if (n % cloud.height != 0) refuse(num(n) + " points do not fill rows of height " + num(cloud.height));
   if (n / cloud.height > std::numeric_limits<std::uint32_t>::max()) refuse("more than 2^32 - 1 points per row");
   check_pose(cloud.viewpoint, what + ".viewpoint");
}

const char *pcd_encoding_name(PcdEncoding encoding) noexcept {
   switch (encoding) {
   case PcdEncoding::ascii: return "ascii";
   case PcdEncoding::binary: return "binary";
   default: return "binary_compressed";
   }
}

PcdReadResult parse_pcd(std::string_view bytes, const std::string &name) {
   if (bytes.empty()) fail_at_byte(name, 0, "the file is empty (0 bytes), expected a PCD header");
   PcdReadResult result;
   std::vector<PcdField> fields;
   std::array<std::uint64_t, kPcdKeyCount> seen_at{}; // line of each header keyword, 0 = absent
   int last_key = -1;
   std::uint64_t width = 0, height = 0, points = 0;
   bool have_data = false;

   detail::LineReader lines(bytes);
   detail::Line line;
   while (!have_data && lines.next(line)) {
      const std::string_view text = detail::trim(line.text);
      if (text.empty() || text[0] == '#') continue;
      const std::vector<std::string_view> words = detail::split_words(text);
      int key = -1;
      for (int k = 0; k < kPcdKeyCount; ++k)
         if (words[0] == kPcdKeyNames[k]) key = k;
      if (key < 0)
         fail_at_line(name, line.number, "unknown header line " + quoted(text) + " (expected " + kPcdOrder + ")");
      if (seen_at[key])
         fail_at_line(name, line.number, std::string("second ") + kPcdKeyNames[key] + " line (the first is line " +
                                            num(seen_at[key]) + ")");
      if (key < last_key)
         fail_at_line(name, line.number, std::string(kPcdKeyNames[key]) + " after " + kPcdKeyNames[last_key] +
                                            ": header lines must be in the order " + kPcdOrder);
      for (int k = 0; k < key; ++k)
         if (kPcdKeyRequired[k] && !seen_at[k])
            fail_at_line(name, line.number, std::string("the header has no ") + kPcdKeyNames[k] + " line before " +
                                               kPcdKeyNames[key] + " (order: " + kPcdOrder + ")");
      seen_at[key] = line.number;
      last_key = key;
      const std::size_t values = words.size() - 1;
      const auto one_value = [&] {
         if (values != 1)
            fail_at_line(name, line.number, std::string(kPcdKeyNames[key]) + " needs one value, found " + num(values));
         return words[1];
      };
      const auto per_field = [&] {
         if (values != fields.size())
            fail_at_line(name, line.number, std::string(kPcdKeyNames[key]) + " has " + num(values) +
                                               " entries but FIELDS has " + num(fields.size()));
      };
      switch (key) {
      case kVersion: {
         const std::string_view v = one_value();
         if (v != "0.7" && v != ".7" && v != "0.6" && v != ".6")
            fail_at_line(name, line.number, "unsupported VERSION " + quoted(v) + " (expected 0.7 or 0.6)");
         break;
      }
      case kFields:
         if (values == 0) fail_at_line(name, line.number, "FIELDS lists no fields");
         for (std::size_t i = 1; i < words.size(); ++i) {
            for (const PcdField &f : fields)
               if (f.name == words[i]) fail_at_line(name, line.number, "field " + quoted(words[i]) + " is listed twice");
            fields.push_back(PcdField{str(words[i])});
         }
         break;
      case kSize:
         per_field();
         for (std::size_t i = 0; i < fields.size(); ++i) {
            std::uint64_t size = 0;
            if (!detail::parse_u64(words[i + 1], size) || (size != 1 && size != 2 && size != 4 && size != 8))
               fail_at_line(name, line.number, "SIZE " + quoted(words[i + 1]) + " of field '" + fields[i].name +
                                                  "' is not 1, 2, 4 or 8");
            fields[i].size = static_cast<unsigned>(size);
         }
         break;
      case kType:
         per_field();
         for (std::size_t i = 0; i < fields.size(); ++i) {
            const std::string_view t = words[i + 1];
            if (t != "F" && t != "I" && t != "U")
               fail_at_line(name, line.number, "TYPE " + quoted(t) + " of field '" + fields[i].name + "' is not F, I or U");
            fields[i].type = t[0];
            if (fields[i].type == 'F' && fields[i].size != 4 && fields[i].size != 8)
               fail_at_line(name, line.number, "field '" + fields[i].name + "' has TYPE F with SIZE " +
                                                  num(fields[i].size) + "; floats have SIZE 4 or 8");
         }
         break;
      case kCount:
         per_field();
         for (std::size_t i = 0; i < fields.size(); ++i) {
            std::uint64_t count = 0;
            if (!detail::parse_u64(words[i + 1], count) || count == 0 || count > (1u << 20))
               fail_at_line(name, line.number, "COUNT " + quoted(words[i + 1]) + " of field '" + fields[i].name +
                                                  "' is not an integer in [1, 2^20]");
            fields[i].count = count;
         }
         break;
      case kWidth:
         if (!detail::parse_u64(one_value(), width) || width > std::numeric_limits<std::uint32_t>::max())
            fail_at_line(name, line.number, "WIDTH " + quoted(words[1]) + " is not an integer in [0, 2^32)");
         break;
      case kHeight:
         if (!detail::parse_u64(one_value(), height) || height == 0 || height > std::numeric_limits<std::uint32_t>::max())
            fail_at_line(name, line.number, "HEIGHT " + quoted(words[1]) + " is not an integer in [1, 2^32)");
         break;
      case kViewpoint:
         if (auto problem = parse_viewpoint(words, 1, result.cloud.viewpoint)) fail_at_line(name, line.number, *problem);
         break;
      case kPoints:
         if (!detail::parse_u64(one_value(), points))
            fail_at_line(name, line.number, "POINTS " + quoted(words[1]) + " is not a non-negative integer");
         if (width * height != points)
            fail_at_line(name, line.number, "WIDTH " + num(width) + " x HEIGHT " + num(height) + " = " +
                                               num(width * height) + " but POINTS is " + num(points));
         break;
      case kData: {
         const std::string_view encoding = one_value();
         if (encoding == "ascii") result.encoding = PcdEncoding::ascii;
         else if (encoding == "binary") result.encoding = PcdEncoding::binary;
         else if (encoding == "binary_compressed")
            fail_at_line(name, line.number, "DATA binary_compressed is not supported; save the cloud as binary or "
                                               "ascii (e.g. pcl_convert_pcd_ascii_binary in.pcd out.pcd 1)");
         else
            fail_at_line(name, line.number, "unknown DATA " + quoted(encoding) + " (expected ascii or binary)");
         have_data = true;
         break;
      }
      default: break;
      }
   }
   if (!have_data) fail_at_byte(name, bytes.size(), "the header ends without a DATA line (truncated?)");

   // The fields we keep must be scalar floats; the rest are read past.
   PcdLayout layout;
   std::uint64_t record_bytes = 0, tokens_per_point = 0;
   for (std::size_t i = 0; i < fields.size(); ++i) {
      PcdField &f = fields[i];
      f.byte_offset = record_bytes;
      f.token_offset = tokens_per_point;
      record_bytes += f.size * f.count;
      tokens_per_point += f.count;
      int *slot = nullptr;
      if (f.name == "x") slot = &layout.x;
      else if (f.name == "y") slot = &layout.y;
      else if (f.name == "z") slot = &layout.z;
      else if (f.name == "normal_x") slot = &layout.nx;
      else if (f.name == "normal_y") slot = &layout.ny;
      else if (f.name == "normal_z") slot = &layout.nz;
      else if (f.name == "curvature") slot = &layout.curvature;
      if (!slot) {
         result.skipped_fields.push_back(f.name);
         continue;
      }
      if (f.type != 'F' || f.count != 1)
         fail_at_line(name, f.type != 'F' ? seen_at[kType] : seen_at[kCount],
                      "field '" + f.name + "' must be TYPE F with COUNT 1");
      *slot = static_cast<int>(i);
   }
   for (const char *required : {"x", "y", "z"}) {
      bool found = false;
      for (const PcdField &f : fields) found = found || f.name == required;
      if (!found) fail_at_line(name, seen_at[kFields], std::string("FIELDS has no '") + required + "'");
   }
   const int normal_fields = (layout.nx >= 0) + (layout.ny >= 0) + (layout.nz >= 0);
   if (normal_fields != 0 && normal_fields != 3)
      fail_at_line(name, seen_at[kFields], "FIELDS has only some of normal_x normal_y normal_z");

   const std::size_t n = static_cast<std::size_t>(points);
   PointCloudData &cloud = result.cloud;
   cloud.height = static_cast<std::uint32_t>(height);
   if (n == 0) cloud.height = 1;
   const std::size_t data_offset = lines.offset();
   const std::size_t available = bytes.size() - data_offset;

   const auto store = [&](std::size_t i, const double *values) {
      cloud.xyz[3 * i + 0] = to_float(values[layout.x]);
      cloud.xyz[3 * i + 1] = to_float(values[layout.y]);
      cloud.xyz[3 * i + 2] = to_float(values[layout.z]);
      if (normal_fields == 3) {
         cloud.normals[3 * i + 0] = to_float(values[layout.nx]);
         cloud.normals[3 * i + 1] = to_float(values[layout.ny]);
         cloud.normals[3 * i + 2] = to_float(values[layout.nz]);
      }
      if (layout.curvature >= 0) cloud.curvature[i] = to_float(values[layout.curvature]);
   };
   const auto allocate = [&](std::size_t count) {
      cloud.xyz.resize(3 * count);
      if (normal_fields == 3) cloud.normals.resize(3 * count);
      if (layout.curvature >= 0) cloud.curvature.resize(count);
   };
   std::vector<double> kept(fields.size(), 0.0); // first element of each field, by field index
   std::vector<bool> keep(fields.size(), false);
   for (int f : {layout.x, layout.y, layout.z, layout.nx, layout.ny, layout.nz, layout.curvature})
      if (f >= 0) keep[static_cast<std::size_t>(f)] = true;

   if (result.encoding == PcdEncoding::binary) {
      const std::uint64_t whole_points = available / record_bytes;
      if (whole_points < points)
         fail_at_byte(name, bytes.size(),
                      "truncated: POINTS " + num(points) + " needs " + num(points) + " x " + num(record_bytes) +
                         " bytes of binary data from byte " + num(data_offset) + ", the file has " + num(available) +
                         " (" + num(whole_points) + " whole points)");
      const std::uint64_t used = points * record_bytes;
      if (available != used)
         fail_at_byte(name, data_offset + used,
                      num(available - used) + " bytes after the last of the " + num(points) + " points");
      allocate(n);
      for (std::size_t i = 0; i < n; ++i) {
         const char *record = bytes.data() + data_offset + i * record_bytes;
         for (std::size_t f = 0; f < fields.size(); ++f)
            if (keep[f]) kept[f] = read_binary_value(record + fields[f].byte_offset, fields[f]);
         store(i, kept.data());
      }
   } else {
      // Each point is one line of tokens_per_point numbers; blank lines are ignored.
      const std::size_t bound = available / (2 * tokens_per_point) + 1; // a value and a separator each
      allocate(n < bound ? n : bound);
      std::size_t i = 0;
      while (i < n) {
         if (!lines.next(line))
            fail_at_line(name, lines.next_number(),
                         "truncated at byte " + num(bytes.size()) + ": POINTS is " + num(points) +
                            " but the data ends after " + num(i) + " points");
         const std::vector<std::string_view> tokens = detail::split_words(line.text);
         if (tokens.empty()) continue;
         if (tokens.size() != tokens_per_point)
            fail_at_line(name, line.number, "point " + num(i) + " has " + num(tokens.size()) + " values, FIELDS and COUNT need " +
                                               num(tokens_per_point));
         for (std::size_t f = 0; f < fields.size(); ++f)
            for (std::uint64_t c = 0; c < fields[f].count; ++c) {
               const std::string_view token = tokens[fields[f].token_offset + c];
               double value = 0;
               if (!detail::parse_double(token, value))
                  fail_at_line(name, line.number, "value " + quoted(token) + " of field '" + fields[f].name + "' in point " +
                                                     num(i) + " is not a number");
               if (c == 0) kept[f] = value;
            }
         if (i >= cloud.size()) allocate(cloud.size() * 2 > i + 1 ? cloud.size() * 2 : i + 1);
         store(i, kept.data());
         ++i;
      }
      if (cloud.size() != n) allocate(n);
      while (lines.next(line))
         if (!detail::trim(line.text).empty())
            fail_at_line(name, line.number, "data after the last of the " + num(points) + " points");
   }
   count_non_finite(cloud, result.non_finite_points, result.non_finite_normals, &result.non_finite_curvatures);
   return result;
}

PcdReadResult load_pcd(const std::string &path) { return parse_pcd(detail::read_file_bytes(path), path); }

std::string format_pcd(const PointCloudData &cloud, PcdEncoding encoding) {
   check_point_cloud_data(cloud, "point cloud");
   if (encoding == PcdEncoding::binary_compressed)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "PCD binary_compressed is not supported for writing; use binary");
   const std::size_t n = cloud.size();
   const bool normals = !cloud.normals.empty(), curvature = !cloud.curvature.empty();
   const std::size_t columns = 3 + (normals ? 3 : 0) + (curvature ? 1 : 0);
   std::string fields = "x y z", repeated;
   if (normals) fields += " normal_x normal_y normal_z";
   if (curvature) fields += " curvature";
   const auto per_column = [&](const char *value) {
      std::string line;
      for (std::size_t c = 0; c < columns; ++c) line += (c ? " " : "") + std::string(value);
      return line;
   };
   std::string out = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
   out += "FIELDS " + fields + "\n";
   out += "SIZE " + per_column("4") + "\nTYPE " + per_column("F") + "\nCOUNT " + per_column("1") + "\n";
   out += "WIDTH " + num(n / cloud.height) + "\nHEIGHT " + num(cloud.height) + "\n";
   out += "VIEWPOINT " + viewpoint_text(cloud.viewpoint) + "\n";
   out += "POINTS " + num(n) + "\n";
   out += std::string("DATA ") + pcd_encoding_name(encoding) + "\n";
   float record[7];
   for (std::size_t i = 0; i < n; ++i) {
      std::size_t k = 0;
      for (int a = 0; a < 3; ++a) record[k++] = cloud.xyz[3 * i + a];
      if (normals)
         for (int a = 0; a < 3; ++a) record[k++] = cloud.normals[3 * i + a];
      if (curvature) record[k++] = cloud.curvature[i];
      if (encoding == PcdEncoding::binary) {
         for (std::size_t c = 0; c < k; ++c) detail::append_little_endian(out, record[c]);
      } else {
         for (std::size_t c = 0; c < k; ++c) {
            if (c) out += ' ';
            out += detail::format_float(record[c]);
         }
         out += '\n';
      }
   }
   return out;
}

void save_pcd(const PointCloudData &cloud, const std::string &path, PcdEncoding encoding) {
   const std::string text = format_pcd(cloud, encoding);
   detail::write_file_atomically(path, [&](std::ostream &out) { out.write(text.data(), std::streamsize(text.size())); });
}

// ---------------------------------------------------------------------------------------------- PLY

namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct PlyTypeInfo {
   PlyType type;
   const char *name;
   const char *alias;
   unsigned size;
   bool integer;
   double min, max;
};

constexpr PlyTypeInfo kPlyTypes[] = {
   {PlyType::int8, "char", "int8", 1, true, -128.0, 127.0},
   {PlyType::uint8, "uchar", "uint8", 1, true, 0.0, 255.0},
   {PlyType::int16, "short", "int16", 2, true, -32768.0, 32767.0},
   {PlyType::uint16, "ushort", "uint16", 2, true, 0.0, 65535.0},
   {PlyType::int32, "int", "int32", 4, true, -2147483648.0, 2147483647.0},
   {PlyType::uint32, "uint", "uint32", 4, true, 0.0, 4294967295.0},
   {PlyType::float32, "float", "float32", 4, false, 0.0, 0.0},
   {PlyType::float64, "double", "float64", 8, false, 0.0, 0.0},
};

const PlyTypeInfo &info(PlyType type) { return kPlyTypes[static_cast<int>(type)]; }

const PlyTypeInfo *find_ply_type(std::string_view name) {
   for (const PlyTypeInfo &t : kPlyTypes)
      if (name == t.name || name == t.alias) return &t;
   return nullptr;
}

struct PlyProperty {
   std::string name;
   PlyType type = PlyType::float32;  ///< scalar type, or a list's item type
   bool is_list = false;
   PlyType count_type = PlyType::uint8; ///< a list's length type
};

struct PlyElement {
   std::string name;
   std::uint64_t count = 0;
   std::uint64_t line = 0;
   std::vector<PlyProperty> properties;
};

/// Reads the body value by value, in either encoding, with a bounds check before every read and the
/// byte or line of the failure in every message.
class PlyBody {
public:
   PlyBody(std::string_view bytes, std::size_t start, std::uint64_t first_line, PlyFormat format, const std::string &name)
      : bytes_(bytes), pos_(start), lines_(bytes, start, first_line), format_(format), name_(name) {}

   /// Starts instance `index` of `element` (an ASCII line).
   void begin(const PlyElement &element, std::uint64_t index) {
      element_ = &element;
      index_ = index;
      if (format_ != PlyFormat::ascii) return;
      detail::Line line;
      do {
         if (!lines_.next(line))
            fail_at_line(name_, lines_.next_number(),
                         "truncated at byte " + num(bytes_.size()) + ": the file ends before " + where() +
                            "; the header's element count is larger than the data");
         tokens_ = detail::split_words(line.text);
      } while (tokens_.empty());
      line_ = line.number;
      token_ = 0;
   }

   /// Ends the instance: an ASCII line must hold nothing more.
   void end() {
      if (format_ == PlyFormat::ascii && token_ != tokens_.size())
         fail_at_line(name_, line_, where() + " has " + num(tokens_.size()) + " values, its properties use " + num(token_));
   }

   /// One value of `type` for `property`.
   double read(PlyType type, const std::string &property) {
      const PlyTypeInfo &t = info(type);
      if (format_ == PlyFormat::ascii) {
         if (token_ >= tokens_.size())
            fail_at_line(name_, line_, where() + " ends after " + num(tokens_.size()) + " values, before property '" +
                                          property + "'");
         const std::string_view token = tokens_[token_++];
         if (t.integer) {
            std::int64_t v = 0;
            if (!detail::parse_i64(token, v) || double(v) < t.min || double(v) > t.max)
               fail_at_line(name_, line_, "property '" + property + "' of " + where() + ": " + quoted(token) +
                                             " is not a " + t.name + " (an integer in [" + detail::format_double(t.min) +
                                             ", " + detail::format_double(t.max) + "])");
            return double(v);
         }
         double v = 0;
         if (!detail::parse_double(token, v))
            fail_at_line(name_, line_, "property '" + property + "' of " + where() + ": " + quoted(token) + " is not a number");
         return t.type == PlyType::float32 ? double(to_float(v)) : v;
      }
      need(t.size, property);
      const char *p = bytes_.data() + pos_;
      pos_ += t.size;
      const detail::ByteOrder order =
         format_ == PlyFormat::binary_big_endian ? detail::ByteOrder::big : detail::ByteOrder::little;
      switch (type) {
      case PlyType::int8: return detail::load_scalar<std::int8_t>(p, order);
      case PlyType::uint8: return detail::load_scalar<std::uint8_t>(p, order);
      case PlyType::int16: return detail::load_scalar<std::int16_t>(p, order);
      case PlyType::uint16: return detail::load_scalar<std::uint16_t>(p, order);
      case PlyType::int32: return detail::load_scalar<std::int32_t>(p, order);
      case PlyType::uint32: return detail::load_scalar<std::uint32_t>(p, order);
      case PlyType::float32: return detail::load_scalar<float>(p, order);
      default: return detail::load_scalar<double>(p, order);
      }
   }

   /// A list's length; its items must fit in what is left of the data.
   std::uint64_t read_list_length(const PlyProperty &property) {
      const std::size_t at = location();
      const double length = read(property.count_type, property.name + " (list length)");
      if (length < 0) fail_here(at, "list '" + property.name + "' of " + where() + " has negative length " + detail::format_double(length));
      const auto items = static_cast<std::uint64_t>(length);
      if (format_ != PlyFormat::ascii) {
         const std::uint64_t item_size = info(property.type).size;
         if (items > (bytes_.size() - pos_) / item_size)
            fail_at_byte(name_, bytes_.size(),
                         "truncated: list '" + property.name + "' of " + where() + " has " + num(items) + " items of " +
                            num(item_size) + " bytes from byte " + num(pos_) + ", the file has " +
                            num(bytes_.size() - pos_) + " left");
      } else if (items > tokens_.size() - token_) {
         fail_at_line(name_, line_, "list '" + property.name + "' of " + where() + " has length " + num(items) +
                                       " but only " + num(tokens_.size() - token_) + " values follow on the line");
      }
      return items;
   }

   /// Refuses `problem` at `at` (a byte offset, or in ASCII the current line).
   [[noreturn]] void fail_here(std::size_t at, const std::string &problem) const {
      if (format_ == PlyFormat::ascii) fail_at_line(name_, line_, problem);
      fail_at_byte(name_, at, problem);
   }

   /// Byte offset of the next binary value (meaningless for ASCII, where lines are reported).
   std::size_t location() const { return pos_; }

   /// Upper bound on how many more instances of `element` the data can hold (for reserving memory).
   std::uint64_t capacity_for(const PlyElement &element) const {
      if (format_ == PlyFormat::ascii) return (bytes_.size() - lines_.offset()) / 2 + 1;
      std::uint64_t minimum = 0;
      for (const PlyProperty &p : element.properties) minimum += info(p.is_list ? p.count_type : p.type).size;
      return minimum == 0 ? element.count : (bytes_.size() - pos_) / minimum;
   }

   /// Fails when anything but blank lines (ASCII) or nothing (binary) follows the last element.
   void expect_end() {
      if (format_ != PlyFormat::ascii) {
         if (pos_ != bytes_.size())
            fail_at_byte(name_, pos_, num(bytes_.size() - pos_) + " bytes after the last element");
         return;
      }
      detail::Line line;
      while (lines_.next(line))
         if (!detail::trim(line.text).empty()) fail_at_line(name_, line.number, "data after the last element");
   }

   std::string where() const {
      return "element '" + element_->name + "' " + num(index_) + " of " + num(element_->count);
   }

private:
   void need(std::size_t size, const std::string &property) const {
      if (bytes_.size() - pos_ < size)
         fail_at_byte(name_, bytes_.size(),
                      "truncated: property '" + property + "' of " + where() + " needs " + num(size) + " bytes at byte " +
                         num(pos_) + "; the header's element count is larger than the data");
   }

   std::string_view bytes_;
   std::size_t pos_;
   detail::LineReader lines_;
   PlyFormat format_;
   const std::string &name_;
   const PlyElement *element_ = nullptr;
   std::uint64_t index_ = 0;
   std::vector<std::string_view> tokens_;
   std::size_t token_ = 0;
   std::uint64_t line_ = 0;
};

int find_property(const PlyElement &element, std::initializer_list<const char *> names) {
   for (std::size_t i = 0; i < element.properties.size(); ++i)
      for (const char *n : names)
         if (element.properties[i].name == n) return static_cast<int>(i);
   return -1;
}

} // namespace

const char *ply_format_name(PlyFormat format) noexcept {
   switch (format) {
   case PlyFormat::ascii: return "ascii";
   case PlyFormat::binary_little_endian: return "binary_little_endian";
   default: return "binary_big_endian";
   }
}

PlyReadResult parse_ply(std::string_view bytes, const std::string &name) {
   if (bytes.empty()) fail_at_byte(name, 0, "the file is empty (0 bytes), expected a PLY header");
   PlyReadResult result;
   detail::LineReader lines(bytes);
   detail::Line line;
   lines.next(line);
   if (line.text != "ply")
      fail_at_line(name, 1, "bad magic: a PLY file starts with the line 'ply' (found " + quoted(line.text) + ")");

   std::vector<PlyElement> elements;
   bool have_format = false, have_end = false;
   while (!have_end && lines.next(line)) {
      const std::string_view text = detail::trim(line.text);
      const std::vector<std::string_view> words = detail::split_words(text);
      if (words.empty()) fail_at_line(name, line.number, "blank line in the PLY header");
      const std::string_view keyword = words[0];
      if (keyword == "comment") {
         if (words.size() >= 2 && words[1] == "VIEWPOINT")
            if (auto problem = parse_viewpoint(words, 2, result.cloud.viewpoint)) fail_at_line(name, line.number, *problem);
         continue;
      }
      if (keyword == "obj_info") continue;
      if (keyword == "format") {
         if (have_format) fail_at_line(name, line.number, "second 'format' line");
         if (!elements.empty()) fail_at_line(name, line.number, "'format' must come before the elements");
         if (words.size() != 3) fail_at_line(name, line.number, "'format' needs a format and a version, e.g. 'format ascii 1.0'");
         if (words[1] == "ascii") result.format = PlyFormat::ascii;
         else if (words[1] == "binary_little_endian") result.format = PlyFormat::binary_little_endian;
         else if (words[1] == "binary_big_endian") result.format = PlyFormat::binary_big_endian;
         else
            fail_at_line(name, line.number, "unknown format " + quoted(words[1]) +
                                               " (expected ascii, binary_little_endian or binary_big_endian)");
         if (words[2] != "1.0") fail_at_line(name, line.number, "unsupported PLY version " + quoted(words[2]) + " (expected 1.0)");
         have_format = true;
      } else if (keyword == "element") {
         if (!have_format) fail_at_line(name, line.number, "'element' before the 'format' line");
         PlyElement element;
         if (words.size() != 3 || !detail::parse_u64(words[2], element.count))
            fail_at_line(name, line.number, "expected 'element <name> <count>', found " + quoted(text));
         element.name = str(words[1]);
         element.line = line.number;
         for (const PlyElement &e : elements)
            if (e.name == element.name) fail_at_line(name, line.number, "element '" + element.name + "' is declared twice");
         elements.push_back(std::move(element));
      } else if (keyword == "property") {
         if (elements.empty()) fail_at_line(name, line.number, "'property' before any 'element'");
         PlyProperty property;
         const PlyTypeInfo *type = nullptr;
         if (words.size() == 5 && words[1] == "list") {
            const PlyTypeInfo *count_type = find_ply_type(words[2]);
            type = find_ply_type(words[3]);
            if (!count_type || !count_type->integer)
               fail_at_line(name, line.number, "list length type " + quoted(words[2]) + " is not an integer type");
            if (!type) fail_at_line(name, line.number, "unknown property type " + quoted(words[3]));
            property.is_list = true;
            property.count_type = count_type->type;
            property.name = str(words[4]);
         } else if (words.size() == 3) {
            type = find_ply_type(words[1]);
            if (!type) fail_at_line(name, line.number, "unknown property type " + quoted(words[1]));
            property.name = str(words[2]);
         } else {
            fail_at_line(name, line.number, "expected 'property <type> <name>' or 'property list <type> <type> <name>', found " +
                                               quoted(text));
         }
         property.type = type->type;
         PlyElement &element = elements.back();
         if (find_property(element, {property.name.c_str()}) >= 0)
            fail_at_line(name, line.number, "property '" + property.name + "' of element '" + element.name + "' is declared twice");
         element.properties.push_back(std::move(property));
      } else if (keyword == "end_header") {
         if (words.size() != 1) fail_at_line(name, line.number, "'end_header' must be alone on its line");
         if (!have_format) fail_at_line(name, line.number, "the header has no 'format' line");
         have_end = true;
      } else {
         fail_at_line(name, line.number, "unknown header line " + quoted(text) +
                                            " (expected format, comment, obj_info, element, property or end_header)");
      }
   }
   if (!have_end) fail_at_byte(name, bytes.size(), "the header ends without 'end_header' (truncated?)");
   if (result.format != PlyFormat::ascii && !line.terminated)
      fail_at_byte(name, bytes.size(), "the file ends inside the 'end_header' line (truncated)");

   // Which properties we keep.
   const PlyElement *vertex = nullptr;
   for (const PlyElement &e : elements)
      if (e.name == "vertex") vertex = &e;
   if (!vertex) fail_at_line(name, line.number, "the header declares no 'vertex' element");
   const int px = find_property(*vertex, {"x"}), py = find_property(*vertex, {"y"}), pz = find_property(*vertex, {"z"});
   const int pnx = find_property(*vertex, {"nx", "normal_x"}), pny = find_property(*vertex, {"ny", "normal_y"}),
             pnz = find_property(*vertex, {"nz", "normal_z"}), pcurv = find_property(*vertex, {"curvature"});
   if (px < 0 || py < 0 || pz < 0) fail_at_line(name, vertex->line, "element 'vertex' lacks property x, y or z");
   const int normal_count = (pnx >= 0) + (pny >= 0) + (pnz >= 0);
   if (normal_count != 0 && normal_count != 3)
      fail_at_line(name, vertex->line, "element 'vertex' has only some of nx ny nz");
   for (int p : {px, py, pz, pnx, pny, pnz, pcurv})
      if (p >= 0 && vertex->properties[p].is_list)
         fail_at_line(name, vertex->line, "vertex property '" + vertex->properties[p].name + "' must be a scalar, not a list");
   const std::uint64_t vertex_count = vertex->count;
   if (vertex_count > std::numeric_limits<std::uint32_t>::max())
      fail_at_line(name, vertex->line, "more than 2^32 - 1 vertices");

   PlyBody body(bytes, lines.offset(), lines.next_number(), result.format, name);
   PointCloudData &cloud = result.cloud;
   std::vector<double> values;
   for (const PlyElement &element : elements) {
      const bool is_vertex = &element == vertex;
      const int index_list = element.name == "face" ? find_property(element, {"vertex_indices", "vertex_index"}) : -1;
      const bool is_face = index_list >= 0 && element.properties[index_list].is_list;
      if (is_face && !info(element.properties[index_list].type).integer)
         fail_at_line(name, element.line, "face list '" + element.properties[index_list].name + "' must have integer items");
      if (!is_vertex && !is_face) result.skipped_elements.push_back(element.name);
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
         const int ip = static_cast<int>(p);
         const bool kept = is_vertex ? (ip == px || ip == py || ip == pz || ip == pnx || ip == pny || ip == pnz || ip == pcurv)
                                     : is_face && ip == index_list;
         if ((is_vertex || is_face) && !kept) result.skipped_properties.push_back(element.name + "." + element.properties[p].name);
      }
      if (is_vertex) {
         const std::uint64_t capacity = body.capacity_for(element);
         const std::size_t reserve = static_cast<std::size_t>(element.count < capacity ? element.count : capacity);
         cloud.xyz.reserve(3 * reserve);
         if (normal_count == 3) cloud.normals.reserve(3 * reserve);
         if (pcurv >= 0) cloud.curvature.reserve(reserve);
      }
      values.assign(element.properties.size(), 0.0);
      std::vector<std::uint32_t> polygon;
      for (std::uint64_t i = 0; i < element.count; ++i) {
         body.begin(element, i);
         for (std::size_t p = 0; p < element.properties.size(); ++p) {
            const PlyProperty &property = element.properties[p];
            if (!property.is_list) {
               values[p] = body.read(property.type, property.name);
               continue;
            }
            const std::uint64_t items = body.read_list_length(property);
            const bool indices = is_face && static_cast<int>(p) == index_list;
            if (indices) {
               if (items < 3)
                  body.fail_here(body.location(), "face " + num(i) + " has " + num(items) + " vertices; a face needs at least 3");
               polygon.clear();
            }
            for (std::uint64_t k = 0; k < items; ++k) {
               const std::size_t at = body.location();
               const double v = body.read(property.type, property.name);
               if (!indices) continue;
               if (v < 0 || v >= double(vertex_count))
                  body.fail_here(at, "face " + num(i) + ": vertex index " + detail::format_double(v) + " is outside [0, " +
                                        num(vertex_count) + ")");
               polygon.push_back(static_cast<std::uint32_t>(v));
            }
            if (indices) {
               ++result.face_count;
               for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
                  result.triangles.push_back(polygon[0]);
                  result.triangles.push_back(polygon[k]);
                  result.triangles.push_back(polygon[k + 1]);
               }
            }
         }
         body.end();
         if (is_vertex) {
            for (int p : {px, py, pz}) cloud.xyz.push_back(to_float(values[p]));
            if (normal_count == 3)
               for (int p : {pnx, pny, pnz}) cloud.normals.push_back(to_float(values[p]));
            if (pcurv >= 0) cloud.curvature.push_back(to_float(values[pcurv]));
         }
      }
   }
   body.expect_end();
   count_non_finite(cloud, result.non_finite_points, result.non_finite_normals, nullptr);
   return result;
}

PlyReadResult load_ply(const std::string &path) { return parse_ply(detail::read_file_bytes(path), path); }

std::string format_ply(const PointCloudData &cloud, PlyFormat format) {
   check_point_cloud_data(cloud, "point cloud");
   const std::size_t n = cloud.size();
   const bool normals = !cloud.normals.empty(), curvature = !cloud.curvature.empty();
   std::string out = "ply\nformat " + std::string(ply_format_name(format)) + " 1.0\ncomment written by gaze\n";
   out += "comment VIEWPOINT " + viewpoint_text(cloud.viewpoint) + "\n";
   out += "element vertex " + num(n) + "\nproperty float x\nproperty float y\nproperty float z\n";
   if (normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
   if (curvature) out += "property float curvature\n";
   out += "end_header\n";
   float record[7];
   for (std::size_t i = 0; i < n; ++i) {
      std::size_t k = 0;
      for (int a = 0; a < 3; ++a) record[k++] = cloud.xyz[3 * i + a];
      if (normals)
         for (int a = 0; a < 3; ++a) record[k++] = cloud.normals[3 * i + a];
      if (curvature) record[k++] = cloud.curvature[i];
      if (format == PlyFormat::ascii) {
         for (std::size_t c = 0; c < k; ++c) {
            if (c) out += ' ';
            out += detail::format_float(record[c]);
         }
         out += '\n';
      } else {
         for (std::size_t c = 0; c < k; ++c) {
            if (format == PlyFormat::binary_little_endian) {
               detail::append_little_endian(out, record[c]);
            } else {
               std::string le;
               detail::append_little_endian(le, record[c]);
               out.append(le.rbegin(), le.rend());
            }
         }
      }
   }
   return out;
}

void save_ply(const PointCloudData &cloud, const std::string &path, PlyFormat format) {
   const std::string text = format_ply(cloud, format);
   detail::write_file_atomically(path, [&](std::ostream &out) { out.write(text.data(), std::streamsize(text.size())); });
}

} // namespace gaze::io
