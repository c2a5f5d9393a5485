#pragma once
// One version of a library entry: a process line (its components, the wiring inside it and the
// ports it needs from outside) or a whole model, with who made it, when, from what, and what it
// needs. Its JSON form is the one `library show --json` prints and bundles carry.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace morphomap::host::library {

struct Entry {
  std::string name;
  std::int64_t version = 0;
  std::string kind;  // "line" or "model"
  std::string doc, author, created;
  nlohmann::json packs = nlohmann::json::object();  // {"core": "1.0.0"}: the packs it needs
  nlohmann::json content;                           // entry_content.md: steps, components, ports
  std::string hash;                                 // of kind and content (content_hash)
  std::string source_model, source_line;            // where it was saved from
  bool draft = false;  // saved by the studio as the line was edited, not published
};

/// FNV-1a (64 bits, hex) over the kind and the canonical text of the content: the same line
/// saved twice, from any model, has the same hash.
std::string content_hash(const std::string& kind, const nlohmann::json& content);

/// The component types an entry uses, for search ("core.PairDistance core.Unsew").
std::string component_types(const Entry& entry);

nlohmann::json entry_json(const Entry& entry);

/// entry_json without the content, with the component types: a row of `library list --json`.
nlohmann::json entry_summary_json(const Entry& entry);

/// Reads an entry's JSON form; every problem is appended to `problems` as "POINTER: what", with
/// `pointer` the entry's place (a bundle's "/entries/3"). Checks the hash against the content.
Entry entry_from_json(const nlohmann::json& j, const std::string& pointer,
                      std::vector<std::string>& problems);

/// An "in" port of a line entry and who reads it: "sense.pairs (point_pairs), read by
/// probe.pairs, the block condition at steps/1/if".
std::string describe_in_port(const nlohmann::json& port);

/// Who saves: MORPHOMAP_AUTHOR, else USER, else LOGNAME, else "unknown".
std::string default_author();

/// Now, UTC, as entries record it ("2026-12-24T19:46:14Z").
std::string utc_now();

/// "name@3"
std::string entry_label(const std::string& name, std::int64_t version);

}  // namespace morphomap::host::library
