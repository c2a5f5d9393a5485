#include "library/entry.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <set>

namespace morphomap::host::library {

using nlohmann::json;

std::string content_hash(const std::string& kind, const json& content) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : kind + "\n" + content.dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string component_types(const Entry& entry) {
  std::set<std::string> types;
  if (const auto c = entry.content.find("components"); c != entry.content.end() && c->is_object())
    for (const auto& [name, decl] : c->items())
      if (decl.is_object() && decl.contains("type") && decl["type"].is_string())
        types.insert(decl["type"].get<std::string>());
  std::string out;
  for (const auto& t : types) out += (out.empty() ? "" : " ") + t;
  return out;
}

json entry_json(const Entry& e) {
  json j = {{"name", e.name},     {"version", e.version},
            {"kind", e.kind},     {"doc", e.doc},
            {"author", e.author}, {"created", e.created},
            {"packs", e.packs},   {"content", e.content},
            {"hash", e.hash},     {"source", {{"model", e.source_model}, {"line", e.source_line}}}};
  if (e.draft) j["draft"] = true;  // absent for a published entry: bundles of before read alike
  return j;
}

json entry_summary_json(const Entry& e) {
  json j = entry_json(e);
  j.erase("content");
  j["types"] = component_types(e);
  return j;
}

namespace {

/// The string at `key` of `j`, or "" with a problem said.
std::string text_at(const json& j, const char* key, const std::string& pointer,
                    std::vector<std::string>& problems, bool required = true) {
  const auto it = j.find(key);
  if (it == j.end()) {
    if (required) problems.push_back(pointer + "/" + key + ": missing (expected a string)");
    return "";
  }
  if (!it->is_string()) {
    problems.push_back(pointer + "/" + key + ": expected a string, got " + it->dump());
    return "";
  }
  return it->get<std::string>();
}

void check_packs(const json& packs, const std::string& pointer,
                 std::vector<std::string>& problems) {
  if (!packs.is_object()) {
    problems.push_back(pointer + ": expected {\"pack\": \"version\"}, got " + packs.dump());
    return;
  }
  for (const auto& [name, version] : packs.items())
    if (!version.is_string())
      problems.push_back(pointer + "/" + name + ": expected a version string, got " +
                         version.dump());
}

void check_content(const Entry& e, const std::string& pointer, std::vector<std::string>& problems) {
  if (!e.content.is_object()) {
    problems.push_back(pointer + ": expected an object, got " + e.content.dump());
    return;
  }
  if (!e.content.contains("components") || !e.content["components"].is_object())
    problems.push_back(pointer + "/components: expected an object of component instances");
  if (e.kind == "line") {
    if (!e.content.contains("steps") || !e.content["steps"].is_array())
      problems.push_back(pointer + "/steps: expected the line's array of steps");
    if (!e.content.contains("ports") || !e.content["ports"].is_object())
      problems.push_back(pointer + "/ports: expected {\"in\": [...], \"out\": [...]}");
  } else if (!e.content.contains("lines") || !e.content["lines"].is_object()) {
    problems.push_back(pointer + "/lines: expected the model's object of lines");
  }
}

}  // namespace

Entry entry_from_json(const json& j, const std::string& pointer,
                      std::vector<std::string>& problems) {
  Entry e;
  if (!j.is_object()) {
    problems.push_back(pointer + ": expected an entry object, got " + j.dump().substr(0, 40));
    return e;
  }
  const std::size_t before = problems.size();
  e.name = text_at(j, "name", pointer, problems);
  if (j.contains("name") && e.name.find_first_of("@ \t\n") != std::string::npos)
    problems.push_back(pointer + "/name: '" + e.name + "' may not contain '@' or spaces");
  if (const auto v = j.find("version"); v == j.end() || !v->is_number_integer() || *v < 1)
    problems.push_back(pointer + "/version: expected a version number >= 1" +
                       (v == j.end() ? std::string(", missing") : ", got " + v->dump()));
  else
    e.version = v->get<std::int64_t>();
  e.kind = text_at(j, "kind", pointer, problems);
  if (!e.kind.empty() && e.kind != "line" && e.kind != "model")
    problems.push_back(pointer + "/kind: expected \"line\" or \"model\", got \"" + e.kind + "\"");
  e.doc = text_at(j, "doc", pointer, problems, false);
  e.author = text_at(j, "author", pointer, problems);
  e.created = text_at(j, "created", pointer, problems);
  e.packs = j.value("packs", json::object());
  check_packs(e.packs, pointer + "/packs", problems);
  e.content = j.value("content", json());
  check_content(e, pointer + "/content", problems);
  e.hash = text_at(j, "hash", pointer, problems);
  const json source = j.value("source", json::object());
  e.source_model =
      source.is_object() ? text_at(source, "model", pointer + "/source", problems) : "";
  e.source_line =
      source.is_object() ? text_at(source, "line", pointer + "/source", problems, false) : "";
  if (const auto d = j.find("draft"); d != j.end() && !d->is_boolean())
    problems.push_back(pointer + "/draft: expected true or false, got " + d->dump());
  else
    e.draft = d != j.end() && d->get<bool>();
  if (problems.size() == before && content_hash(e.kind, e.content) != e.hash)
    problems.push_back(pointer + "/hash: " + e.hash + " is not the hash of the content (" +
                       content_hash(e.kind, e.content) + "): the entry was changed or damaged");
  return e;
}

std::string describe_in_port(const json& port) {
  std::string readers;
  for (const auto& place : port.at("to"))
    readers += (readers.empty() ? "" : ", ") +
               (place.contains("step")
                    ? "the block condition at steps" + place.at("step").get<std::string>()
                    : place.at("component").get<std::string>() + "." +
                          place.at("inlet").get<std::string>());
  const json& type = port.contains("type") ? port.at("type") : json("?");
  return port.at("name").get<std::string>() + " (" + type.get<std::string>() + "), read by " +
         readers;
}

std::string default_author() {
  for (const char* var : {"MORPHOMAP_AUTHOR", "USER", "LOGNAME"})
    if (const char* v = std::getenv(var); v && *v) return v;
  return "unknown";
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string entry_label(const std::string& name, std::int64_t version) {
  return name + "@" + std::to_string(version);
}

}  // namespace morphomap::host::library
