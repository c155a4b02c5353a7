#include "core/color/internal/table_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include <Eigen/LU>

namespace autocolor::color::internal {
namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

// A labelled cell's winner is at least as dense as the lowest of all the models' thresholds (the winner is at
// least as dense as some model that is likely there). So along a row only the cells where a model reaches that
// floor need its density: the rest of the row can neither win nor make the cell likely. The builder evaluates
// each model only over that stretch, which makes its cost follow the models' extent, not the table's size.
struct CellRange {
  int begin = 0, end = 0;  // [begin, end) along Cr
  bool empty() const { return begin >= end; }
};

// A Gaussian's log-density along a Cr row is A + e (B + C e), e = cr_center - mean_cr: the quadratic form
// split into its (y, cb) part, computed once per row, and its Cr part, computed once per model.
struct GaussianRows {
  Eigen::Matrix3d precision;
  Eigen::Vector3d mean;
  double log_peak;
  std::vector<double> cr_offsets;  // e for every Cr cell
};

// Only the (y_bin, cb_bin) rows with samples get their Cr bins' log-densities: histograms are sparse, and
// a dense log table per model would cost more to allocate than to use.
struct HistogramRows {
  struct Row {
    int first_bin, last_bin;  // Cr bins [first, last] that reach the floor; first > last when none do
    std::size_t offset;       // where the row's log-densities start in `logs`, kNoSamples for an empty row
  };
  static constexpr std::size_t kNoSamples = std::numeric_limits<std::size_t>::max();
  int bins;
  std::vector<Row> rows;                   // per (y_bin, cb_bin)
  std::vector<double> logs;                // bins log-densities for every row that has samples
  std::vector<int> bin_of_cell;            // channel bin of every cell (same along each channel)
  std::vector<int> first_cell, end_cell;   // cells [first, end) of every bin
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
    HistogramRows& h = p.h;
    h.bins = model.bins_per_channel;
    const std::size_t bins = static_cast<std::size_t>(h.bins);
    h.rows.assign(bins * bins, {h.bins, -1, HistogramRows::kNoSamples});
    for (std::size_t row = 0; row < h.rows.size(); ++row) {
      const auto counts = model.counts.begin() + static_cast<std::ptrdiff_t>(row * bins);
      if (std::none_of(counts, counts + h.bins, [](double c) { return c > 0.0; })) continue;
      h.rows[row].offset = h.logs.size();
      for (std::size_t bin = 0; bin < bins; ++bin) h.logs.push_back(log_density_of_count(model, counts[bin]));
    }
    h.first_cell.assign(h.bins, cells);
    h.end_cell.assign(h.bins, 0);
    for (int c = 0; c < cells; ++c) {
      const int bin = channel_bin(cell_center_level(c, bits), h.bins);
      h.bin_of_cell.push_back(bin);
      h.first_cell[bin] = std::min(h.first_cell[bin], c);
      h.end_cell[bin] = c + 1;
    }
  }
  return p;
}

