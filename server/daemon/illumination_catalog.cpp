#include "server/daemon/illumination_catalog.hpp"

#include <algorithm>

namespace autocolor::daemon {

IlluminationCatalog::IlluminationCatalog(IlluminationPersistence* persistence) : persistence_(persistence) {
  if (!persistence_) return;
  for (auto& entry : persistence_->load_all()) {
    next_id_ = std::max(next_id_, entry.id + 1);
    entries_.push_back(std::make_shared<const IlluminationEntry>(std::move(entry)));
  }
  std::sort(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) { return a->id < b->id; });
}

std::vector<std::shared_ptr<const IlluminationEntry>> IlluminationCatalog::entries() const {
  std::lock_guard lock(mutex_);
  return entries_;
}

std::shared_ptr<const IlluminationEntry> IlluminationCatalog::find(IlluminationId id) const {
  std::lock_guard lock(mutex_);
  for (const auto& entry : entries_) {
    if (entry->id == id) return entry;
  }
  return nullptr;
}

std::shared_ptr<const IlluminationEntry> IlluminationCatalog::find_by_name(const std::string& name) const {
  std::lock_guard lock(mutex_);
  for (const auto& entry : entries_) {
    if (entry->name == name) return entry;
  }
  return nullptr;
}

std::shared_ptr<const IlluminationEntry> IlluminationCatalog::add(IlluminationEntry entry) {
  std::lock_guard lock(mutex_);
  for (const auto& existing : entries_) {
    if (existing->name == entry.name) throw DuplicateIlluminationName("an illumination named '" + entry.name + "' exists");
  }
  entry.id = persistence_ ? persistence_->insert(entry) : next_id_;
  next_id_ = std::max(next_id_, entry.id + 1);
  auto stored = std::make_shared<const IlluminationEntry>(std::move(entry));
  entries_.push_back(stored);
  ++version_;
  return stored;
}

bool IlluminationCatalog::remove(IlluminationId id) {
  std::lock_guard lock(mutex_);
  auto found = std::find_if(entries_.begin(), entries_.end(), [id](const auto& entry) { return entry->id == id; });
  if (found == entries_.end()) return false;
  if (persistence_ && !persistence_->remove(id)) return false;
  entries_.erase(found);
  ++version_;
  return true;
}

std::string IlluminationCatalog::export_document(std::optional<IlluminationId> id) const {
  std::lock_guard lock(mutex_);
  if (!persistence_) throw NoStoreAttached("export needs the store (start the daemon with a database)");
  return persistence_->export_document(id);
}

std::vector<std::shared_ptr<const IlluminationEntry>> IlluminationCatalog::import_document(const std::string& document) {
  std::lock_guard lock(mutex_);
  if (!persistence_) throw NoStoreAttached("import needs the store (start the daemon with a database)");
  std::vector<std::shared_ptr<const IlluminationEntry>> imported;
  for (auto& entry : persistence_->import_document(document)) {
    next_id_ = std::max(next_id_, entry.id + 1);
    imported.push_back(std::make_shared<const IlluminationEntry>(std::move(entry)));
    entries_.push_back(imported.back());
  }
  ++version_;
  return imported;
}

std::uint64_t IlluminationCatalog::version() const {
  std::lock_guard lock(mutex_);
  return version_;
}

}  // namespace autocolor::daemon
