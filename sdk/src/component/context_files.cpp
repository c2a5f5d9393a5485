#include <filesystem>
#include <string_view>

#include "morphomap/component/component.hpp"
#include "morphomap/io/background_writer.hpp"
#include "morphomap/io/write_atomically.hpp"

namespace morphomap {

void Context::write_file(const std::filesystem::path& file, std::string_view bytes) {
  if (state_.writer)
    state_.writer->write(file, bytes, state_.frame.current, instance_);
  else
    write_atomically(file, bytes);
}

}  // namespace morphomap
