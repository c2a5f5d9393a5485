#include "studio/studio_files.hpp"

#include <fstream>
#include <sstream>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap::host::studio {

namespace fs = std::filesystem;

bool path_within(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  if (ec) return false;
  const fs::path root = fs::weakly_canonical(fs::absolute(folder), ec);
  if (ec) return false;
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q) {
    if (r->empty()) continue;  // a trailing separator
    if (q == p.end() || *q != *r) return false;
  }
  return true;
}

std::optional<std::string> read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return text.str();
}

fs::path save_atomically(const fs::path& file, const std::string& text) {
  // the previous version first, whole, as FILE.bak; then the new one: after a crash between the
  // two, both files are whole
  fs::path backup;
  std::error_code ec;
  if (fs::exists(file, ec)) {
    backup = file.string() + ".bak";
    const auto previous = read_text(file);
    if (!previous)
      throw WriteError("cannot read " + file.string() + " to keep it as " + backup.string());
    write_atomically(backup, *previous);
  }
  write_atomically(file, text);
  return backup;
}

}  // namespace morphomap::host::studio
