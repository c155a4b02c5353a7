#pragma once
// An illumination as the store's tables hold it, shared by the store (from core types) and import (from a
// document): both build a row, validate it, and insert it with the same code.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <SQLiteCpp/Database.h>
#include <nlohmann/json.hpp>

#include "db/internal/codec.hpp"
#include "db/records.hpp"

namespace autocolor::db::internal {

struct ColorRow {
  std::string label;
  int label_index = 0;
  std::string kind;           // "gaussian" | "histogram"
  nlohmann::json parameters;  // see color_rows()
};

struct IlluminationRow {
  std::string name;
  Timestamp created;
  LearnedHow learned = LearnedHow::Autonomous;
  std::optional<IlluminationId> revision_of;
  std::optional<std::string> revision_of_name;  // read only: the revised illumination's name, while stored
  std::optional<std::string> imported_origin;   // Imported: the document's "learned" object, as JSON text
  std::optional<std::int64_t> imported_wall_time_ms;
  std::size_t histogram_capacity = 0;
  illumination::DistanceGaussian distances;
  std::vector<Bytes> histograms;  // each histogram_blob()
  std::vector<ColorRow> colors;   // in label order
  int color_map_format_version = 0;
  Bytes color_map;  // color::serialize_color_map
};

// A histogram as stored and exported: its kRgBinCount masses, encode_doubles'd.
Bytes histogram_blob(const illumination::RgPdf& pdf);
// Throws std::invalid_argument unless the blob holds kRgBinCount finite non-negative weights, not all zero.
illumination::RgPdf histogram_from_blob(std::span<const std::uint8_t> blob);

// The map's models as rows. Parameters: a Gaussian {"mean": [3], "covariance": [9, row-major],
// "sample_count"}; a histogram {"bins_per_channel", "counts": base64(encode_doubles(counts)), "sample_count"}.
std::vector<ColorRow> color_rows(const color::ColorMap& map);

IlluminationRow row_of(const NewIllumination& illumination);

// Inside the caller's transaction; SQLite::Exception on a constraint (e.g. the name is taken).
IlluminationId insert_row(SQLite::Database& db, const IlluminationRow& row);
std::optional<IlluminationRow> read_row(SQLite::Database& db, IlluminationId id);
std::vector<IlluminationId> illumination_ids(SQLite::Database& db);  // by id

}  // namespace autocolor::db::internal
