// The daemon's illumination writer (server/daemon/illumination_writer.hpp) over the real store: learned
// illuminations are stored off the caller's thread, each illumination keeps only its newest minor revision,
// and what was stored is there when the store is opened again (a daemon restart).
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "../db/store_fixtures.hpp"
#include "server/daemon/illumination_writer.hpp"
#include "server/daemon/store_persistence.hpp"

namespace autocolor::daemon {
namespace {

IlluminationEntry entry(const std::string& name, std::uint64_t seed, const std::string& learned_how = "autonomous") {
  db::NewIllumination made = db::testing::random_illumination(name, seed);
  IlluminationEntry e;
  e.name = name;
  e.learned_how = learned_how;
  e.statistics = std::make_shared<const illumination::IlluminationModel>(std::move(made.statistics));
  e.color_map = std::make_shared<const color::ColorMap>(std::move(made.color_map));
  return e;
}

// Waits for the writer to be idle, then takes what it did.
std::vector<WriteResult> settle(IlluminationWriter& writer) {
  while (writer.in_flight() > 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return writer.take_results();
}

std::vector<std::string> learned_hows(const IlluminationCatalog& catalog) {
  std::vector<std::string> out;
  for (const auto& e : catalog.entries()) out.push_back(e->learned_how);
  return out;
}

TEST(DaemonIlluminationWriter, StoresLearnedIlluminationsAndOnlyTheNewestRevisionAcrossARestart) {
  db::testing::TempFolder folder;
  const auto file = folder.file("store.sqlite");
  IlluminationId root = 0, newest = 0;
  {
    db::Store store(file);
    StorePersistence persistence(store);
    IlluminationCatalog catalog(&persistence);
    IlluminationWriter writer(catalog);
    WriteResult told;
    const std::uint64_t token = writer.add(entry("learned", 1), [&](const WriteResult& result) { told = result; });
    const auto results = settle(writer);
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].token, token);
    ASSERT_TRUE(results[0].id);
    EXPECT_EQ(told.id, results[0].id);  // the callback heard the same
    root = *results[0].id;

    for (std::uint64_t k = 0; k < 3; ++k) writer.add_revision(root, entry("learned · minor revision", 10 + k, "minor_revision"));
    const auto revisions = settle(writer);
    ASSERT_EQ(revisions.size(), 3u);
    for (const auto& r : revisions) ASSERT_TRUE(r.id) << r.error;
    newest = *revisions.back().id;
    EXPECT_EQ(learned_hows(catalog), (std::vector<std::string>{"autonomous", "minor_revision"}));
    EXPECT_EQ(catalog.entries().back()->id, newest);
    EXPECT_EQ(catalog.entries().back()->revision_of, root);
  }
  // Reopened: the illumination and its newest revision, linked.
  db::Store store(file);
  StorePersistence persistence(store);
  IlluminationCatalog catalog(&persistence);
  ASSERT_EQ(catalog.entries().size(), 2u);
  EXPECT_EQ(catalog.entries()[0]->id, root);
  EXPECT_EQ(catalog.entries()[1]->id, newest);
  EXPECT_EQ(catalog.entries()[1]->revision_of, root);
  EXPECT_EQ(catalog.entries()[1]->learned_how, "minor_revision");
}

TEST(DaemonIlluminationWriter, ATakenNameGetsANumberAndExtraRevisionsGoWithTheNextOne) {
  IlluminationCatalog catalog;  // in memory
  const auto root = catalog.add(entry("light", 1))->id;
  // Two revisions of it, as a kill between storing a revision and deleting the one before would leave.
  for (std::uint64_t k = 0; k < 2; ++k) {
    IlluminationEntry revision = entry("light rev " + std::to_string(k), 5 + k, "minor_revision");
    revision.revision_of = root;
    catalog.add(std::move(revision));
  }
  IlluminationWriter writer(catalog);
  writer.add(entry("light", 2));
  writer.add_revision(root, entry("light rev 0", 9, "minor_revision"));
  const auto results = settle(writer);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].name, "light #2");
  EXPECT_EQ(results[1].name, "light rev 0 #2");  // its name was still taken when it was stored
  EXPECT_EQ(learned_hows(catalog), (std::vector<std::string>{"autonomous", "autonomous", "minor_revision"}));
}

}  // namespace
}  // namespace autocolor::daemon
