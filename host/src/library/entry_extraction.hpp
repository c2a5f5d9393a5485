#pragma once
// From a model to an entry's content. A line entry holds the line's steps, the declarations of
// the components it runs, and its ports: "in", each outlet of the model it reads from outside
// (named as in the model, "grid.cells", with its type and the inlets or block conditions that
// read it), and "out", each of its outlets that the rest of the model reads. A model entry holds
// the whole model document.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "library/entry.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::host::library {

/// The content of the line `line` of `doc`, a model that loaded as `model` (whose specs give the
/// ports' types). Throws std::invalid_argument when the model has no such line.
nlohmann::json line_content(const nlohmann::json& doc, const Model& model, const std::string& line);

/// The content of the whole model: its document without "$schema".
nlohmann::json model_content(const nlohmann::json& doc);

/// {"pack": "version"} of the packs the content's components come from (a model entry: every
/// pack the model names).
nlohmann::json packs_needed(const nlohmann::json& content, const PackRegistry& packs);

/// What an entry is made from, besides the model: `library save`'s arguments, or the studio's.
struct EntryRequest {
  std::string name;
  std::string line;                    // empty: the whole model
  std::string doc;                     // empty for a model: the model's own doc
  std::string author;                  // empty: default_author()
  std::filesystem::path source_model;  // where the model was read from (made absolute)
  bool draft = false;
};

/// The entry of `request.line` of `doc` (or of the whole model), not saved yet: its content,
/// the packs it needs with their versions, who, when and from where.
Entry make_entry(const nlohmann::json& doc, const Model& model, const PackRegistry& packs,
                 const EntryRequest& request);

}  // namespace morphomap::host::library
