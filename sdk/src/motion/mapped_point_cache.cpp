// A PC2 or MDD file behind the frame interface through POSIX mmap: the kernel pages frames in and
// out, so a cache larger than memory still runs, and opening costs only the header check.
#include <bit>
#include <cerrno>
#include <cstring>
#include <memory>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cache_layout.hpp"

namespace morphomap {

namespace {

std::string os_error(const std::string& file, const char* what) {
  return file + ": cannot " + what + " (" + std::strerror(errno) + ")";
}

}  // namespace

MappedPointCache::MappedPointCache(const std::filesystem::path& file, const Pc2Options& pc2,
                                   const MddOptions& mdd)
    : name_(file.string()) {
  format_ = format_from_extension(file);
  if (format_ == PointCacheFormat::csv)
    throw std::invalid_argument(name_ + ": a CSV file is text and cannot be mapped; use read_csv");
  const int fd = ::open(name_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(os_error(name_, "open the file"));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    throw std::runtime_error(os_error(name_, "stat the file"));
  }
  map_size_ = static_cast<std::size_t>(st.st_size);
  if (map_size_ != 0) {
    void* p = ::mmap(nullptr, map_size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      ::close(fd);
      throw std::runtime_error(os_error(name_, "map the file"));
    }
    map_ = static_cast<const std::byte*>(p);
    // Frames are usually read in order; let the kernel read ahead.
    ::madvise(p, map_size_, MADV_SEQUENTIAL);
  }
  ::close(fd);  // the mapping keeps the file
  try {
    const std::span<const std::byte> bytes(map_, map_size_);
    const auto layout = format_ == PointCacheFormat::pc2 ? detail::parse_pc2(bytes, name_, pc2)
                                                         : detail::parse_mdd(bytes, name_, mdd);
    info_ = layout.info;
    data_offset_ = layout.data_offset;
  } catch (...) {
    if (map_) ::munmap(const_cast<std::byte*>(map_), map_size_);
    throw;
  }
}

MappedPointCache::~MappedPointCache() {
  if (map_) ::munmap(const_cast<std::byte*>(map_), map_size_);
}

FrameView MappedPointCache::frame(std::uint32_t f) const {
  check_frame(f);
  detail::CacheLayout layout;
  layout.format = format_;
  layout.info = info_;
  layout.data_offset = data_offset_;
  layout.big_endian = format_ == PointCacheFormat::mdd;
  const std::size_t n = std::size_t{info_.points} * 3;
  const std::span<const std::byte> bytes(map_, map_size_);
  if (!layout.big_endian && std::endian::native == std::endian::little) {
    // In place: the data starts at byte 32 of a page-aligned mapping, so floats are aligned.
    const auto* values = reinterpret_cast<const float*>(map_ + data_offset_ + f * n * 4);
    detail::check_finite(values, layout, f, name_);
    return {values, info_.points, 3};
  }
  std::shared_ptr<float[]> buffer(new float[n]);
  detail::decode_frame(bytes, layout, f, buffer.get(), name_);
  const float* values = buffer.get();
  return {values, info_.points, 3, std::move(buffer)};
}

}  // namespace morphomap
