#pragma once
// The files a studio reads and writes: only inside the folders it was given (symlinks and ".."
// resolved first), and saves that never leave a half-written model behind.

#include <filesystem>
#include <optional>
#include <string>

namespace morphomap::host::studio {

/// True when `path`, resolved (symlinks, ".."; the parts that do not exist yet taken as
/// written), lies inside `folder`, resolved likewise.
bool path_within(const std::filesystem::path& path, const std::filesystem::path& folder);

/// The file's bytes, or nothing when it cannot be read.
std::optional<std::string> read_text(const std::filesystem::path& file);

/// Keeps a previous FILE as FILE.bak, then writes FILE, each with write_atomically (whole or not
/// at all). Returns the backup's path (empty when there was no previous file). Throws WriteError
/// saying which file could not be written.
std::filesystem::path save_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace morphomap::host::studio
