#pragma once
// Where a writer's finished bytes go. A writer that formats a whole file in memory (OBJ, PLY,
// VTK) hands the bytes to a sink instead of writing them itself, so that the same formatting
// serves a synchronous write and a run's background writer (docs/design/0037).

#include <filesystem>
#include <functional>
#include <string_view>

namespace morphomap {

/// Takes the finished bytes of `file`: writes them whole (write_atomically) now or later. A sink
/// that writes now throws WriteError when it cannot; a background sink reports later, through the
/// run (BackgroundWriter).
using FileSink = std::function<void(const std::filesystem::path& file, std::string_view bytes)>;

/// The sink `sink` is, or write_atomically when it is empty.
void write_to(const FileSink& sink, const std::filesystem::path& file, std::string_view bytes);

}  // namespace morphomap
