#include "plugins/camera-sim/shapes.h"

#include <cmath>
#include <stdexcept>

namespace gaze::camera_sim {

TriangleMesh box_mesh(const std::array<double, 3> &lo, const std::array<double, 3> &hi) {
   TriangleMesh m;
   for (int i = 0; i < 8; ++i) {  // bit 0: x, bit 1: y, bit 2: z
      m.vertices.push_back(static_cast<float>(i & 1 ? hi[0] : lo[0]));
      m.vertices.push_back(static_cast<float>(i & 2 ? hi[1] : lo[1]));
      m.vertices.push_back(static_cast<float>(i & 4 ? hi[2] : lo[2]));
   }
   // Two triangles per face, each listed counter-clockwise seen from outside.
   m.triangles = {0, 2, 3, 0, 3, 1,   // z = lo
                  4, 5, 7, 4, 7, 6,   // z = hi
                  0, 1, 5, 0, 5, 4,   // y = lo
                  2, 6, 7, 2, 7, 3,   // y = hi
                  0, 4, 6, 0, 6, 2,   // x = lo
                  1, 3, 7, 1, 7, 5};  // x = hi
   return m;
}

TriangleMesh uv_sphere_mesh(double radius, uint32_t slices, uint32_t stacks) {
   if (slices < 3 || stacks < 2 || !(radius > 0)) throw std::invalid_argument("uv_sphere_mesh: needs radius > 0, slices >= 3, stacks >= 2");
   TriangleMesh m;
   auto vertex = [&](double x, double y, double z) {
      m.vertices.push_back(static_cast<float>(radius * x));
      m.vertices.push_back(static_cast<float>(radius * y));
      m.vertices.push_back(static_cast<float>(radius * z));
   };
   vertex(0, 0, 1);  // north pole: index 0
   for (uint32_t i = 1; i < stacks; ++i) {
      const double polar = M_PI * i / stacks;
      for (uint32_t j = 0; j < slices; ++j) {
         const double azimuth = 2 * M_PI * j / slices;
         vertex(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
      }
   }
   vertex(0, 0, -1);  // south pole
   const uint32_t south = static_cast<uint32_t>(m.vertex_count() - 1);
   auto ring = [&](uint32_t i, uint32_t j) { return 1 + (i - 1) * slices + j % slices; };
   for (uint32_t j = 0; j < slices; ++j) m.triangles.insert(m.triangles.end(), {0, ring(1, j), ring(1, j + 1)});
   for (uint32_t i = 1; i + 1 < stacks; ++i)
      for (uint32_t j = 0; j < slices; ++j) {
         const uint32_t a = ring(i, j), b = ring(i, j + 1), c = ring(i + 1, j), d = ring(i + 1, j + 1);
         m.triangles.insert(m.triangles.end(), {a, c, d, a, d, b});
      }
   for (uint32_t j = 0; j < slices; ++j)
      m.triangles.insert(m.triangles.end(), {south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
   return m;
}

} // namespace gaze::camera_sim
