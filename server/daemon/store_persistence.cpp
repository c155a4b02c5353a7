#include "server/daemon/store_persistence.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "db/exchange.hpp"
#include "server/daemon/baseline.hpp"

namespace autocolor::daemon {
namespace {

std::int64_t unix_now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

db::LearnedHow learned_how_from(const std::string& name) {
  for (auto how : {db::LearnedHow::Autonomous, db::LearnedHow::Labelled, db::LearnedHow::Imported,
                   db::LearnedHow::MinorRevision}) {
    if (name == db::name_of(how)) return how;
  }
  std::fprintf(stderr, "daemon: unknown learned_how '%s'\n", name.c_str());
  std::abort();  // the daemon only names the store's own kinds
}

std::string origin_of(const db::IlluminationSummary& summary) {
  switch (summary.learned.how) {
    case db::LearnedHow::Labelled: return std::string(kBaselineOrigin) + " (stored)";
    case db::LearnedHow::Autonomous: return "map learned autonomously (stored)";
    case db::LearnedHow::Imported: return "imported map";
    case db::LearnedHow::MinorRevision: return "map revised after a minor change (stored)";
  }
  return "stored map";
}

}  // namespace

IlluminationEntry StorePersistence::load(IlluminationId id) const {
  auto stored = store_.illumination(id);
  if (!stored) throw std::out_of_range("no illumination with id " + std::to_string(id));
  IlluminationEntry entry;
  entry.id = id;
  entry.name = stored->summary.name;
  entry.created_unix_s = static_cast<double>(stored->summary.created.wall_time_ms) / 1000.0;
  entry.created_robot_s = stored->summary.created.robot_time_s;
  entry.learned_how = db::name_of(stored->summary.learned.how);
  entry.revision_of = stored->summary.learned.revision_of;
  entry.origin = origin_of(stored->summary);
  entry.statistics = std::make_shared<const illumination::IlluminationModel>(std::move(stored->statistics));
  entry.color_map = std::make_shared<const color::ColorMap>(std::move(stored->color_map));
  return entry;
}

std::vector<IlluminationEntry> StorePersistence::load_all() {
  std::vector<IlluminationEntry> entries;
  for (const auto& summary : store_.list_illuminations()) entries.push_back(load(summary.id));
  return entries;
}

IlluminationId StorePersistence::insert(const IlluminationEntry& entry) {
  return store_.insert_illumination(db::NewIllumination{
      entry.name,
      {entry.created_robot_s, static_cast<std::int64_t>(std::llround(entry.created_unix_s * 1000))},
      {learned_how_from(entry.learned_how), entry.revision_of},
      *entry.statistics,
      *entry.color_map});
}

bool StorePersistence::remove(IlluminationId id) { return store_.delete_illumination(id); }

std::string StorePersistence::export_document(std::optional<IlluminationId> id) {
  if (id && !store_.illumination(*id)) throw std::out_of_range("no illumination with id " + std::to_string(*id));
  return db::export_illuminations(store_, id);
}

std::vector<IlluminationEntry> StorePersistence::import_document(const std::string& document) {
  std::vector<IlluminationId> ids;
  try {
    ids = db::import_illuminations(store_, document, unix_now_ms());
  } catch (const db::ImportError& error) {
    throw std::invalid_argument(error.what());
  }
  std::vector<IlluminationEntry> entries;
  for (IlluminationId id : ids) entries.push_back(load(id));
  return entries;
}

StoreEventWriter::StoreEventWriter(db::Store& store, std::size_t capacity)
    : store_(store), capacity_(capacity), thread_([this] { run(); }) {}

StoreEventWriter::~StoreEventWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void StoreEventWriter::enqueue(const Event& event) {
  {
    std::lock_guard lock(mutex_);
    if (queue_.size() >= capacity_) {
      ++dropped_;
      return;
    }
    queue_.push_back(event);
  }
  wake_.notify_one();
}

std::uint64_t StoreEventWriter::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

void StoreEventWriter::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty() && stopping_) return;
    Event event = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    try {
      store_.append_event(db::NewEvent{{event.robot_time_s, static_cast<std::int64_t>(std::llround(event.unix_time_s * 1000))},
                                       event.source,
                                       event.message,
                                       {{"level", name_of(event.level)}, {"sequence", event.sequence}}});
    } catch (const db::StoreError& error) {
      std::fprintf(stderr, "daemon: could not store an event: %s\n", error.what());
    }
    lock.lock();
  }
}

std::optional<color::LensCalibration> StorePersistence::load_lens(const std::string& source_kind) {
  const std::optional<db::StoredLensCalibration> stored = store_.lens_calibration(source_kind);
  if (!stored) return std::nullopt;
  return stored->calibration;
}

void StorePersistence::save_lens(const std::string& source_kind, const color::LensCalibration& calibration) {
  store_.put_lens_calibration({source_kind, calibration, unix_now_ms()});
}

}  // namespace autocolor::daemon
