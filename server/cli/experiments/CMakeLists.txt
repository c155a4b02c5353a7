# The paper's experiments on the simulated robot, as functions the CLI and the tests share.
autocolor_library(experiments
  SOURCES localize_experiment.cpp
  PUBLIC autocolor::agent autocolor::sim autocolor::scenario autocolor::color)
