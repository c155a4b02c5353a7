#pragma once
// The export document's entries, one per illumination row: written by export, read back by import.

#include <nlohmann/json.hpp>

#include "db/internal/illumination_rows.hpp"

namespace autocolor::db::internal {

// What export writes for a row; ids never appear, so a round trip through another store gives the same bytes.
nlohmann::json document_entry(const IlluminationRow& row);

// The "learned" object: the provenance an imported row brought along, else the row's own.
nlohmann::json learned_object(const IlluminationRow& row);

// The "colors" entry of one model row.
nlohmann::json color_entry(const ColorRow& color);

}  // namespace autocolor::db::internal
