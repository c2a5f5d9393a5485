#include "library/library_command.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "library/entry_extraction.hpp"
#include "library/entry_insertion.hpp"
#include "library/entry_text.hpp"
#include "library/library_bundle.hpp"
#include "library/library_store.hpp"
#include "library/line_references.hpp"
#include "morphomap/io/write_atomically.hpp"

namespace morphomap::host {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;
using namespace library;

struct LibraryArgs {
  LibraryFile file;  // --library, else MORPHOMAP_LIBRARY, else the default
  fs::path model, output, bundle;
  std::string line, as, doc, author, prefix, text;
  std::vector<std::string> entries, wires;
  bool json = false, drafts = false;
};

/// "name" or "name@3"; a usage error otherwise.
std::pair<std::string, std::optional<std::int64_t>> parse_reference(const std::string& text) {
  static const std::regex form(R"(([^@\s]+)(@([0-9]+))?)");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw CLI::ValidationError("ENTRY", "'" + text + "': expected ENTRY or ENTRY@VERSION");
  if (!m[3].matched) return {m[1].str(), std::nullopt};
  return {m[1].str(), std::stoll(m[3].str())};
}

Entry find_entry(Library& library, const std::string& reference) {
  const auto [name, version] = parse_reference(reference);
  return library.require(name, version);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int save(const LibraryArgs& a, const std::vector<fs::path>& plugin_dirs) {
  parse_reference(a.as);
  if (a.as.find('@') != std::string::npos)
    throw CLI::ValidationError("--as", "give the entry's name; its version is automatic");
  const PackRegistry packs = load_packs(plugin_dirs, false);
  const Model model = load_model(a.model, packs);  // only a valid model is saved
  const json doc = json::parse(read_text(a.model));
  Entry e = make_entry(doc, model, packs, {a.as, a.line, a.doc, a.author, a.model});
  Library library(a.file(), true);
  library.save(e);
  std::cout << "saved " << entry_label(e.name, e.version) << " (" << e.kind << ", hash " << e.hash
            << ") in " << library.file().string() << "\n";
  return kOk;
}

int list(const LibraryArgs& a) {
  if (!fs::exists(a.file()) && !a.json) {
    std::cout << a.file().string() << ": empty (no library yet)\n";
    return kOk;
  }
  const auto found = fs::exists(a.file()) ? Library(a.file(), false).search(a.text, a.drafts)
                                          : std::vector<Entry>{};
  if (a.json) {
    json out = json::array();
    for (const auto& e : found) out.push_back(entry_summary_json(e));
    std::cout << out.dump(2) << "\n";
  } else {
    print_list(found, std::cout);
  }
  return kOk;
}

int show(const LibraryArgs& a) {
  Library library(a.file(), false);
  const Entry e = find_entry(library, a.entries.at(0));
  if (a.json)
    std::cout << entry_json(e).dump(2) << "\n";
  else
    print_entry(e, std::cout);
  return kOk;
}

int diff(const LibraryArgs& a) {
  if (a.entries.size() != 2) throw CLI::ValidationError("diff", "give two entries, A@1 B@2");
  Library library(a.file(), false);
  if (print_diff(find_entry(library, a.entries[0]), find_entry(library, a.entries[1]), std::cout) ==
      0)
    std::cout << "(the same)\n";
  return kOk;
}

std::map<std::string, std::string> parse_wires(const std::vector<std::string>& wires) {
  std::map<std::string, std::string> out;
  for (const auto& w : wires) {
    const auto eq = w.find('=');
    if (eq == std::string::npos || eq == 0 || w.find('.', eq) == std::string::npos)
      throw CLI::ValidationError("--wire", "'" + w + "': expected PORT=instance.outlet");
    out[w.substr(0, eq)] = w.substr(eq + 1);
  }
  return out;
}

void print_insert_report(const InsertReport& r, const Entry& e, const LibraryArgs& a) {
  std::cout << "inserted " << entry_label(e.name, e.version) << " into " << a.model.string()
            << ", line " << a.line << "\n";
  for (const auto& [from, to] : r.renamed)
    std::cout << "  renamed " << from << " -> " << to << "\n";
  for (const auto& w : r.wired) std::cout << "  wired " << w << "\n";
  for (const auto& p : r.packs_added) std::cout << "  added pack " << p << "\n";
  for (const auto& l : r.left) std::cout << "  left to wire: " << l << "\n";
  if (!r.left.empty())
    std::cout << "the model does not validate until those are wired (--wire PORT=inst.outlet, "
                 "or edit the inputs)\n";
}

int insert(const LibraryArgs& a) {
  Library library(a.file(), false);
  const Entry e = find_entry(library, a.entries.at(0));
  ordered_json model;
  try {
    model = ordered_json::parse(read_text(a.model));
  } catch (const ordered_json::exception& err) {  // parse_error, or out_of_range (2e308)
    throw ModelError(a.model.string(), {{"", std::string("not valid JSON: ") + err.what()}});
  }
  const InsertReport report = insert_entry(model, e, {a.line, a.prefix, parse_wires(a.wires)});
  write_atomically(a.model, model.dump(2) + "\n");
  print_insert_report(report, e, a);
  return kOk;
}

int export_bundle(const LibraryArgs& a) {
  Library library(a.file(), false);
  std::vector<Entry> entries;
  for (const auto& reference : a.entries) {
    const auto [name, version] = parse_reference(reference);
    if (version) {
      entries.push_back(find_entry(library, reference));
      continue;
    }
    const auto versions = library.versions(name);
    if (versions.empty()) find_entry(library, reference);  // throws, naming it
    for (const auto v : versions) entries.push_back(*library.find(name, v));
  }
  write_atomically(a.output, bundle_json(entries).dump(2) + "\n");
  std::cout << "exported " << entries.size() << (entries.size() == 1 ? " entry" : " entries")
            << " to " << a.output.string() << "\n";
  return kOk;
}

int import_bundle(const LibraryArgs& a) {
  const std::vector<Entry> entries = read_bundle(a.bundle);  // all checked before any write
  Library library(a.file(), true);
  const ImportResult r = library.import(entries);
  std::cout << "imported " << r.added.size() << ", skipped " << r.skipped.size()
            << " already there, into " << library.file().string() << "\n";
  for (const auto& s : r.added) std::cout << "  + " << s << "\n";
  for (const auto& s : r.skipped) std::cout << "  = " << s << " (same hash)\n";
  return kOk;
}

}  // namespace

namespace {

using Action = std::function<int()>;

void add_actions(CLI::App& lib, const std::shared_ptr<LibraryArgs>& a,
                 const std::vector<fs::path>& plugin_dirs,
                 std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* save_cmd = lib.add_subcommand("save", "save a model's line (--line) or the whole model");
  save_cmd->add_option("MODEL", a->model, "the model file")->required()->check(CLI::ExistingFile);
  save_cmd->add_option("--line", a->line, "the line to save (without: the whole model)");
  save_cmd->add_option("--as", a->as, "the entry's name (its version is automatic)")->required();
  save_cmd->add_option("--doc", a->doc, "what it does (a model: its doc by default)");
  save_cmd->add_option("--author", a->author, "who (default: MORPHOMAP_AUTHOR, USER)");
  actions.emplace_back(save_cmd, [a, &plugin_dirs] { return save(*a, plugin_dirs); });

  auto* list_cmd = lib.add_subcommand("list", "list the entries; TEXT searches names, docs, types");
  list_cmd->add_option("TEXT", a->text, "a word of a name, a doc or a component type");
  list_cmd->add_flag("--json", a->json, "every version, machine-readable");
  list_cmd->add_flag("--drafts", a->drafts, "the studio's draft versions too");
  actions.emplace_back(list_cmd, [a] { return list(*a); });

  auto* show_cmd = lib.add_subcommand("show", "print one entry (its newest version by default)");
  show_cmd->add_option("ENTRY", a->entries, "ENTRY or ENTRY@VERSION")->required()->expected(1);
  show_cmd->add_flag("--json", a->json, "the entry's JSON form, as bundles carry it");
  actions.emplace_back(show_cmd, [a] { return show(*a); });

  auto* diff_cmd = lib.add_subcommand("diff", "what differs between two entries");
  diff_cmd->add_option("ENTRIES", a->entries, "ENTRY@A ENTRY@B")->required()->expected(2);
  actions.emplace_back(diff_cmd, [a] { return diff(*a); });

  auto* insert_cmd = lib.add_subcommand("insert", "copy a line entry into a model");
  insert_cmd->add_option("ENTRY", a->entries, "ENTRY or ENTRY@VERSION")->required()->expected(1);
  insert_cmd->add_option("--into", a->model, "the model file, rewritten atomically")
      ->required()
      ->check(CLI::ExistingFile);
  insert_cmd->add_option("--line", a->line, "the model's line its steps end")->required();
  insert_cmd->add_option("--prefix", a->prefix, "put before the names the model already has");
  insert_cmd->add_option("--wire", a->wires, "PORT=instance.outlet: wire a port (repeatable)");
  actions.emplace_back(insert_cmd, [a] { return insert(*a); });

  auto* export_cmd = lib.add_subcommand("export", "write entries to a bundle (JSON)");
  export_cmd->add_option("ENTRIES", a->entries, "ENTRY (every version) or ENTRY@VERSION")
      ->required();
  export_cmd->add_option("-o,--output", a->output, "the bundle file")->required();
  actions.emplace_back(export_cmd, [a] { return export_bundle(*a); });

  auto* import_cmd = lib.add_subcommand("import", "add a bundle's entries, versions kept");
  import_cmd->add_option("BUNDLE", a->bundle, "the bundle file")
      ->required()
      ->check(CLI::ExistingFile);
  actions.emplace_back(import_cmd, [a] { return import_bundle(*a); });
}

}  // namespace

LibraryFile add_library_option(CLI::App& app) {
  auto chosen = std::make_shared<fs::path>();
  app.add_option("--library", *chosen,
                 "the library file (default: MORPHOMAP_LIBRARY, else "
                 "$XDG_DATA_HOME/morphomap/library.sqlite); before or after the subcommand")
      ->allow_extra_args(false);
  LibraryFile file = [chosen] { return chosen->empty() ? default_library_file() : *chosen; };
  install_line_resolver(file);
  return file;
}

Subcommand add_library_command(CLI::App& app, const std::vector<fs::path>& plugin_dirs,
                               LibraryFile library_file) {
  auto a = std::make_shared<LibraryArgs>();
  a->file = std::move(library_file);
  auto* lib = app.add_subcommand("library", "the library of process lines and models (SQLite)");
  lib->require_subcommand(1);
  auto actions = std::make_shared<std::vector<std::pair<CLI::App*, Action>>>();
  add_actions(*lib, a, plugin_dirs, *actions);
  return {lib, [actions] {
            return with_exit_codes([&] {
              try {
                for (const auto& [cmd, action] : *actions)
                  if (*cmd) return action();
              } catch (const CLI::ValidationError& e) {  // a malformed ENTRY@VERSION, --wire
                std::cerr << "morphomap library: " << e.what() << "\n";
              }
              return int{kUsage};
            });
          }};
}

}  // namespace morphomap::host
