#pragma once
// Writing a file whole or not at all: every writer of the SDK, the host and the packs goes
// through here, so a crash, a full disk or a failing writer never leaves a half-written file
// under the final name, and every file gets the same safety (docs/design/0017-writing-files.md).

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string_view>

namespace morphomap {

/// A file could not be written; the message names the file and why. The file's previous version,
/// if any, is untouched.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The temporary a writer of `file` uses: beside it (same file system, so the rename is atomic),
/// unique to this process and thread, with the final name's extension last so that writers
/// that choose a format by extension (OpenMesh) still choose the right one.
std::filesystem::path temporary_beside(const std::filesystem::path& file);

/// Makes a finished temporary durable (fsync), renames it over `file` and syncs the folder; on
/// failure removes the temporary and throws WriteError. For writers that stream into a
/// temporary_beside() over many calls (the GIF writer); the others below call it.
void replace_with(const std::filesystem::path& temporary, const std::filesystem::path& file);

/// Calls `write(temporary)` (a writer that needs a path), then makes the temporary durable
/// (fsync) and renames it over `file`, then syncs the folder. On any failure, the temporary is
/// removed and WriteError (or what `write` threw) propagates.
void write_atomically_via(const std::filesystem::path& file,
                          const std::function<void(const std::filesystem::path&)>& write);

/// The same for a writer of a stream.
void write_atomically(const std::filesystem::path& file,
                      const std::function<void(std::ostream&)>& body);

/// The same for bytes already in memory.
void write_atomically(const std::filesystem::path& file, std::string_view bytes);

}  // namespace morphomap