void find_histogram_row_bins(HistogramRows& h, double floor) {
  for (HistogramRows::Row& row : h.rows) {
    if (row.offset == HistogramRows::kNoSamples) continue;
    for (int bin = 0; bin < h.bins; ++bin)
      if (h.logs[row.offset + static_cast<std::size_t>(bin)] >= floor) {
        row.first_bin = std::min(row.first_bin, bin);
        row.last_bin = bin;
      }
  }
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
inline void combine(RowState& row, const PreparedModel& m, CellRange range, Value value) {
  double* __restrict best = row.best.data();
  double* __restrict arg = row.arg.data();
  double* __restrict margin = row.margin.data();
  for (int t = range.begin; t < range.end; ++t) {
    const double v = value(t);
    const bool better = v > best[t];
    best[t] = better ? v : best[t];
    arg[t] = better ? m.index : arg[t];
    margin[t] = std::max(margin[t], v - m.threshold);
  }
}

// Evaluates one model along the row (y_cell, cb_cell) where it can matter; false if nowhere.
bool evaluate_row(RowState& row, bool& row_started, const PreparedModel& m, int y_cell, int cb_cell, int bits,
                  double floor) {
  const int cells = 1 << bits;
  CellRange range;
  if (m.gaussian) {
    const GaussianRows& g = m.g;
    const double dy = cell_center_level(y_cell, bits) - g.mean[0];
    const double dcb = cell_center_level(cb_cell, bits) - g.mean[1];
    const Eigen::Matrix3d& p = g.precision;
    const double a = g.log_peak - 0.5 * (p(0, 0) * dy * dy + 2.0 * p(0, 1) * dy * dcb + p(1, 1) * dcb * dcb);
    const double b = -(p(0, 2) * dy + p(1, 2) * dcb);
    const double c = -0.5 * p(2, 2);
    // a + b e + c e^2 >= floor between the roots; widened by a cell so rounding never drops a cell.
    const double discriminant = b * b - 4.0 * c * (a - floor);
    if (discriminant < 0.0) return false;
    const double half_width = std::sqrt(discriminant) / (-2.0 * c), vertex = -b / (2.0 * c);
    const double width = 1 << (8 - bits);
    const double first = (vertex - half_width - g.cr_offsets[0]) / width - 1.0;
    const double last = (vertex + half_width - g.cr_offsets[0]) / width + 1.0;
    range = {static_cast<int>(std::clamp(std::floor(first), 0.0, double(cells))),
             static_cast<int>(std::clamp(std::floor(last) + 1.0, 0.0, double(cells)))};
    if (range.empty()) return false;
    if (!row_started) row.reset(), row_started = true;
    const double* __restrict e = g.cr_offsets.data();
    combine(row, m, range, [=](int t) { return a + e[t] * (b + c * e[t]); });
  } else {
    const HistogramRows& h = m.h;
    const HistogramRows::Row& hist_row =
        h.rows[static_cast<std::size_t>(h.bin_of_cell[y_cell]) * h.bins + h.bin_of_cell[cb_cell]];
    if (hist_row.first_bin > hist_row.last_bin) return false;
    range = {h.first_cell[hist_row.first_bin], h.end_cell[hist_row.last_bin]};
    if (!row_started) row.reset(), row_started = true;
    const double* __restrict logs = h.logs.data() + hist_row.offset;
    const int* __restrict bin = h.bin_of_cell.data();
    combine(row, m, range, [=](int t) { return logs[bin[t]]; });
  }
  return true;
}

// Fills the Y planes y_first, y_first + stride, ... (interleaved so threads share the models' extent evenly).
void fill_y_planes(std::span<const PreparedModel> prepared, std::span<const Label> label_of_model, int bits,
                   double floor, int y_first, int stride, Label* table) {
  const int cells = 1 << bits;
  RowState row(cells);
  for (int y = y_first; y < cells; y += stride) {
    for (int cb = 0; cb < cells; ++cb) {
      bool row_started = false;
      for (const PreparedModel& m : prepared) evaluate_row(row, row_started, m, y, cb, bits, floor);
      if (!row_started) continue;  // the table starts unknown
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
  double floor = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < models.size(); ++i) {
    prepared.push_back(prepare(models[i], static_cast<double>(i), bits_per_channel, likely_mass));
    label_of_model.push_back(models[i].label);
    floor = std::min(floor, prepared.back().threshold);
  }
  std::vector<Label> table(static_cast<std::size_t>(cells) * cells * cells, kUnknownLabel);
  if (prepared.empty()) return table;
  for (PreparedModel& p : prepared)
    if (!p.gaussian) find_histogram_row_bins(p.h, floor);

  const int workers = std::clamp(threads, 1, cells);
  std::vector<std::jthread> helpers;
  for (int w = 1; w < workers; ++w)
    helpers.emplace_back(fill_y_planes, std::span<const PreparedModel>(prepared),
                         std::span<const Label>(label_of_model), bits_per_channel, floor, w, workers, table.data());
  fill_y_planes(prepared, label_of_model, bits_per_channel, floor, 0, workers, table.data());
  helpers.clear();  // joins
  return table;
}

}  // namespace autocolor::color::internal
