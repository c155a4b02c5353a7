#include "core/planning/feasibility_model.hpp"

#include <cassert>

#include <opencv2/core.hpp>

namespace autocolor::planning {

namespace {
constexpr int kColorCount = static_cast<int>(kPlannedColors.size());
constexpr const char* kCountsFormat = "autocolor-feasibility-counts";
}  // namespace

FeasibilityCounts::FeasibilityCounts(const PoseGrid& grid)
    : grid_(grid),
      successes_(static_cast<std::size_t>(grid.size() * kPlannedSubsetCount * kColorCount), 0.0),
      attempts_(successes_.size(), 0.0) {}

int FeasibilityCounts::slot(int cell, FieldColor color, ColorSet known) const {
  assert(planned_index(color) >= 0 && cell >= 0 && cell < grid_.size());
  return (cell * kPlannedSubsetCount + planned_subset_index(known)) * kColorCount + planned_index(color);
}

void FeasibilityCounts::record(const world::Pose2D& pose, FieldColor color, ColorSet known, bool success) {
  if (planned_index(color) < 0)
    throw FeasibilityModelError(std::string("feasibility counts: ") + std::string(color::name_of(color)) +
                                " is not a planned color");
  const auto s = static_cast<std::size_t>(slot(grid_.cell_of(pose), color, known));
  attempts_[s] += 1;
  if (success) successes_[s] += 1;
}

double FeasibilityCounts::successes(int cell, FieldColor color, ColorSet known) const {
  return successes_[static_cast<std::size_t>(slot(cell, color, known))];
}
double FeasibilityCounts::attempts(int cell, FieldColor color, ColorSet known) const {
  return attempts_[static_cast<std::size_t>(slot(cell, color, known))];
}
double FeasibilityCounts::total_attempts() const {
  double total = 0;
  for (double a : attempts_) total += a;
  return total;
}

std::string FeasibilityCounts::write() const {
  cv::FileStorage storage(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  storage << "format" << kCountsFormat << "format_version" << kFormatVersion;
  storage << "nx" << grid_.nx() << "ny" << grid_.ny() << "ntheta" << grid_.ntheta();
  storage << "cell_x_mm" << grid_.cell_x_mm() << "cell_y_mm" << grid_.cell_y_mm();
  storage << "successes" << successes_ << "attempts" << attempts_;
  return storage.releaseAndGetString();
}

FeasibilityCounts FeasibilityCounts::read(const std::string& bytes) {
  cv::FileStorage storage;
  try {
    storage.open(bytes, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& error) {
    throw FeasibilityModelError(std::string("feasibility counts: not readable: ") + error.what());
  }
  if (!storage.isOpened() || static_cast<std::string>(storage["format"]) != kCountsFormat)
    throw FeasibilityModelError("feasibility counts: format: not autocolor feasibility counts");
  if (static_cast<int>(storage["format_version"]) != kFormatVersion)
    throw FeasibilityModelError("feasibility counts: format_version: expected " + std::to_string(kFormatVersion));
  const int nx = storage["nx"], ny = storage["ny"], ntheta = storage["ntheta"];
  const double cell_x = storage["cell_x_mm"], cell_y = storage["cell_y_mm"];
  if (nx < 1 || ny < 1 || ntheta < 1 || nx * ny * ntheta > 1'000'000 || !(cell_x > 0) || !(cell_y > 0))
    throw FeasibilityModelError("feasibility counts: grid: nx, ny, ntheta, cell_x_mm, cell_y_mm must be positive");
  FeasibilityCounts counts(PoseGrid(nx, ny, ntheta, cell_x, cell_y));
  std::vector<double> successes, attempts;
  storage["successes"] >> successes;
  storage["attempts"] >> attempts;
  if (successes.size() != counts.successes_.size() || attempts.size() != counts.attempts_.size())
    throw FeasibilityModelError("feasibility counts: successes/attempts: expected " +
                                std::to_string(counts.attempts_.size()) + " values each");
  for (std::size_t i = 0; i < attempts.size(); ++i)
    if (!(successes[i] >= 0 && successes[i] <= attempts[i]))
      throw FeasibilityModelError("feasibility counts: successes[" + std::to_string(i) +
                                  "]: must lie between 0 and its attempts");
  counts.successes_ = std::move(successes);
  counts.attempts_ = std::move(attempts);
  return counts;
}

std::string FeasibilityOptions::validation_error() const {
  if (std::string problem = view.validation_error(); !problem.empty()) return "view: " + problem;
  if (std::string problem = smoothing.validation_error(); !problem.empty()) return problem;
  if (!(prior_success >= 0 && prior_success <= 1)) return "prior_success must lie in [0, 1]";
  if (!(prior_attempts > 0)) return "prior_attempts must be positive";
  if (std::string problem = route.validation_error(); !problem.empty()) return "route: " + problem;
  return {};
}

FeasibilityModel FeasibilityModel::build(const world::FieldStructure& field, const PoseGrid& grid,
                                         const FeasibilityOptions& options,
                                         const std::optional<FeasibilityCounts>& counts) {
  if (std::string problem = options.validation_error(); !problem.empty())
    throw FeasibilityModelError("feasibility options: " + problem);
  if (counts && (counts->grid().nx() != grid.nx() || counts->grid().ny() != grid.ny() ||
                 counts->grid().ntheta() != grid.ntheta() || counts->grid().cell_x_mm() != grid.cell_x_mm() ||
                 counts->grid().cell_y_mm() != grid.cell_y_mm()))
    throw FeasibilityModelError("feasibility counts: their grid differs from the planner's grid");

  FeasibilityModel model(grid, world::Router(field, options.route));
  const std::size_t slots = static_cast<std::size_t>(grid.size() * kPlannedSubsetCount * kColorCount);
  model.feasible_.assign(slots, 0);
  model.probability_.assign(slots, 0.0);
  model.feasible_cells_.assign(static_cast<std::size_t>(kPlannedSubsetCount * kColorCount), {});

  // Visibility does not depend on what is known; the structure rule does.
  for (int cell = 0; cell < grid.size(); ++cell) {
    const world::Pose2D centre = grid.centre(cell);
    if (!model.router_.can_stand(centre.position())) continue;
    for (FieldColor color : kPlannedColors) {
      const std::vector<BandView> views = usable_views(field, color, centre, options.view);
      for (int subset = 0; subset < kPlannedSubsetCount; ++subset) {
        const ColorSet known = known_from_planned_subset(subset);
        for (const BandView& view : views)
          if (band_offers_color(field.objects[static_cast<std::size_t>(view.object)], view.band, known)) {
            model.feasible_[static_cast<std::size_t>(model.slot(cell, color, known))] = 1;
            break;
          }
      }
    }
  }

  for (int subset = 0; subset < kPlannedSubsetCount; ++subset) {
    const ColorSet known = known_from_planned_subset(subset);
    for (FieldColor color : kPlannedColors) {
      std::vector<double> successes(static_cast<std::size_t>(grid.size()), 0.0), attempts = successes;
      if (counts)
        for (int cell = 0; cell < grid.size(); ++cell) {
          successes[static_cast<std::size_t>(cell)] = counts->successes(cell, color, known);
          attempts[static_cast<std::size_t>(cell)] = counts->attempts(cell, color, known);
        }
      successes = smooth_cells(successes, grid, options.smoothing);
      attempts = smooth_cells(attempts, grid, options.smoothing);
      std::vector<int>& cells = model.feasible_cells_[static_cast<std::size_t>(subset * kColorCount + planned_index(color))];
      for (int cell = 0; cell < grid.size(); ++cell) {
        const auto s = static_cast<std::size_t>(model.slot(cell, color, known));
        if (!model.feasible_[s]) continue;
        const auto c = static_cast<std::size_t>(cell);
        model.probability_[s] = (successes[c] + options.prior_attempts * options.prior_success) /
                                (attempts[c] + options.prior_attempts);
        if (model.probability_[s] > 0) cells.push_back(cell);
      }
    }
  }
  return model;
}

const std::vector<int>& FeasibilityModel::feasible_cells(FieldColor color, ColorSet known) const {
  assert(planned_index(color) >= 0);
  return feasible_cells_[static_cast<std::size_t>(planned_subset_index(known) * kColorCount + planned_index(color))];
}

}  // namespace autocolor::planning
