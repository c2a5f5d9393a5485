#pragma once
// The sweep's contact sheet (sheet.png): one row per case, labelled with its parameters and its
// summary numbers, the same frames in every row and one camera for all, so the cases compare by
// eye (the paper's figure 13 as one picture). A failed case keeps its row, with blank tiles.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "sweep/sweep_manifest.hpp"

namespace morphomap::host::sweep {

inline constexpr const char* kSheetFile = "sheet.png";

struct SheetOptions {
  std::string frames;  // A:B:S; empty: five frames spread over the first finished case's
  int tile_width = 240, tile_height = 160;
  std::filesystem::path camera;  // a camera file (as `morphomap render --camera`); empty: auto
};

/// --sheet-frames, --sheet-size (WxH) and --sheet-camera (a camera file, read here so that a bad
/// one is refused before any case runs) as options; throws SweepUsageError naming the option.
SheetOptions sheet_options(const std::string& frames, const std::string& size,
                           const std::string& camera = {});

/// Writes DIR/sheet.png and returns it; nullopt (and why, on `log`) when no case has frames to
/// draw. Throws what the renderer throws (a mesh that cannot be read, no OpenGL).
std::optional<std::filesystem::path> make_sweep_sheet(const SweepManifest& m,
                                                      const std::filesystem::path& dir,
                                                      const SheetOptions& options,
                                                      std::ostream* log);

/// The frame numbers the sheet shows: those of `available` in `frames` (A:B:S), or five spread
/// from the first to the last when `frames` is empty (fewer when there are fewer).
std::vector<long long> sheet_frame_numbers(const std::vector<long long>& available,
                                           const std::string& frames);

}  // namespace morphomap::host::sweep
