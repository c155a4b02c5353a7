#pragma once
// The daemon's link to the SQLite store (db/): illuminations written through the catalog, the lens calibration
// by the loop at its start, events written by a thread of their own so that the loop never waits for the disk.

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "db/store.hpp"
#include "server/daemon/event_log.hpp"
#include "server/daemon/illumination_catalog.hpp"
#include "server/daemon/lens_persistence.hpp"

namespace autocolor::daemon {

class StorePersistence final : public IlluminationPersistence, public LensCalibrationPersistence {
 public:
  explicit StorePersistence(db::Store& store) : store_(store) {}

  std::vector<IlluminationEntry> load_all() override;
  IlluminationId insert(const IlluminationEntry& entry) override;
  bool remove(IlluminationId id) override;
  std::string export_document(std::optional<IlluminationId> id) override;
  std::vector<IlluminationEntry> import_document(const std::string& document) override;
  std::optional<color::LensCalibration> load_lens(const std::string& source_kind) override;
  void save_lens(const std::string& source_kind, const color::LensCalibration& calibration) override;

 private:
  IlluminationEntry load(IlluminationId id) const;
  db::Store& store_;
};

// Appends events to the store from its own thread; a bounded queue, so a stalled disk drops events
// (counted) instead of growing memory or blocking the caller.
class StoreEventWriter {
 public:
  explicit StoreEventWriter(db::Store& store, std::size_t capacity = 10000);
  ~StoreEventWriter();  // writes what is queued, then stops

  void enqueue(const Event& event);
  std::uint64_t dropped() const;

 private:
  void run();

  db::Store& store_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Event> queue_;
  bool stopping_ = false;
  std::uint64_t dropped_ = 0;
  std::thread thread_;
};

}  // namespace autocolor::daemon
