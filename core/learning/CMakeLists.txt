autocolor_library(learning
  SOURCES
    structure_view.cpp
    sample_extraction.cpp
    internal/ray_cast.cpp
    internal/known_colors.cpp
    internal/anchor.cpp
    internal/sample_spread.cpp
  PUBLIC autocolor::world autocolor::color autocolor::opencv Eigen3::Eigen)
