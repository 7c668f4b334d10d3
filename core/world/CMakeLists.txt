# The world model Λ: sources of gaze_core in core/world/.

# Occupancy math (SPEC.md Eqs. 7–16): sensor model, entropy, information gain, collision terms.
# Header-mostly (the per-voxel functions are inline); no dependency beyond the ABI headers.
target_sources(gaze_core PRIVATE
  occupancy_math.cpp)

# The world model itself: Λ (OctoMap of record + dense mirror) and Γ, and its queries.
target_sources(gaze_core PRIVATE
  world_config.cpp
  world.cpp
  world_files.cpp)
