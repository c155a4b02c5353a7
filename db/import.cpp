// Import: the whole document is parsed and checked into rows first; only then one transaction writes them.
#include <map>

#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include "core/color/color_map_serialization.hpp"
#include "db/exchange.hpp"
#include "db/internal/connection.hpp"
#include "db/internal/document.hpp"
#include "db/internal/json_field.hpp"

namespace autocolor::db {
namespace {

using internal::Bytes;
using internal::JsonField;

// Bounds that keep a hostile document from exhausting memory; far above anything the robot produces.
constexpr std::size_t kMaxDocumentBytes = std::size_t{1} << 30;
constexpr std::size_t kMaxIlluminations = 10000;
constexpr std::int64_t kMaxHistogramCapacity = 1000;
constexpr std::size_t kMaxNameBytes = 200;
constexpr std::size_t kMaxHistogramText = std::size_t{1} << 20;  // a dense 4096-bin histogram is 32 KiB raw
constexpr std::size_t kMaxColorMapText = std::size_t{64} << 20;
constexpr std::size_t kMaxCountsText = std::size_t{64} << 20;

Timestamp read_created(const JsonField& field) {
  field.expect_object({"robot_time_s", "wall_time_ms"});
  return {field["robot_time_s"].finite_number(),
          field["wall_time_ms"].integer(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max())};
}

void check_learned(const JsonField& field) {
  field.expect_object({"how"}, {"revision_of"});
  const std::string& how = field["how"].string(32);
  if (how != "autonomous" && how != "labelled" && how != "minor_revision")
    field["how"].fail("expected \"autonomous\", \"labelled\" or \"minor_revision\", got \"" + how + "\"");
  if (field.has("revision_of")) {
    if (how != "minor_revision") field["revision_of"].fail("only a minor_revision names the illumination it revised");
    if (field["revision_of"].string(kMaxNameBytes).empty()) field["revision_of"].fail("an empty name");
  }
}

// Type and range checks of one "colors" entry; equality with the map's model is checked by the caller.
void check_color_entry(const JsonField& field) {
  field.expect_object({"label", "kind", "parameters"});
  field["label"].string(1024);
  const std::string& kind = field["kind"].string(16);
  const JsonField parameters = field["parameters"];
  if (kind == "gaussian") {
    parameters.expect_object({"mean", "covariance", "sample_count"});
    for (const JsonField& x : parameters["mean"].array(3, 3)) x.finite_number();
    for (const JsonField& x : parameters["covariance"].array(9, 9)) x.finite_number();
  } else if (kind == "histogram") {
    parameters.expect_object({"bins_per_channel", "counts", "sample_count"});
    const auto bins = static_cast<std::size_t>(parameters["bins_per_channel"].integer(1, 256));
    const JsonField counts = parameters["counts"];
    std::vector<double> values;
    try {
      values = internal::decode_doubles(counts.base64(kMaxCountsText), bins * bins * bins);
    } catch (const std::invalid_argument& e) {
      counts.fail(e.what());
    }
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]) || values[i] < 0)
        counts.fail("bin " + std::to_string(i) + " is not a finite non-negative count");
  } else {
    field["kind"].fail("expected \"gaussian\" or \"histogram\", got \"" + kind + "\"");
  }
  parameters["sample_count"].non_negative_number();
}

