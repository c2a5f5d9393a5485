#pragma once
// Which mesh files make the frames of a render: a run directory (every .obj, .ply and .off in
// it) or files named one by one, each with the frame number read from its name, then narrowed to
// a --frames A:B:S range.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace morphomap::render {

class FrameSelectionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FrameFile {
  std::filesystem::path path;
  long long frame = 0;  // the last run of digits in the file name; its position if it has none
};

/// The frame number in a file name: its last run of digits ("frame_0012.obj" -> 12).
std::optional<long long> frame_number_in_name(const std::filesystem::path& file);

/// Directories give all their mesh files (not recursively) sorted by frame number then name;
/// files are taken in the order given. Throws FrameSelectionError for a missing input, an empty
/// directory or a file that is not .obj, .ply or .off.
std::vector<FrameFile> collect_frame_files(const std::vector<std::filesystem::path>& inputs);

/// A:B:S, every part optional ("10:", ":20", "0:40:4", "7"): frames n with A <= n <= B and
/// (n - A) % S == 0.
struct FrameRange {
  std::optional<long long> first, last;
  long long step = 1;
  bool contains(long long frame) const;
};
FrameRange parse_frame_range(const std::string& text);

std::vector<FrameFile> select_frames(const std::vector<FrameFile>& files, const FrameRange& range);

}  // namespace morphomap::render
