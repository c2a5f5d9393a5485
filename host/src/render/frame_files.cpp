#include "render/frame_files.hpp"

#include <algorithm>
#include <cctype>

namespace morphomap::render {
namespace fs = std::filesystem;
namespace {

bool is_mesh_file(const fs::path& p) {
  auto ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".obj" || ext == ".ply" || ext == ".off";
}

long long parse_integer(const std::string& part, const std::string& whole) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(part, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != part.size() || part.empty())
    throw FrameSelectionError("--frames " + whole + ": '" + part +
                              "' is not an integer (expected A:B:S, e.g. 0:40:4)");
  return v;
}

}  // namespace

std::optional<long long> frame_number_in_name(const fs::path& file) {
  const std::string stem = file.stem().string();
  auto end = stem.find_last_of("0123456789");
  if (end == std::string::npos) return std::nullopt;
  auto begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  try {
    return std::stoll(stem.substr(begin, end - begin + 1));
  } catch (const std::exception&) {
    return std::nullopt;  // too many digits for a frame number
  }
}

std::vector<FrameFile> collect_frame_files(const std::vector<fs::path>& inputs) {
  if (inputs.empty())
    throw FrameSelectionError("nothing to render: give a run directory or mesh files");
  std::vector<FrameFile> out;
  for (const auto& input : inputs) {
    if (fs::is_directory(input)) {
      std::vector<FrameFile> found;
      for (const auto& entry : fs::directory_iterator(input))
        if (entry.is_regular_file() && is_mesh_file(entry.path()))
          found.push_back({entry.path(), frame_number_in_name(entry.path()).value_or(0)});
      if (found.empty())
        throw FrameSelectionError(input.string() +
                                  ": no .obj, .ply or .off files in this directory");
      std::sort(found.begin(), found.end(), [](const FrameFile& a, const FrameFile& b) {
        return a.frame != b.frame ? a.frame < b.frame : a.path.filename() < b.path.filename();
      });
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(input)) {
      if (!is_mesh_file(input))
        throw FrameSelectionError(input.string() +
                                  ": not a mesh file (expected .obj, .ply or .off)");
      out.push_back(
          {input, frame_number_in_name(input).value_or(static_cast<long long>(out.size()))});
    } else {
      throw FrameSelectionError(input.string() + ": no such file or directory");
    }
  }
  return out;
}

bool FrameRange::contains(long long frame) const {
  if (first && frame < *first) return false;
  if (last && frame > *last) return false;
  return (frame - first.value_or(0)) % step == 0;
}

FrameRange parse_frame_range(const std::string& text) {
  std::vector<std::string> parts{""};
  for (const char c : text) {
    if (c == ':')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  if (parts.size() > 3)
    throw FrameSelectionError("--frames " + text + ": expected A:B:S (at most three parts)");
  FrameRange range;
  if (parts.size() == 1) {  // a single frame
    range.first = range.last = parse_integer(parts[0], text);
    return range;
  }
  if (!parts[0].empty()) range.first = parse_integer(parts[0], text);
  if (!parts[1].empty()) range.last = parse_integer(parts[1], text);
  if (parts.size() == 3 && !parts[2].empty()) range.step = parse_integer(parts[2], text);
  if (range.step <= 0)
    throw FrameSelectionError("--frames " + text + ": the step must be positive");
  if (range.first && range.last && *range.first > *range.last)
    throw FrameSelectionError("--frames " + text + ": the first frame is after the last");
  return range;
}

std::vector<FrameFile> select_frames(const std::vector<FrameFile>& files, const FrameRange& range) {
  std::vector<FrameFile> out;
  for (const auto& f : files)
    if (range.contains(f.frame)) out.push_back(f);
  return out;
}

}  // namespace morphomap::render
