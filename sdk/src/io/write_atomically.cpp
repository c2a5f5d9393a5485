#include "morphomap/io/write_atomically.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

namespace morphomap {
namespace fs = std::filesystem;

namespace {

std::string errno_text() {
  return std::strerror(errno);
}

// fsync by path: the writers below close their streams before, and OpenMesh's never gives one.
void sync_file(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw WriteError("cannot reopen " + file.string() + " to sync it: " + errno_text());
  const bool synced = ::fsync(fd) == 0;
  const std::string why = synced ? "" : errno_text();
  ::close(fd);
  if (!synced) throw WriteError("cannot flush " + file.string() + " to disk: " + why);
}

// The rename itself is durable only once the folder is synced; a file system that cannot sync a
// folder still has the data, so a failure here is not an error.
void sync_folder(const fs::path& file) {
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

fs::path temporary_beside(const fs::path& file) {
  static std::atomic<unsigned> counter{0};
  fs::path temporary = file;
  temporary.replace_filename(file.stem().string() + ".partial-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter++) + file.extension().string());
  return temporary;
}

void replace_with(const fs::path& temporary, const fs::path& file) {
  try {
    if (!fs::exists(temporary))
      throw WriteError("cannot write " + file.string() + ": the writer made no file");
    sync_file(temporary);
    std::error_code error;
    fs::rename(temporary, file, error);
    if (error)
      throw WriteError("cannot rename " + temporary.string() + " to " + file.string() + ": " +
                       error.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  sync_folder(file);
}

void write_atomically_via(const fs::path& file, const std::function<void(const fs::path&)>& write) {
  const fs::path temporary = temporary_beside(file);
  try {
    write(temporary);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  replace_with(temporary, file);
}

void write_atomically(const fs::path& file, const std::function<void(std::ostream&)>& body) {
  write_atomically_via(file, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw WriteError("cannot create " + temporary.string() + " to write " + file.string() +
                       ": check that the folder exists and is writable");
    body(out);
    out.close();
    if (!out) throw WriteError("writing " + file.string() + " failed (disk full?)");
  });
}

void write_atomically(const fs::path& file, std::string_view bytes) {
  write_atomically(file, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace morphomap
