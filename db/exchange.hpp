#pragma once
// Export and import of illuminations between robots (docs/export-format.md): a versioned JSON document
// {"format": "autocolor-illuminations", "version": 1, "illuminations": [...]} with binary parts in base64.
// Ids are local to a store and not part of the document; names identify illuminations.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "db/store.hpp"

namespace autocolor::db {

inline constexpr std::string_view kExportFormat = "autocolor-illuminations";
inline constexpr int kExportVersion = 1;

// A document that cannot be imported; path() is where in it (e.g. "illuminations[2].statistics.histograms[0]").
class ImportError : public std::runtime_error {
 public:
  ImportError(std::string path, const std::string& what);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The document of one illumination, or of all (by id) when `only` is empty; StoreError for an unknown id.
// The same stored data always gives the same bytes.
std::string export_illuminations(const Store& store, std::optional<IlluminationId> only = std::nullopt);

// Validates the whole document before writing anything, then inserts every illumination in one transaction
// as LearnedHow::Imported (keeping the document's provenance for re-export). Throws ImportError (nothing
// stored) for a bad document or a name already stored. Returns the new ids in document order.
std::vector<IlluminationId> import_illuminations(Store& store, std::string_view document,
                                                 std::int64_t imported_wall_time_ms);

}  // namespace autocolor::db
