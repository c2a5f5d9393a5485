#pragma once
// What `library list`, `show` and `diff` print for a person (their --json forms are the entry's
// JSON form, entry.hpp).

#include <ostream>
#include <vector>

#include "library/entry.hpp"

namespace morphomap::host::library {

/// One line per name (its newest version, how many there are, its doc's first line, its types).
void print_list(const std::vector<Entry>& every_version, std::ostream& out);

/// The entry: its record, then its steps, components and ports (a line) or its lines (a model).
void print_entry(const Entry& entry, std::ostream& out);

/// Every difference between two entries, one per line at its JSON pointer in the entry's JSON
/// form: "~ POINTER: OLD -> NEW", "+ POINTER: NEW", "- POINTER: OLD". Returns how many.
int print_diff(const Entry& a, const Entry& b, std::ostream& out);

}  // namespace morphomap::host::library
