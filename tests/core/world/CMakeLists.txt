# Tests of core/world/.

# Occupancy math (SPEC.md Eqs. 7–16 and its reference values).
target_sources(gaze_core_tests PRIVATE
  test_occupancy_math.cpp)

# The world model: integration into Λ and Γ, visible sets, occupancy, config.
target_sources(gaze_core_tests PRIVATE
  test_world.cpp)

# Files: Λ and Γ saved and loaded back; malformed files refused.
target_sources(gaze_core_tests PRIVATE
  test_world_files.cpp)

# The hand in the world: hand queries and swept volumes with the world's defaults.
target_sources(gaze_core_tests PRIVATE
  test_world_hand.cpp)
