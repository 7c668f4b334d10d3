#include "plugins/camera-sim/obj_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gaze::camera_sim {

namespace {

[[noreturn]] void refuse(const std::string &name, size_t line, const std::string &what) {
   throw std::runtime_error(name + ":" + std::to_string(line) + ": " + what);
}

/// The vertex index of one face corner ("7", "7/2", "7//3", "-1/…"), 0-based.
uint32_t corner_index(const std::string &token, size_t vertex_count, const std::string &name, size_t line) {
   const std::string head = token.substr(0, token.find('/'));
   errno = 0;
   char *end = nullptr;
   const long long i = std::strtoll(head.c_str(), &end, 10);
   if (head.empty() || *end != '\0' || errno == ERANGE) refuse(name, line, "face corner \"" + token + "\" is not an index");
   const long long resolved = i < 0 ? static_cast<long long>(vertex_count) + i : i - 1;
   if (i == 0 || resolved < 0 || resolved >= static_cast<long long>(vertex_count))
      refuse(name, line, "face index " + head + " is out of range (" + std::to_string(vertex_count) + " vertices so far)");
   return static_cast<uint32_t>(resolved);
}

} // namespace

TriangleMesh parse_obj(std::istream &in, const std::string &name) {
   TriangleMesh mesh;
   std::string text;
   std::vector<uint32_t> corners;
   for (size_t line = 1; std::getline(in, text); ++line) {
      if (const size_t hash = text.find('#'); hash != std::string::npos) text.resize(hash);
      std::istringstream words(text);
      std::string keyword;
      if (!(words >> keyword)) continue;
      if (keyword == "v") {
         std::string word;
         for (int k = 0; k < 3; ++k) {
            if (!(words >> word)) refuse(name, line, "a vertex needs three coordinates");
            char *end = nullptr;
            const double value = std::strtod(word.c_str(), &end);
            if (*end != '\0') refuse(name, line, "vertex coordinate \"" + word + "\" is not a number");
            if (!std::isfinite(value) || std::fabs(value) > 3.0e38)
               refuse(name, line, "vertex coordinate " + word + " is not a finite float");
            mesh.vertices.push_back(static_cast<float>(value));
         }
      } else if (keyword == "f") {
         corners.clear();
         for (std::string token; words >> token;) corners.push_back(corner_index(token, mesh.vertex_count(), name, line));
         if (corners.size() < 3) refuse(name, line, "a face needs at least three corners");
         for (size_t k = 1; k + 1 < corners.size(); ++k)
            mesh.triangles.insert(mesh.triangles.end(), {corners[0], corners[k], corners[k + 1]});
      }
   }
   if (in.bad()) throw std::runtime_error(name + ": read error");
   if (mesh.triangles.empty()) throw std::runtime_error(name + ": no faces (an OBJ mesh needs at least one \"f\" line)");
   return mesh;
}

TriangleMesh read_obj(const std::string &path) {
   std::ifstream in(path);
   if (!in) throw std::runtime_error("cannot open \"" + path + "\": " + std::strerror(errno));
   return parse_obj(in, path);
}

} // namespace gaze::camera_sim
