autocolor_library(sim
  SOURCES illuminant.cpp materials.cpp scene.cpp renderer.cpp sensor.cpp legged_motion.cpp frame_simulator.cpp
          simulated_robot.cpp camera_stats.cpp random_views.cpp
  PUBLIC autocolor::scenario autocolor::agent autocolor::world autocolor::color autocolor::opencv)
# The per-pixel loops call std::sqrt; without errno it compiles to a vector square root, so the loops vectorise.
target_compile_options(autocolor_sim PRIVATE -fno-math-errno)
