// Formats by extension and whole-file reads (writers go through morphomap/io/write_atomically.hpp).
#include <algorithm>
#include <cctype>
#include <fstream>
#include <vector>

#include "cache_layout.hpp"

namespace morphomap {

PointCacheFormat format_from_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".pc2") return PointCacheFormat::pc2;
  if (ext == ".mdd") return PointCacheFormat::mdd;
  if (ext == ".csv") return PointCacheFormat::csv;
  throw std::invalid_argument(file.string() + ": unknown motion format '" + ext +
                              "'; expected .pc2, .mdd or .csv");
}

namespace {

std::vector<std::byte> read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the file");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  std::vector<std::byte> bytes(size);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in) throw std::runtime_error(file.string() + ": reading failed");
  return bytes;
}

}  // namespace

AnimationFunctionsSet read_motion(const std::filesystem::path& file) {
  const auto format = format_from_extension(file);
  const auto bytes = read_bytes(file);
  switch (format) {
    case PointCacheFormat::pc2:
      return read_pc2(bytes, file.string());
    case PointCacheFormat::mdd:
      return read_mdd(bytes, file.string());
    case PointCacheFormat::csv:
      break;
  }
  return read_csv(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                  file.string());
}

std::unique_ptr<MotionSource> open_motion(const std::filesystem::path& file) {
  if (format_from_extension(file) == PointCacheFormat::csv)
    return std::make_unique<AnimationFunctionsSet>(read_motion(file));
  return std::make_unique<MappedPointCache>(file);
}

void write_motion(const MotionSource& motion, const std::filesystem::path& file) {
  switch (format_from_extension(file)) {
    case PointCacheFormat::pc2:
      return write_pc2(motion, file);
    case PointCacheFormat::mdd:
      return write_mdd(motion, file);
    case PointCacheFormat::csv:
      return write_csv(motion, file);
  }
}



}  // namespace morphomap
