#pragma once
// Bundles: entries in one JSON file, for sharing a library's lines with another library.
//
//   {"morphomap_library_bundle": 1, "entries": [<entry's JSON form>, ...]}
//
// A bundle is checked whole before anything is written: its format version, every entry's keys
// and types, each hash against its content, and no name@version twice.

#include <filesystem>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "library/entry.hpp"

namespace morphomap::host::library {

inline constexpr int kBundleFormatVersion = 1;

/// A bundle that cannot be imported: the file, then each problem at its JSON pointer.
class BundleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

nlohmann::json bundle_json(const std::vector<Entry>& entries);

/// Every entry of the bundle file, checked; throws BundleError listing every problem.
std::vector<Entry> read_bundle(const std::filesystem::path& file);

}  // namespace morphomap::host::library
