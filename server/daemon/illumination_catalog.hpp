#pragma once
// The illuminations the daemon knows: statistics and color map of each, in memory for the loop, written
// through to the store when one is attached. Thread-safe; entries are immutable and shared.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/color/color_map.hpp"
#include "core/illumination/illumination_model.hpp"

namespace autocolor::daemon {

using IlluminationId = std::int64_t;

struct IlluminationEntry {
  IlluminationId id = 0;  // given by the catalog (the store's id when persisted)
  std::string name;
  double created_unix_s = 0;
  double created_robot_s = 0;
  std::string learned_how;  // "labelled", "autonomous", "imported", "minor_revision" (db::name_of(LearnedHow))
  std::optional<IlluminationId> revision_of;  // minor_revision: the illumination it revises, while stored
  std::string origin;       // one line for people, e.g. "baseline map from simulator labels"
  std::shared_ptr<const illumination::IlluminationModel> statistics;
  std::shared_ptr<const color::ColorMap> color_map;
};

// Where entries live beyond the process (the SQLite store); the catalog calls it under its lock.
class IlluminationPersistence {
 public:
  virtual ~IlluminationPersistence() = default;
  virtual std::vector<IlluminationEntry> load_all() = 0;
  // Returns the id it stored the entry under; throws std::runtime_error when it refuses it.
  virtual IlluminationId insert(const IlluminationEntry& entry) = 0;
  virtual bool remove(IlluminationId id) = 0;
  // The versioned export document of one illumination (or all); throws std::out_of_range for an unknown id.
  virtual std::string export_document(std::optional<IlluminationId> id) = 0;
  // Validates the whole document, then stores every illumination in it in one transaction and returns them;
  // throws std::invalid_argument naming what is wrong (then nothing is stored).
  virtual std::vector<IlluminationEntry> import_document(const std::string& document) = 0;
};

class DuplicateIlluminationName : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Export and import need the store; without one the API answers 503.
class NoStoreAttached : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class IlluminationCatalog {
 public:
  // With persistence, starts from what it holds; without, from nothing (entries get ids 1, 2, ...).
  explicit IlluminationCatalog(IlluminationPersistence* persistence = nullptr);

  std::vector<std::shared_ptr<const IlluminationEntry>> entries() const;  // by id
  std::shared_ptr<const IlluminationEntry> find(IlluminationId id) const;
  std::shared_ptr<const IlluminationEntry> find_by_name(const std::string& name) const;
  // Stores it and returns it with its id; throws DuplicateIlluminationName for a name already there.
  std::shared_ptr<const IlluminationEntry> add(IlluminationEntry entry);
  bool remove(IlluminationId id);
  // See IlluminationPersistence; both throw NoStoreAttached without a store.
  std::string export_document(std::optional<IlluminationId> id) const;
  std::vector<std::shared_ptr<const IlluminationEntry>> import_document(const std::string& document);
  // Changes on every add or remove, so readers can tell when to look again.
  std::uint64_t version() const;

 private:
  mutable std::mutex mutex_;
  IlluminationPersistence* persistence_;
  std::vector<std::shared_ptr<const IlluminationEntry>> entries_;
  IlluminationId next_id_ = 1;
  std::uint64_t version_ = 0;
};

}  // namespace autocolor::daemon