internal::IlluminationRow read_illumination(const JsonField& field, std::int64_t imported_wall_time_ms) {
  field.expect_object({"name", "created", "learned", "statistics", "colors", "color_map"});
  internal::IlluminationRow row;
  row.name = field["name"].string(kMaxNameBytes);
  if (row.name.empty()) field["name"].fail("an empty name");
  row.created = read_created(field["created"]);
  check_learned(field["learned"]);
  row.learned = LearnedHow::Imported;
  row.imported_origin = field["learned"].value().dump();
  row.imported_wall_time_ms = imported_wall_time_ms;

  const JsonField statistics = field["statistics"];
  statistics.expect_object({"capacity", "distances", "histograms"});
  const auto capacity = statistics["capacity"].integer(illumination::IlluminationModel::kMinHistograms, kMaxHistogramCapacity);
  row.histogram_capacity = static_cast<std::size_t>(capacity);
  const JsonField distances = statistics["distances"];
  distances.expect_object({"mean", "sd"});
  row.distances = {distances["mean"].non_negative_number(), distances["sd"].non_negative_number()};
  std::vector<illumination::RgPdf> pdfs;
  for (const JsonField& histogram : statistics["histograms"].array(illumination::IlluminationModel::kMinHistograms,
                                                                  row.histogram_capacity)) {
    row.histograms.push_back(histogram.base64(kMaxHistogramText));
    try {
      pdfs.push_back(internal::histogram_from_blob(row.histograms.back()));
    } catch (const std::invalid_argument& e) {
      histogram.fail(e.what());
    }
  }
  try {
    illumination::IlluminationModel(std::move(pdfs), row.histogram_capacity);
  } catch (const std::invalid_argument& e) {
    statistics.fail(e.what());
  }

  const JsonField map_field = field["color_map"];
  map_field.expect_object({"format_version", "data"});
  row.color_map_format_version = static_cast<int>(map_field["format_version"].integer(0, 1 << 30));
  if (row.color_map_format_version != static_cast<int>(color::kColorMapFormatVersion))
    map_field["format_version"].fail("unsupported color map format version " +
                                     std::to_string(row.color_map_format_version) + " (this build reads " +
                                     std::to_string(color::kColorMapFormatVersion) + ")");
  row.color_map = map_field["data"].base64(kMaxColorMapText);
  std::optional<color::ColorMap> map;
  try {
    map = color::deserialize_color_map(row.color_map);
  } catch (const color::ColorMapFormatError& e) {
    map_field["data"].fail(e.what());
  }

  // The colors restate the map's models (for people and queries): they must agree exactly.
  row.colors = internal::color_rows(*map);
  const auto colors = field["colors"].array(0, color::kMaxLabelCount);
  for (const JsonField& color : colors) check_color_entry(color);
  if (colors.size() != row.colors.size())
    field["colors"].fail(std::to_string(colors.size()) + " entries, the color map holds " +
                         std::to_string(row.colors.size()) + " models");
  for (std::size_t i = 0; i < colors.size(); ++i)
    if (colors[i].value() != internal::color_entry(row.colors[i]))
      colors[i].fail("does not match the color map's model for \"" + row.colors[i].label + "\"");
  return row;
}

std::vector<internal::IlluminationRow> read_document(std::string_view text, std::int64_t imported_wall_time_ms) {
  if (text.size() > kMaxDocumentBytes)
    throw ImportError("$", "the document is " + std::to_string(text.size()) + " bytes, at most " +
                               std::to_string(kMaxDocumentBytes) + " allowed");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for an overflowing number
    throw ImportError("$", std::string("not valid JSON: ") + e.what());
  }
  const JsonField root(document, "$");
  root.expect_object({"format", "version", "illuminations"});
  if (root["format"].string(64) != kExportFormat)
    root["format"].fail("expected \"" + std::string(kExportFormat) + "\", got \"" + root["format"].string(64) + "\"");
  const auto version = root["version"].integer(0, std::numeric_limits<int>::max());
  if (version != kExportVersion)
    root["version"].fail("unsupported version " + std::to_string(version) + " (this build reads version " +
                         std::to_string(kExportVersion) + ")");
  std::vector<internal::IlluminationRow> rows;
  std::map<std::string, std::string> path_of_name;
  for (const JsonField& entry : root["illuminations"].array(0, kMaxIlluminations)) {
    rows.push_back(read_illumination(entry, imported_wall_time_ms));
    const auto [it, fresh] = path_of_name.emplace(rows.back().name, entry.path());
    if (!fresh) entry["name"].fail("duplicate name \"" + rows.back().name + "\" (also " + it->second + ")");
  }
  return rows;
}

}  // namespace

ImportError::ImportError(std::string path, const std::string& what)
    : std::runtime_error(path + ": " + what), path_(std::move(path)) {}

std::vector<IlluminationId> import_illuminations(Store& store, std::string_view document,
                                                 std::int64_t imported_wall_time_ms) {
  const std::vector<internal::IlluminationRow> rows = read_document(document, imported_wall_time_ms);
  return with_database(store, [&](SQLite::Database& db) {
    SQLite::Transaction transaction(db, SQLite::TransactionBehavior::IMMEDIATE);
    std::vector<IlluminationId> ids;
    SQLite::Statement taken(db, "SELECT 1 FROM illumination WHERE name = ?");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      taken.bind(1, rows[i].name);
      if (taken.executeStep())
        throw ImportError("$.illuminations[" + std::to_string(i) + "].name",
                          "an illumination named \"" + rows[i].name + "\" is already stored");
      taken.reset();
      ids.push_back(internal::insert_row(db, rows[i]));
    }
    transaction.commit();
    return ids;
  });
}

}  // namespace autocolor::db
