#pragma once
// A line entry into a model document: its components join the model's (renamed with a prefix
// where a name is taken), its steps end the chosen line, its "in" ports are wired by name to
// outlets the model has (or as asked), and the packs it needs join the model's.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "library/entry.hpp"

namespace morphomap::host::library {

/// The entry cannot go into this model as asked; the message says why and what to do.
class InsertError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct InsertRequest {
  std::string line;    // the model's line that the entry's steps are appended to (made if absent)
  std::string prefix;  // put before each entry component whose name the model already has
  std::map<std::string, std::string> wires;  // port name -> "instance.outlet" of the model
};

struct InsertReport {
  std::map<std::string, std::string> renamed;  // entry component -> its name in the model
  std::vector<std::string> wired;              // "port -> instance.outlet"
  std::vector<std::string> left;               // ports nothing was wired to, with their inlets
  std::vector<std::string> packs_added;
};

/// Inserts `entry` into `model` (a model document); throws InsertError, after which the document
/// is not to be written (it may have gained empty "components" or "lines").
InsertReport insert_entry(nlohmann::ordered_json& model, const Entry& entry,
                          const InsertRequest& request);

}  // namespace morphomap::host::library
