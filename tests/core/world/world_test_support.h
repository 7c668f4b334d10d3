#pragma once
/// @file world_test_support.h
/// @brief Feeding a World the synthetic can-on-a-table views of the perception tests.

#include "core/perception/synthetic_scene.h"
#include "core/world/world.h"

#include <vector>

namespace gaze::test {

/// @brief Integrates the view of `scene` from `eye` as a world-frame cloud with its sensor origin.
inline IntegrationReport integrate_view(World &world, const Scene &scene, const gaze_vec3_t &eye) {
   const std::vector<float> xyz = render(scene, eye);
   gaze_cloud_t cloud{};
   cloud.count = xyz.size() / 3;
   cloud.stride = 3 * sizeof(float);
   cloud.positions = xyz.data();
   cloud.sensor_origin = eye;
   return world.integrate_cloud(cloud);
}

} // namespace gaze::test
