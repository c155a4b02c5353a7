#include "server/cli/models_command.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "db/exchange.hpp"
#include "db/store.hpp"
#include "io/file_bytes.hpp"

namespace autocolor::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::int64_t wall_time_now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

struct ListArguments {
  fs::path db;
  bool json_output = false;
};

json summary_json(const db::IlluminationSummary& s) {
  json colors = json::array();
  for (const auto& c : s.colors) colors.push_back({{"label", c.label}, {"kind", c.kind}});
  return {{"id", s.id},
          {"name", s.name},
          {"created", {{"robot_time_s", s.created.robot_time_s}, {"wall_time_ms", s.created.wall_time_ms}}},
          {"learned", db::name_of(s.learned.how)},
          {"revision_of", s.learned.revision_of ? json(*s.learned.revision_of) : json(nullptr)},
          {"histograms", s.histogram_count},
          {"distances", {{"mean", s.distances.mean}, {"sd", s.distances.sd}}},
          {"colors", colors}};
}

void run_list(const ListArguments& args) {
  const db::Store store(args.db, db::OpenMode::MustExist);
  const auto illuminations = store.list_illuminations();
  if (args.json_output) {
    json list = json::array();
    for (const auto& s : illuminations) list.push_back(summary_json(s));
    std::cout << json{{"illuminations", list}}.dump(2) << "\n";
    return;
  }
  if (illuminations.empty()) std::cout << "no illuminations in " << args.db.string() << "\n";
  for (const auto& s : illuminations) {
    std::cout << s.id << "  " << s.name << "  (" << db::name_of(s.learned.how);
    if (s.learned.revision_of) std::cout << " of " << *s.learned.revision_of;
    std::cout << ", " << s.histogram_count << " histograms, JS distance " << s.distances.mean << " ± " << s.distances.sd
              << ")  colors:";
    for (const auto& c : s.colors) std::cout << " " << c.label << "/" << c.kind;
    std::cout << "\n";
  }
}

struct ExportArguments {
  fs::path db, out;
  std::optional<db::IlluminationId> id;
  bool all = false;
};

void run_export(const ExportArguments& args) {
  const db::Store store(args.db, db::OpenMode::MustExist);
  const std::string document = db::export_illuminations(store, args.id);
  io::write_file_atomically(args.out, {reinterpret_cast<const std::uint8_t*>(document.data()), document.size()});
  std::cout << "wrote " << json::parse(document)["illuminations"].size() << " illumination(s) to " << args.out.string()
            << "\n";
}

struct ImportArguments {
  fs::path db, in;
};

void run_import(const ImportArguments& args) {
  const std::vector<std::uint8_t> bytes = io::read_file_bytes(args.in);
  db::Store store(args.db);
  try {
    const auto ids = db::import_illuminations(
        store, {reinterpret_cast<const char*>(bytes.data()), bytes.size()}, wall_time_now_ms());
    std::cout << "imported " << ids.size() << " illumination(s) into " << args.db.string() << "\n";
  } catch (const db::ImportError& e) {
    throw std::runtime_error(args.in.string() + ": nothing imported: " + e.what());
  }
}

}  // namespace

void add_models_command(CLI::App& app) {
  CLI::App* models = app.add_subcommand("models", "List the stored illuminations, export them, import them");
  models->require_subcommand(1);

  auto list = std::make_shared<ListArguments>();
  CLI::App* list_cmd = models->add_subcommand("list", "List the illuminations of a store");
  list_cmd->add_option("--db", list->db, "Store file")->required();
  list_cmd->add_flag("--json", list->json_output, "Print JSON");
  list_cmd->callback([list] { run_list(*list); });

  auto exported = std::make_shared<ExportArguments>();
  CLI::App* export_cmd = models->add_subcommand("export", "Write illuminations as a JSON document");
  export_cmd->add_option("--db", exported->db, "Store file")->required();
  auto* id_option = export_cmd->add_option("--id", exported->id, "The illumination to export");
  auto* all_flag = export_cmd->add_flag("--all", exported->all, "Export every illumination");
  id_option->excludes(all_flag);
  export_cmd->add_option("--out", exported->out, "Document to write")->required();
  export_cmd->callback([exported] {
    if (!exported->id && !exported->all) throw CLI::RequiredError("--id or --all");
    run_export(*exported);
  });

  auto imported = std::make_shared<ImportArguments>();
  CLI::App* import_cmd = models->add_subcommand("import", "Add the illuminations of a document to a store");
  import_cmd->add_option("--db", imported->db, "Store file (created if missing)")->required();
  import_cmd->add_option("--in", imported->in, "Document to read")->required();
  import_cmd->callback([imported] { run_import(*imported); });
}

}  // namespace autocolor::cli
