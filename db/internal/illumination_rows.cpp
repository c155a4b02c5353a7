#include "db/internal/illumination_rows.hpp"

#include <cmath>
#include <stdexcept>

#include <SQLiteCpp/Statement.h>

#include "core/color/color_map_serialization.hpp"
#include "db/internal/connection.hpp"

namespace autocolor::db::internal {
namespace {

nlohmann::json model_parameters(const color::ColorModel& model) {
  if (const auto* g = std::get_if<color::GaussianModel>(&model)) {
    nlohmann::json covariance = nlohmann::json::array();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) covariance.push_back(g->covariance(r, c));
    return {{"mean", {g->mean[0], g->mean[1], g->mean[2]}}, {"covariance", covariance}, {"sample_count", g->sample_count}};
  }
  const auto& h = std::get<color::HistogramModel>(model);
  return {{"bins_per_channel", h.bins_per_channel},
          {"counts", base64_encode(encode_doubles(h.counts))},
          {"sample_count", h.sample_count}};
}

LearnedHow learned_from_column(const std::string& column) {
  for (LearnedHow how : {LearnedHow::Autonomous, LearnedHow::Labelled, LearnedHow::Imported, LearnedHow::MinorRevision})
    if (column == name_of(how)) return how;
  throw std::invalid_argument("unknown learned value '" + column + "'");  // the CHECK constraint forbids it
}

}  // namespace

Bytes histogram_blob(const illumination::RgPdf& pdf) { return encode_doubles(pdf.dense()); }

illumination::RgPdf histogram_from_blob(std::span<const std::uint8_t> blob) {
  const std::vector<double> weights = decode_doubles(blob, illumination::kRgBinCount);
  double total = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0)
      throw std::invalid_argument("bin " + std::to_string(i) + " holds " + std::to_string(weights[i]) +
                                  ", not a finite non-negative weight");
    total += weights[i];
  }
  if (!(total > 0) || !std::isfinite(total)) throw std::invalid_argument("the weights sum to zero or overflow");
  return illumination::RgPdf::from_weights(weights);
}

std::vector<ColorRow> color_rows(const color::ColorMap& map) {
  std::vector<ColorRow> rows;
  for (const color::LabelledModel& m : map.models()) {
    const bool gaussian = std::holds_alternative<color::GaussianModel>(m.model);
    rows.push_back({map.label_names().at(m.label), m.label, gaussian ? "gaussian" : "histogram", model_parameters(m.model)});
  }
  std::sort(rows.begin(), rows.end(), [](const ColorRow& a, const ColorRow& b) { return a.label_index < b.label_index; });
  return rows;
}

IlluminationRow row_of(const NewIllumination& illumination) {
  IlluminationRow row;
  row.name = illumination.name;
  row.created = illumination.created;
  row.learned = illumination.learned.how;
  row.revision_of = illumination.learned.revision_of;
  row.histogram_capacity = illumination.statistics.capacity();
  row.distances = illumination.statistics.pairwise_distances();
  for (const illumination::RgPdf& pdf : illumination.statistics.histograms()) row.histograms.push_back(histogram_blob(pdf));
  row.colors = color_rows(illumination.color_map);
  row.color_map_format_version = static_cast<int>(color::kColorMapFormatVersion);
  row.color_map = color::serialize_color_map(illumination.color_map);
  return row;
}

