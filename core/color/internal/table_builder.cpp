#include "core/color/internal/table_builder.hpp"

#include <algorithm>
#include <limits>
#include <thread>

#include <Eigen/LU>

namespace autocolor::color::internal {
namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

// A Gaussian's log-density along a Cr row is A + e (B + C e), e = cr_center - mean_cr: the quadratic form
// split into its (y, cb) part, computed once per row, and its Cr part, computed once per model.
struct GaussianRows {
  Eigen::Matrix3d precision;
  Eigen::Vector3d mean;
  double log_peak;
  std::vector<double> cr_offsets;  // e for every Cr cell
};

struct HistogramRows {
  int bins;
  std::vector<double> log_bins;
  std::vector<int> bin_of_cell;  // channel bin of every cell (same along each channel)
};

struct PreparedModel {
  double index;      // position in the model list, as a double so the combine loop stays one lane width
  double threshold;  // likely_log_density_threshold
  bool gaussian;
  GaussianRows g;
  HistogramRows h;
};

PreparedModel prepare(const LabelledModel& labelled, double index, int bits, double likely_mass) {
  const int cells = 1 << bits;
  PreparedModel p{index, likely_log_density_threshold(labelled.model, likely_mass),
                  std::holds_alternative<GaussianModel>(labelled.model), {}, {}};
  if (p.gaussian) {
    const auto& model = std::get<GaussianModel>(labelled.model);
    p.g.precision = model.covariance.inverse();
    p.g.mean = model.mean;
    p.g.log_peak = log_peak_density(model);
    for (int c = 0; c < cells; ++c) p.g.cr_offsets.push_back(cell_center_level(c, bits) - model.mean[2]);
  } else {
    const auto& model = std::get<HistogramModel>(labelled.model);
    p.h.bins = model.bins_per_channel;
    p.h.log_bins = bin_log_densities(model);
    for (int c = 0; c < cells; ++c) p.h.bin_of_cell.push_back(channel_bin(cell_center_level(c, bits), p.h.bins));
  }
  return p;
}

// Running argmax of the log-density (best, arg) and the best margin over each model's own threshold.
struct RowState {
  explicit RowState(int cells) : best(cells), arg(cells), margin(cells) {}
  void reset() {
    std::fill(best.begin(), best.end(), kMinusInfinity);
    std::fill(arg.begin(), arg.end(), -1.0);
    std::fill(margin.begin(), margin.end(), kMinusInfinity);
  }
  std::vector<double> best, arg, margin;
};

template <typename Value>
inline void combine(RowState& row, const PreparedModel& m, int cells, Value value) {
  double* __restrict best = row.best.data();
  double* __restrict arg = row.arg.data();
  double* __restrict margin = row.margin.data();
  for (int t = 0; t < cells; ++t) {
    const double v = value(t);
    const bool better = v > best[t];
    best[t] = better ? v : best[t];
    arg[t] = better ? m.index : arg[t];
    margin[t] = std::max(margin[t], v - m.threshold);
  }
}

void evaluate_row(RowState& row, const PreparedModel& m, int y_cell, int cb_cell, int bits) {
  const int cells = 1 << bits;
  if (m.gaussian) {
    const GaussianRows& g = m.g;
    const double dy = cell_center_level(y_cell, bits) - g.mean[0];
    const double dcb = cell_center_level(cb_cell, bits) - g.mean[1];
    const Eigen::Matrix3d& p = g.precision;
    const double a = g.log_peak - 0.5 * (p(0, 0) * dy * dy + 2.0 * p(0, 1) * dy * dcb + p(1, 1) * dcb * dcb);
    const double b = -(p(0, 2) * dy + p(1, 2) * dcb);
    const double c = -0.5 * p(2, 2);
    const double* __restrict e = g.cr_offsets.data();
    combine(row, m, cells, [=](int t) { return a + e[t] * (b + c * e[t]); });
  } else {
    const HistogramRows& h = m.h;
    const double* __restrict logs =
        h.log_bins.data() +
        (static_cast<std::size_t>(h.bin_of_cell[y_cell]) * h.bins + h.bin_of_cell[cb_cell]) * h.bins;
    const int* __restrict bin = h.bin_of_cell.data();
    combine(row, m, cells, [=](int t) { return logs[bin[t]]; });
  }
}

void fill_y_range(std::span<const PreparedModel> prepared, std::span<const Label> label_of_model, int bits,
                  int y_begin, int y_end, Label* table) {
  const int cells = 1 << bits;
  RowState row(cells);
  for (int y = y_begin; y < y_end; ++y) {
    for (int cb = 0; cb < cells; ++cb) {
      row.reset();
      for (const PreparedModel& m : prepared) evaluate_row(row, m, y, cb, bits);
      Label* out = table + ((static_cast<std::size_t>(y) << bits) + cb) * cells;
      for (int t = 0; t < cells; ++t)
        out[t] = row.margin[t] >= 0.0 ? label_of_model[static_cast<std::size_t>(row.arg[t])] : kUnknownLabel;
    }
  }
}

}  // namespace

std::vector<Label> build_table(std::span<const LabelledModel> models, int bits_per_channel, double likely_mass,
                               int threads) {
  const int cells = 1 << bits_per_channel;
  std::vector<PreparedModel> prepared;
  std::vector<Label> label_of_model;
  for (std::size_t i = 0; i < models.size(); ++i) {
    prepared.push_back(prepare(models[i], static_cast<double>(i), bits_per_channel, likely_mass));
    label_of_model.push_back(models[i].label);
  }
  std::vector<Label> table(static_cast<std::size_t>(cells) * cells * cells, kUnknownLabel);
  if (prepared.empty()) return table;

  const int workers = std::clamp(threads, 1, cells);
  const auto range_begin = [&](int w) { return cells * w / workers; };
  std::vector<std::jthread> helpers;
  for (int w = 1; w < workers; ++w)
    helpers.emplace_back(fill_y_range, std::span<const PreparedModel>(prepared),
                         std::span<const Label>(label_of_model), bits_per_channel, range_begin(w),
                         range_begin(w + 1), table.data());
  fill_y_range(prepared, label_of_model, bits_per_channel, 0, range_begin(1), table.data());
  helpers.clear();  // joins
  return table;
}

}  // namespace autocolor::color::internal
