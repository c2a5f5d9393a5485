#include "library/entry_text.hpp"

#include <map>

namespace morphomap::host::library {

using nlohmann::json;

namespace {

std::string first_line(const std::string& text, std::size_t width) {
  std::string line = text.substr(0, text.find('\n'));
  return line.size() > width ? line.substr(0, width - 3) + "..." : line;
}

void print_ports(const json& ports, std::ostream& out) {
  for (const auto& p : ports.value("in", json::array())) {
    out << "  in   " << describe_in_port(p) << "\n";
  }
  for (const auto& p : ports.value("out", json::array()))
    out << "  out  " << p["name"].get<std::string>() << " (" << p.value("type", "?")
        << "), read in the model it came from by " << p["read_by"].dump() << "\n";
}

void print_components(const json& components, std::ostream& out) {
  for (const auto& [name, decl] : components.items()) {
    out << "  " << name << ": " << decl.value("type", "?");
    if (decl.contains("params")) out << "  " << decl["params"].dump();
    if (decl.contains("inputs")) out << "  inputs " << decl["inputs"].dump();
    out << "\n";
  }
}

void diff(const json& a, const json& b, const json::json_pointer& at, int& count,
          std::ostream& out) {
  if (a == b) return;
  const auto say = [&](const char* mark, const json::json_pointer& p, const std::string& what) {
    out << mark << " " << (p.empty() ? "/" : p.to_string()) << ": " << what << "\n";
    ++count;
  };
  if (!a.is_object() || !b.is_object()) return say("~", at, a.dump() + " -> " + b.dump());
  for (const auto& [key, value] : a.items())
    if (!b.contains(key))
      say("-", at / key, value.dump());
    else
      diff(value, b[key], at / key, count, out);
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) say("+", at / key, value.dump());
}

}  // namespace

void print_list(const std::vector<Entry>& every_version, std::ostream& out) {
  std::map<std::string, std::pair<const Entry*, int>> newest;  // name -> newest, versions
  for (const auto& e : every_version) {
    auto& [entry, count] = newest[e.name];
    if (!entry || e.version > entry->version) entry = &e;
    ++count;
  }
  for (const auto& [name, row] : newest) {
    const Entry& e = *row.first;
    out << entry_label(name, e.version) << "  " << e.kind << (e.draft ? " draft" : "") << "  ("
        << row.second << (row.second == 1 ? " version" : " versions") << ")  "
        << first_line(e.doc, 60) << "  [" << component_types(e) << "]\n";
  }
}

void print_entry(const Entry& e, std::ostream& out) {
  out << entry_label(e.name, e.version) << "  (" << e.kind << (e.draft ? ", a draft" : "")
      << ", hash " << e.hash << ")\n";
  if (!e.doc.empty()) out << "  " << e.doc << "\n";
  out << "author: " << e.author << "\ncreated: " << e.created << "\nfrom: " << e.source_model
      << (e.source_line.empty() ? "" : ", line " + e.source_line) << "\npacks:";
  for (const auto& [pack, version] : e.packs.items())
    out << " " << pack << " " << version.get<std::string>();
  out << "\n";
  if (e.kind == "line") {
    out << "steps: " << e.content["steps"].dump() << "\ncomponents:\n";
    print_components(e.content["components"], out);
    out << "ports:\n";
    print_ports(e.content["ports"], out);
  } else {
    out << "components:\n";
    print_components(e.content["components"], out);
    out << "lines:\n";
    for (const auto& [line, steps] : e.content["lines"].items())
      out << "  " << line << ": " << steps.dump() << "\n";
  }
}

int print_diff(const Entry& a, const Entry& b, std::ostream& out) {
  out << "--- " << entry_label(a.name, a.version) << "\n+++ " << entry_label(b.name, b.version)
      << "\n";
  int count = 0;
  json ja = entry_json(a), jb = entry_json(b);
  for (auto* j : {&ja, &jb}) {  // what tells two versions apart by construction
    j->erase("version");
    j->erase("name");
  }
  diff(ja, jb, json::json_pointer(), count, out);
  return count;
}

}  // namespace morphomap::host::library
