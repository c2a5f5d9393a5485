#include "morphomap/io/file_sink.hpp"

#include "morphomap/io/write_atomically.hpp"

namespace morphomap {

void write_to(const FileSink& sink, const std::filesystem::path& file, std::string_view bytes) {
  if (sink)
    sink(file, bytes);
  else
    write_atomically(file, bytes);
}

}  // namespace morphomap
