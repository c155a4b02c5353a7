autocolor_library(learning
  SOURCES
    structure_view.cpp
    sample_extraction.cpp
    learned_colors.cpp
    appearance_review.cpp
    review_view.cpp
    gaze.cpp
    pose_tracker.cpp
    learning_session.cpp
    localizing_tracker.cpp
    known_color_tracker.cpp
    structure_plan.cpp
    planned_steps.cpp
    camera_calibration.cpp
    internal/ray_cast.cpp
    internal/known_colors.cpp
    internal/anchor.cpp
    internal/sample_spread.cpp
    internal/view_registration.cpp
    internal/chroma_blob.cpp
  PUBLIC autocolor::world autocolor::color autocolor::illumination autocolor::agent autocolor::planning
         autocolor::opencv Eigen3::Eigen)
# The trackers' SelfAdjointEigenSolver instantiates Eigen's AVX-512 kernels.
autocolor_quiet_gcc12_intrinsics(autocolor_learning)
