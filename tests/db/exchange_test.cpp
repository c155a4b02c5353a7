#include "db/exchange.hpp"

#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "db/internal/codec.hpp"
#include "tests/db/store_fixtures.hpp"

namespace autocolor::db {
namespace {

using nlohmann::json;
using testing::random_illumination;
using ::testing::HasSubstr;

class ExchangeTest : public ::testing::Test {
 protected:
  testing::TempFolder folder;
  Store source{folder.file("source.db")};

  void fill_source() {
    const IlluminationId base = source.insert_illumination(random_illumination("lab, morning", 1));
    NewIllumination revised = random_illumination("lab, morning (revised)", 2, 6);
    revised.learned = {LearnedHow::MinorRevision, base};
    source.insert_illumination(revised);
    NewIllumination labelled = random_illumination("hand labelled", 3);
    labelled.learned = {LearnedHow::Labelled, std::nullopt};
    source.insert_illumination(labelled);
  }
};

TEST_F(ExchangeTest, ExportImportExportIsByteEqual) {
  fill_source();
  const std::string first = export_illuminations(source);
  Store target(folder.file("target.db"));
  const auto ids = import_illuminations(target, first, 1234);
  ASSERT_EQ(ids.size(), 3u);
  EXPECT_EQ(export_illuminations(target), first);

  const auto listed = target.list_illuminations();
  EXPECT_EQ(listed[1].name, "lab, morning (revised)");
  EXPECT_EQ(listed[1].learned.how, LearnedHow::Imported);
  EXPECT_EQ(listed[1].imported_wall_time_ms, 1234);
  EXPECT_EQ(listed[1].histogram_count, 6u);
  EXPECT_TRUE(target.illumination(ids[1]).has_value());

  Store third(folder.file("third.db"));  // an import of an import still exports the same document
  import_illuminations(third, export_illuminations(target), 99);
  EXPECT_EQ(export_illuminations(third), first);

  const json document = json::parse(first);
  EXPECT_EQ(document["format"], "autocolor-illuminations");
  EXPECT_EQ(document["version"], 1);
  EXPECT_EQ(document["illuminations"][1]["learned"], (json{{"how", "minor_revision"}, {"revision_of", "lab, morning"}}));
  EXPECT_EQ(document["illuminations"][2]["learned"], (json{{"how", "labelled"}}));
}

TEST_F(ExchangeTest, ExportsOneIlluminationById) {
  fill_source();
  const auto id = *source.find_illumination("hand labelled");
  const std::string one = export_illuminations(source, id);
  EXPECT_EQ(json::parse(one)["illuminations"].size(), 1u);
  Store target(folder.file("target.db"));
  const auto ids = import_illuminations(target, one, 0);
  EXPECT_EQ(export_illuminations(target, ids.at(0)), one);
  EXPECT_THROW(export_illuminations(source, id + 100), StoreError);
}

TEST_F(ExchangeTest, ImportOfANameAlreadyStoredStoresNothing) {
  fill_source();
  Store target(folder.file("target.db"));
  target.insert_illumination(random_illumination("hand labelled", 9));
  try {
    import_illuminations(target, export_illuminations(source), 0);
    FAIL() << "imported a duplicate";
  } catch (const ImportError& e) {
    EXPECT_EQ(e.path(), "$.illuminations[2].name");
    EXPECT_THAT(e.what(), HasSubstr("already stored"));
  }
  EXPECT_EQ(target.list_illuminations().size(), 1u);
}

// A valid document, then one defect at a time: each is refused at its path with its reason, nothing stored.
struct BadDocument {
  std::string what;
  std::function<void(json&)> damage;
  std::string path;
  std::string message;
};

json& first(json& doc) { return doc["illuminations"][0]; }

std::string reencode(const std::string& base64, const std::function<void(internal::Bytes&)>& change) {
  internal::Bytes bytes = internal::base64_decode(base64);
  change(bytes);
  return internal::base64_encode(bytes);
}

std::string histogram_of(std::vector<double> weights) { return internal::base64_encode(internal::encode_doubles(weights)); }

TEST_F(ExchangeTest, RejectsBadDocumentsAtTheirPath) {
  source.insert_illumination(random_illumination("only", 4));
  const json good = json::parse(export_illuminations(source));
  const std::string i0 = "$.illuminations[0]";
  std::vector<double> negative(4096, 1.0), not_finite(4096, 1.0);
  negative[7] = -1;
  not_finite[9] = std::numeric_limits<double>::infinity();
  const std::vector<BadDocument> cases = {
      {"not an object", [](json& d) { d = json::array(); }, "$", "expected an object, got a array"},
      {"wrong format", [](json& d) { d["format"] = "something-else"; }, "$.format", "expected \"autocolor-illuminations\""},
      {"newer version", [](json& d) { d["version"] = 2; }, "$.version", "unsupported version 2"},
      {"version as text", [](json& d) { d["version"] = "1"; }, "$.version", "expected an integer, got a string"},
      {"no list", [](json& d) { d["illuminations"] = json::object(); }, "$.illuminations", "expected an array"},
      {"unknown top field", [](json& d) { d["extra"] = 1; }, "$", "unknown field \"extra\""},
      {"name a number", [](json& d) { first(d)["name"] = 5; }, i0 + ".name", "expected a string, got an integer"},
      {"empty name", [](json& d) { first(d)["name"] = ""; }, i0 + ".name", "an empty name"},
      {"huge name", [](json& d) { first(d)["name"] = std::string(100000, 'x'); }, i0 + ".name", "at most 200"},
      {"missing name", [](json& d) { first(d).erase("name"); }, i0, "missing field \"name\""},
      {"unknown field", [](json& d) { first(d)["colour"] = 1; }, i0, "unknown field \"colour\""},
      {"duplicate names", [](json& d) { d["illuminations"].push_back(first(d)); }, "$.illuminations[1].name",
       "duplicate name \"only\" (also $.illuminations[0])"},
      {"wall time fractional", [](json& d) { first(d)["created"]["wall_time_ms"] = 1.5; },
       i0 + ".created.wall_time_ms", "expected an integer, got a number"},
      {"robot time text", [](json& d) { first(d)["created"]["robot_time_s"] = "noon"; },
       i0 + ".created.robot_time_s", "expected a number, got a string"},
      {"learned imported", [](json& d) { first(d)["learned"]["how"] = "imported"; }, i0 + ".learned.how",
       "expected \"autonomous\", \"labelled\" or \"minor_revision\""},
      {"revision of without revision", [](json& d) { first(d)["learned"]["revision_of"] = "x"; },
       i0 + ".learned.revision_of", "only a minor_revision"},
      {"negative sd", [](json& d) { first(d)["statistics"]["distances"]["sd"] = -0.5; },
       i0 + ".statistics.distances.sd", "expected a number >= 0"},
      {"huge capacity", [](json& d) { first(d)["statistics"]["capacity"] = 1000000000; }, i0 + ".statistics.capacity",
       "out of range 3..1000"},
      {"too few histograms", [](json& d) { first(d)["statistics"]["histograms"].erase(0); first(d)["statistics"]["histograms"].erase(0); },
       i0 + ".statistics.histograms", "holds 2 entries, expected 3..10"},
      {"truncated base64",
       [](json& d) {
         auto& h = first(d)["statistics"]["histograms"][1];
         h = h.get<std::string>().substr(0, h.get<std::string>().size() - 1);
       },
       i0 + ".statistics.histograms[1]", "not a multiple of 4 (truncated?)"},
      {"histogram of 100 bins", [](json& d) { first(d)["statistics"]["histograms"][2] = histogram_of(std::vector<double>(100, 1.0)); },
       i0 + ".statistics.histograms[2]", "holds 100 values (800 bytes), expected 4096"},
      {"negative weight", [&](json& d) { first(d)["statistics"]["histograms"][0] = histogram_of(negative); },
       i0 + ".statistics.histograms[0]", "bin 7 holds -1"},
      {"infinite weight", [&](json& d) { first(d)["statistics"]["histograms"][0] = histogram_of(not_finite); },
       i0 + ".statistics.histograms[0]", "bin 9 holds inf, not a finite non-negative weight"},
      {"empty histogram", [](json& d) { first(d)["statistics"]["histograms"][0] = histogram_of(std::vector<double>(4096, 0.0)); },
       i0 + ".statistics.histograms[0]", "sum to zero"},
      {"map bytes damaged",
       [](json& d) {
         auto& data = first(d)["color_map"]["data"];
         data = reencode(data, [](internal::Bytes& b) { b[b.size() / 2] ^= 0x5a; });
       },
       i0 + ".color_map.data", "color map file:"},
      {"map bytes cut", [](json& d) {
         auto& data = first(d)["color_map"]["data"];
         data = reencode(data, [](internal::Bytes& b) { b.resize(b.size() - 3); });
       },
       i0 + ".color_map.data", "truncated"},
      {"map format version", [](json& d) { first(d)["color_map"]["format_version"] = 7; }, i0 + ".color_map.format_version",
       "unsupported color map format version 7"},
      {"model edited", [](json& d) { first(d)["colors"][0]["parameters"]["mean"][0] = 1.0; }, i0 + ".colors[0]",
       "does not match the color map's model for \"green\""},
      {"model kind", [](json& d) { first(d)["colors"][1]["kind"] = "cube"; }, i0 + ".colors[1].kind",
       "expected \"gaussian\" or \"histogram\""},
      {"covariance of 8", [](json& d) { first(d)["colors"][1]["parameters"]["covariance"].erase(0); },
       i0 + ".colors[1].parameters.covariance", "holds 8 entries, expected 9..9"},
      {"histogram counts of wrong size", [](json& d) { first(d)["colors"][2]["parameters"]["bins_per_channel"] = 5; },
       i0 + ".colors[2].parameters.counts", "holds 64 values (512 bytes), expected 125"},
      {"a color missing", [](json& d) { first(d)["colors"].erase(2); }, i0 + ".colors",
       "2 entries, the color map holds 3 models"},
  };
  for (const BadDocument& bad : cases) {
    SCOPED_TRACE(bad.what);
    json document = good;
    bad.damage(document);
    Store target(folder.file("target.db"));
    try {
      import_illuminations(target, document.dump(), 0);
      ADD_FAILURE() << "accepted";
    } catch (const ImportError& e) {
      EXPECT_EQ(e.path(), bad.path);
      EXPECT_THAT(e.what(), HasSubstr(bad.message));
    }
    EXPECT_TRUE(target.list_illuminations().empty());
  }
}

TEST_F(ExchangeTest, RejectsTextThatIsNotJson) {
  source.insert_illumination(random_illumination("only", 4));
  std::string text = export_illuminations(source);
  Store target(folder.file("target.db"));
  const std::string sd_key = "\"sd\": ";
  std::string with_nan = text;
  with_nan.replace(with_nan.find(sd_key) + sd_key.size(), 1, "NaN");
  std::string with_overflow = text;
  with_overflow.replace(with_overflow.find(sd_key) + sd_key.size(), 1, "1e999");
  for (const std::string& bad : {text.substr(0, text.size() / 2), with_nan, with_overflow, std::string("\xff\xfe"), std::string()}) {
    try {
      import_illuminations(target, bad, 0);
      ADD_FAILURE() << "accepted " << bad.substr(0, 40);
    } catch (const ImportError& e) {
      EXPECT_EQ(e.path(), "$");
      EXPECT_THAT(e.what(), HasSubstr("not valid JSON"));
    }
  }
  EXPECT_TRUE(target.list_illuminations().empty());
}

}  // namespace
}  // namespace autocolor::db
