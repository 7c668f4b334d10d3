#include "core/objects/mesh_file.h"

#include "core/common/error.h"
#include "core/io/io_detail.h"
#include "core/io/point_cloud_file.h"
#include "core/objects/mesh_geometry.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <unordered_map>

namespace gaze {

namespace {

using io::detail::fail_at_byte;
using io::detail::fail_at_line;
using io::detail::quoted;

std::string num(uint64_t n) { return std::to_string(n); }

/// Drops degenerate triangles and refuses a file left without any.
MeshReadResult finish(MeshReadResult result, const std::string &name) {
   const size_t total = result.mesh.triangle_count();
   result.report.degenerate_triangles = drop_degenerate_triangles(result.mesh);
   if (result.mesh.triangles.empty())
      fail(GAZE_ERROR_IO, name + ": all " + num(total) + " triangles are degenerate (repeated vertex or zero area)");
   return result;
}

/// Turns triangle soup (STL) into shared vertices: corners with bit-identical coordinates (−0 = +0) merge.
class VertexWelder {
public:
   explicit VertexWelder(TriangleMesh &mesh) : mesh_(mesh) {}
   uint32_t add(const float p[3]) {
      Key key;
      for (int k = 0; k < 3; ++k) {
         const float v = p[k] == 0.0f ? 0.0f : p[k];
         std::memcpy(&key[k], &v, sizeof v);
      }
      const auto [it, inserted] = index_.try_emplace(key, static_cast<uint32_t>(mesh_.vertex_count()));
      if (inserted)
         for (int k = 0; k < 3; ++k) mesh_.vertices.push_back(p[k] == 0.0f ? 0.0f : p[k]);
      else
         ++merged_;
      return it->second;
   }
   size_t merged() const { return merged_; }

private:
   using Key = std::array<uint32_t, 3>;
   struct Hash {
      size_t operator()(const Key &k) const {
         uint64_t h = 0xcbf29ce484222325ULL;
         for (uint32_t v : k) h = (h ^ v) * 0x100000001b3ULL;
         return static_cast<size_t>(h ^ (h >> 32));
      }
   };
   TriangleMesh &mesh_;
   std::unordered_map<Key, uint32_t, Hash> index_;
   size_t merged_ = 0;
};

std::string_view without_comment(std::string_view text) {
   const size_t hash = text.find('#');
   return hash == std::string_view::npos ? text : text.substr(0, hash);
}

bool starts_with_solid(std::string_view bytes) {
   size_t i = 0;
   while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
   if (bytes.substr(i, 5) != "solid") return false;
   return i + 5 == bytes.size() || std::isspace(static_cast<unsigned char>(bytes[i + 5]));
}

MeshReadResult parse_stl_binary(std::string_view bytes, const std::string &name) {
   using io::detail::ByteOrder;
   using io::detail::load_scalar;
   if (bytes.size() < 84)
      fail_at_byte(name, bytes.size(), "truncated: a binary STL starts with an 80-byte header and a 4-byte triangle count; the file has " +
                                           num(bytes.size()) + " bytes");
   const uint64_t count = load_scalar<uint32_t>(bytes.data() + 80, ByteOrder::little);
   const uint64_t expected = 84 + 50 * count;
   if (bytes.size() < expected) {
      const uint64_t broken = (bytes.size() - 84) / 50;
      fail_at_byte(name, bytes.size(), "truncated: the header declares " + num(count) + " triangles (" + num(expected) +
                                           " bytes) but the file ends inside triangle " + num(broken));
   }
   if (bytes.size() > expected)
      fail_at_byte(name, expected, num(bytes.size() - expected) + " bytes after the last of the " + num(count) +
                                       " triangles the header declares");
   if (count == 0) fail_at_byte(name, 80, "the header declares 0 triangles: not a mesh");
   MeshReadResult result;
   result.report.format = "stl-binary";
   result.report.faces = count;
   VertexWelder welder(result.mesh);
   for (uint64_t t = 0; t < count; ++t) {
      const uint64_t base = 84 + 50 * t + 12;  // past the facet normal
      for (int c = 0; c < 3; ++c) {
         float p[3];
         for (int k = 0; k < 3; ++k) p[k] = load_scalar<float>(bytes.data() + base + 12 * c + 4 * k, ByteOrder::little);
         if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            fail_at_byte(name, base + 12 * c, "triangle " + num(t) + " corner " + num(c) + " has a non-finite coordinate");
         result.mesh.triangles.push_back(welder.add(p));
      }
   }
   result.report.merged_vertices = welder.merged();
   return finish(std::move(result), name);
}

MeshReadResult parse_stl_ascii(std::string_view bytes, const std::string &name) {
   using io::detail::Line;
   using io::detail::LineReader;
   using io::detail::parse_double;
   using io::detail::parse_float;
   using io::detail::split_words;
   MeshReadResult result;
   result.report.format = "stl-ascii";
   VertexWelder welder(result.mesh);
   enum class State { outside, solid, facet, loop, end_facet } state = State::outside;
   std::vector<uint32_t> loop;
   LineReader lines(bytes);
   Line line;
   uint64_t last_line = 0;
   const auto expect = [&](const std::vector<std::string_view> &w, const char *what) {
      fail_at_line(name, line.number, std::string("expected ") + what + ", got " + quoted(w.empty() ? "" : w[0]));
   };
   while (lines.next(line)) {
      last_line = line.number;
      const std::vector<std::string_view> w = split_words(line.text);
      if (w.empty()) continue;
      switch (state) {
      case State::outside:
         if (w[0] != "solid") expect(w, "'solid'");
         state = State::solid;
         break;
      case State::solid:
         if (w[0] == "endsolid") {
            state = State::outside;
         } else if (w[0] == "facet") {
            if (w.size() != 5 || w[1] != "normal") fail_at_line(name, line.number, "expected 'facet normal nx ny nz'");
            for (size_t k = 2; k < 5; ++k) {
               double v;
               if (!parse_double(w[k], v)) fail_at_line(name, line.number, "facet normal component " + quoted(w[k]) + " is not a number");
            }
            state = State::facet;
         } else {
            expect(w, "'facet' or 'endsolid'");
         }
         break;
      case State::facet:
         if (w.size() != 2 || w[0] != "outer" || w[1] != "loop") expect(w, "'outer loop'");
         loop.clear();
         state = State::loop;
         break;
      case State::loop:
         if (w[0] == "vertex") {
            if (w.size() != 4) fail_at_line(name, line.number, "expected 'vertex x y z'");
            float p[3];
            for (int k = 0; k < 3; ++k) {
               if (!parse_float(w[1 + k], p[k])) fail_at_line(name, line.number, "vertex coordinate " + quoted(w[1 + k]) + " is not a number");
               if (!std::isfinite(p[k])) fail_at_line(name, line.number, "vertex coordinate " + quoted(w[1 + k]) + " is not finite");
            }
            loop.push_back(welder.add(p));
         } else if (w[0] == "endloop") {
            if (loop.size() < 3) fail_at_line(name, line.number, "a facet needs at least 3 vertices, this one has " + num(loop.size()));
            for (size_t k = 1; k + 1 < loop.size(); ++k) {
               result.mesh.triangles.push_back(loop[0]);
               result.mesh.triangles.push_back(loop[k]);
               result.mesh.triangles.push_back(loop[k + 1]);
            }
            ++result.report.faces;
            state = State::end_facet;
         } else {
            expect(w, "'vertex' or 'endloop'");
         }
         break;
      case State::end_facet:
         if (w[0] != "endfacet") expect(w, "'endfacet'");
         state = State::solid;
         break;
      }
   }
   if (state != State::outside) fail_at_line(name, last_line + 1, "the file ends inside a solid (no 'endsolid')");
   if (result.report.faces == 0) fail(GAZE_ERROR_IO, name + ": no facets: not a mesh");
   result.report.merged_vertices = welder.merged();
   return finish(std::move(result), name);
}

} // namespace

MeshReadResult parse_obj(std::string_view bytes, const std::string &name) {
   using io::detail::Line;
   using io::detail::LineReader;
   using io::detail::parse_float;
   using io::detail::parse_i64;
   using io::detail::split_words;
   using io::detail::trim;
   if (bytes.empty()) fail(GAZE_ERROR_IO, name + ": empty file");
   MeshReadResult result;
   result.report.format = "obj";
   TriangleMesh &mesh = result.mesh;
   LineReader lines(bytes);
   Line line;
   std::vector<uint32_t> polygon;
   while (lines.next(line)) {
      const std::vector<std::string_view> w = split_words(trim(without_comment(line.text)));
      if (w.empty()) continue;
      if (w[0] == "v") {
         if (w.size() < 4) fail_at_line(name, line.number, "a vertex needs x y z, got " + num(w.size() - 1) + " values");
         for (size_t k = 1; k < w.size(); ++k) {
            float v;
            if (!parse_float(w[k], v)) fail_at_line(name, line.number, "vertex value " + quoted(w[k]) + " is not a number");
            if (k <= 3) {
               if (!std::isfinite(v)) fail_at_line(name, line.number, "vertex coordinate " + quoted(w[k]) + " is not finite");
               mesh.vertices.push_back(v);
            }
         }
      } else if (w[0] == "f") {
         if (w.size() < 4) fail_at_line(name, line.number, "a face needs at least 3 vertices, got " + num(w.size() - 1));
         polygon.clear();
         const int64_t defined = static_cast<int64_t>(mesh.vertex_count());
         for (size_t k = 1; k < w.size(); ++k) {
            const std::string_view ref = w[k].substr(0, w[k].find('/'));
            int64_t index;
            if (!parse_i64(ref, index)) fail_at_line(name, line.number, "face vertex " + quoted(w[k]) + " is not an index");
            const int64_t resolved = index > 0 ? index - 1 : defined + index;  // negative: relative to the last vertex
            if (index == 0 || resolved < 0 || resolved >= defined)
               fail_at_line(name, line.number, "vertex index " + std::to_string(index) + " is outside the " + num(uint64_t(defined)) +
                                                   " vertices defined so far (1.." + num(uint64_t(defined)) + ", or -1..-" +
                                                   num(uint64_t(defined)) + ")");
            polygon.push_back(static_cast<uint32_t>(resolved));
         }
         for (size_t k = 1; k + 1 < polygon.size(); ++k) {
            mesh.triangles.push_back(polygon[0]);
            mesh.triangles.push_back(polygon[k]);
            mesh.triangles.push_back(polygon[k + 1]);
         }
         ++result.report.faces;
      } else {
         ++result.report.skipped_lines;
      }
   }
   if (result.report.faces == 0) fail(GAZE_ERROR_IO, name + ": no faces ('f' lines): not a mesh");
   return finish(std::move(result), name);
}

MeshReadResult parse_stl(std::string_view bytes, const std::string &name) {
   if (bytes.empty()) fail(GAZE_ERROR_IO, name + ": empty file");
   bool ascii = starts_with_solid(bytes) && bytes.find('\0') == std::string_view::npos;
   if (ascii && bytes.size() >= 84) {
      const uint64_t count = io::detail::load_scalar<uint32_t>(bytes.data() + 80, io::detail::ByteOrder::little);
      if (bytes.size() == 84 + 50 * count) ascii = false;
   }
   return ascii ? parse_stl_ascii(bytes, name) : parse_stl_binary(bytes, name);
}

MeshReadResult parse_ply_mesh(std::string_view bytes, const std::string &name) {
   if (bytes.empty()) fail(GAZE_ERROR_IO, name + ": empty file");
   io::PlyReadResult ply = io::parse_ply(bytes, name);
   MeshReadResult result;
   result.report.format = std::string("ply-") + io::ply_format_name(ply.format);
   result.report.faces = ply.face_count;
   const std::vector<float> &xyz = ply.cloud.xyz;
   for (size_t i = 0; i < xyz.size(); ++i)
      if (!std::isfinite(xyz[i])) fail(GAZE_ERROR_IO, name + ": vertex " + num(i / 3) + " has a non-finite coordinate");
   if (ply.triangles.empty()) fail(GAZE_ERROR_IO, name + ": no faces: a point cloud, not a mesh");
   result.mesh.vertices = std::move(ply.cloud.xyz);
   result.mesh.triangles = std::move(ply.triangles);
   return finish(std::move(result), name);
}

MeshReadResult load_mesh(const std::string &path) {
   std::string extension = std::filesystem::path(path).extension().string();
   for (char &c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
   if (extension != ".obj" && extension != ".stl" && extension != ".ply")
      fail(GAZE_ERROR_INVALID_ARGUMENT, path + ": unknown mesh file extension '" + extension + "' (known: .obj, .stl, .ply)");
   const std::string bytes = io::detail::read_file_bytes(path);
   if (extension == ".obj") return parse_obj(bytes, path);
   if (extension == ".stl") return parse_stl(bytes, path);
   return parse_ply_mesh(bytes, path);
}

std::string format_obj(const TriangleMesh &mesh) {
   check_mesh(mesh, "format_obj");
   std::string out = "# gaze mesh: " + num(mesh.vertex_count()) + " vertices, " + num(mesh.triangle_count()) + " triangles\n";
   for (size_t i = 0; i < mesh.vertex_count(); ++i)
      out += "v " + io::detail::format_float(mesh.vertices[3 * i]) + " " + io::detail::format_float(mesh.vertices[3 * i + 1]) + " " +
             io::detail::format_float(mesh.vertices[3 * i + 2]) + "\n";
   for (size_t t = 0; t < mesh.triangle_count(); ++t)
      out += "f " + num(mesh.triangles[3 * t] + 1ull) + " " + num(mesh.triangles[3 * t + 1] + 1ull) + " " +
             num(mesh.triangles[3 * t + 2] + 1ull) + "\n";
   return out;
}

void save_obj(const TriangleMesh &mesh, const std::string &path) {
   const std::string text = format_obj(mesh);
   io::detail::write_file_atomically(path, [&](std::ostream &out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

std::string format_stl(const TriangleMesh &mesh) {
   check_mesh(mesh, "format_stl");
   using io::detail::append_little_endian;
   std::string out = "gaze binary STL";
   out.resize(80, ' ');
   append_little_endian<uint32_t>(out, static_cast<uint32_t>(mesh.triangle_count()));
   for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const Eigen::Vector3d a = vertex(mesh, mesh.triangles[3 * t]), b = vertex(mesh, mesh.triangles[3 * t + 1]),
                            c = vertex(mesh, mesh.triangles[3 * t + 2]);
      Eigen::Vector3d n = (b - a).cross(c - a);
      n = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) append_little_endian<float>(out, static_cast<float>(n[k]));
      for (int corner = 0; corner < 3; ++corner)
         for (int k = 0; k < 3; ++k) append_little_endian<float>(out, mesh.vertices[3 * mesh.triangles[3 * t + corner] + k]);
      append_little_endian<uint16_t>(out, 0);
   }
   return out;
}

void save_stl(const TriangleMesh &mesh, const std::string &path) {
   const std::string bytes = format_stl(mesh);
   io::detail::write_file_atomically(path, [&](std::ostream &out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

std::string format_ply_mesh(const TriangleMesh &mesh) {
   check_mesh(mesh, "format_ply_mesh");
   std::string out = "ply\nformat ascii 1.0\ncomment gaze mesh\nelement vertex " + num(mesh.vertex_count()) +
                     "\nproperty float x\nproperty float y\nproperty float z\nelement face " + num(mesh.triangle_count()) +
                     "\nproperty list uchar uint vertex_indices\nend_header\n";
   for (size_t i = 0; i < mesh.vertex_count(); ++i)
      out += io::detail::format_float(mesh.vertices[3 * i]) + " " + io::detail::format_float(mesh.vertices[3 * i + 1]) + " " +
             io::detail::format_float(mesh.vertices[3 * i + 2]) + "\n";
   for (size_t t = 0; t < mesh.triangle_count(); ++t)
      out += "3 " + num(mesh.triangles[3 * t]) + " " + num(mesh.triangles[3 * t + 1]) + " " + num(mesh.triangles[3 * t + 2]) + "\n";
   return out;
}

void save_ply_mesh(const TriangleMesh &mesh, const std::string &path) {
   const std::string text = format_ply_mesh(mesh);
   io::detail::write_file_atomically(path, [&](std::ostream &out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

void save_mesh(const TriangleMesh &mesh, const std::string &path) {
   std::string extension = std::filesystem::path(path).extension().string();
   for (char &c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
   if (extension == ".obj") return save_obj(mesh, path);
   if (extension == ".stl") return save_stl(mesh, path);
   if (extension == ".ply") return save_ply_mesh(mesh, path);
   fail(GAZE_ERROR_INVALID_ARGUMENT, path + ": unknown mesh extension \"" + extension + "\" (.obj, .stl or .ply)");
}

} // namespace gaze