IlluminationId insert_row(SQLite::Database& db, const IlluminationRow& row) {
  SQLite::Statement insert(db,
                           "INSERT INTO illumination (name, created_robot_time_s, created_wall_time_ms, learned, "
                           "revision_of, imported_origin, imported_wall_time_ms, histogram_capacity, distance_mean, "
                           "distance_sd) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  insert.bind(1, row.name);
  insert.bind(2, row.created.robot_time_s);
  insert.bind(3, row.created.wall_time_ms);
  insert.bind(4, name_of(row.learned));
  if (row.revision_of) insert.bind(5, *row.revision_of);
  if (row.imported_origin) insert.bind(6, *row.imported_origin);
  if (row.imported_wall_time_ms) insert.bind(7, *row.imported_wall_time_ms);
  insert.bind(8, static_cast<std::int64_t>(row.histogram_capacity));
  insert.bind(9, row.distances.mean);
  insert.bind(10, row.distances.sd);
  insert.exec();
  const IlluminationId id = db.getLastInsertRowid();

  SQLite::Statement histogram(db, "INSERT INTO rg_histogram (illumination_id, position, weights) VALUES (?, ?, ?)");
  for (std::size_t i = 0; i < row.histograms.size(); ++i) {
    histogram.bind(1, id);
    histogram.bind(2, static_cast<std::int64_t>(i));
    bind_blob(histogram, 3, row.histograms[i]);
    histogram.exec();
    histogram.reset();
  }
  SQLite::Statement color(db,
                          "INSERT INTO color_model (illumination_id, label, label_index, kind, parameters) "
                          "VALUES (?, ?, ?, ?, ?)");
  for (const ColorRow& c : row.colors) {
    color.bind(1, id);
    color.bind(2, c.label);
    color.bind(3, c.label_index);
    color.bind(4, c.kind);
    color.bind(5, c.parameters.dump());
    color.exec();
    color.reset();
  }
  SQLite::Statement map(db, "INSERT INTO color_map (illumination_id, format_version, data) VALUES (?, ?, ?)");
  map.bind(1, id);
  map.bind(2, row.color_map_format_version);
  bind_blob(map, 3, row.color_map);
  map.exec();
  return id;
}

std::optional<IlluminationRow> read_row(SQLite::Database& db, IlluminationId id) {
  SQLite::Statement query(db,
                          "SELECT i.name, i.created_robot_time_s, i.created_wall_time_ms, i.learned, i.revision_of, "
                          "base.name, i.imported_origin, i.imported_wall_time_ms, i.histogram_capacity, "
                          "i.distance_mean, i.distance_sd, m.format_version, m.data "
                          "FROM illumination i LEFT JOIN illumination base ON base.id = i.revision_of "
                          "JOIN color_map m ON m.illumination_id = i.id WHERE i.id = ?");
  query.bind(1, id);
  if (!query.executeStep()) return std::nullopt;
  IlluminationRow row;
  row.name = query.getColumn(0).getString();
  row.created = {query.getColumn(1).getDouble(), query.getColumn(2).getInt64()};
  row.learned = learned_from_column(query.getColumn(3).getString());
  if (!query.getColumn(4).isNull()) row.revision_of = query.getColumn(4).getInt64();
  if (!query.getColumn(5).isNull()) row.revision_of_name = query.getColumn(5).getString();
  if (!query.getColumn(6).isNull()) row.imported_origin = query.getColumn(6).getString();
  if (!query.getColumn(7).isNull()) row.imported_wall_time_ms = query.getColumn(7).getInt64();
  row.histogram_capacity = static_cast<std::size_t>(query.getColumn(8).getInt64());
  row.distances = {query.getColumn(9).getDouble(), query.getColumn(10).getDouble()};
  row.color_map_format_version = query.getColumn(11).getInt();
  row.color_map = blob_column(query.getColumn(12));

  SQLite::Statement histograms(db, "SELECT weights FROM rg_histogram WHERE illumination_id = ? ORDER BY position");
  histograms.bind(1, id);
  while (histograms.executeStep()) row.histograms.push_back(blob_column(histograms.getColumn(0)));
  SQLite::Statement colors(db,
                           "SELECT label, label_index, kind, parameters FROM color_model "
                           "WHERE illumination_id = ? ORDER BY label_index");
  colors.bind(1, id);
  while (colors.executeStep())
    row.colors.push_back({colors.getColumn(0).getString(), colors.getColumn(1).getInt(), colors.getColumn(2).getString(),
                          nlohmann::json::parse(colors.getColumn(3).getString())});
  return row;
}

std::vector<IlluminationId> illumination_ids(SQLite::Database& db) {
  std::vector<IlluminationId> ids;
  SQLite::Statement query(db, "SELECT id FROM illumination ORDER BY id");
  while (query.executeStep()) ids.push_back(query.getColumn(0).getInt64());
  return ids;
}

}  // namespace autocolor::db::internal
