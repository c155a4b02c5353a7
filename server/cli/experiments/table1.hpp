#pragma once
// `autocolor experiment table1`: the paper's Table I (planning success, localization and segmentation with the
// learned map vs the labelled one, robot time to learn) over challenging configurations.
#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_table1_experiment(CLI::App& experiment);

}  // namespace autocolor::cli
