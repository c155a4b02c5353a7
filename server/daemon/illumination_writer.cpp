#include "server/daemon/illumination_writer.hpp"

#include <exception>

namespace autocolor::daemon {

IlluminationWriter::IlluminationWriter(IlluminationCatalog& catalog) : catalog_(catalog) {
  for (const auto& entry : catalog_.entries()) {
    if (entry->revision_of) revisions_[*entry->revision_of].push_back(entry->id);
  }
  thread_ = std::thread([this] { run(); });
}

IlluminationWriter::~IlluminationWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

std::uint64_t IlluminationWriter::add(IlluminationEntry entry, Done done) {
  return enqueue({0, std::nullopt, std::move(entry), std::move(done)});
}

std::uint64_t IlluminationWriter::add_revision(IlluminationId root, IlluminationEntry entry) {
  entry.revision_of = root;
  return enqueue({0, root, std::move(entry), {}});
}

std::uint64_t IlluminationWriter::enqueue(Task task) {
  std::uint64_t token = 0;
  {
    std::lock_guard lock(mutex_);
    token = task.token = next_token_++;
    queue_.push_back(std::move(task));
    ++in_flight_;
  }
  wake_.notify_one();
  return token;
}

std::vector<WriteResult> IlluminationWriter::take_results() {
  std::lock_guard lock(mutex_);
  return std::exchange(results_, {});
}

std::size_t IlluminationWriter::in_flight() const {
  std::lock_guard lock(mutex_);
  return in_flight_;
}

WriteResult IlluminationWriter::write(Task& task) {
  WriteResult result{task.token, std::nullopt, task.entry.name, {}};
  try {
    // A name taken meanwhile (by hand, by an import) gets a number.
    const std::string base = task.entry.name;
    for (int n = 2; catalog_.find_by_name(task.entry.name); ++n) task.entry.name = base + " #" + std::to_string(n);
    const auto stored = catalog_.add(std::move(task.entry));
    result.id = stored->id;
    result.name = stored->name;
    if (task.revises) {  // the new one is stored: the older ones go (more than one after a kill between the two)
      std::vector<IlluminationId>& revisions = revisions_[*task.revises];
      for (IlluminationId previous : revisions) catalog_.remove(previous);
      revisions = {stored->id};
    }
  } catch (const std::exception& error) {
    result.error = error.what();
  }
  return result;
}

void IlluminationWriter::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and everything is written
    Task task = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    const WriteResult result = write(task);
    if (task.done) task.done(result);
    lock.lock();
    results_.push_back(result);
    --in_flight_;
  }
}

}  // namespace autocolor::daemon
