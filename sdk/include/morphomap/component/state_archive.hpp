#pragma once
// A small binary archive for checkpoints: what a component keeps between frames (its save_state
// and load_state), outlet values and the clusters are written with StateWriter and read back with
// StateReader. The bytes are the host's native layout (little-endian on every supported
// platform): a checkpoint resumes a run on the machine kind that wrote it, it is not an exchange
// format (save_gmap is). See docs/design/0007-checkpoint-and-resume.md.
//
// What can be written: arithmetic types, enums, trivially copyable structs (glm vectors,
// PointPair, ClusterPair, Dart), std::string, and std::vector / std::deque of any of these
// (nested too). Containers are a u64 count followed by their elements.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "morphomap/topology/serialize.hpp"

namespace morphomap {

namespace archive_detail {
template <class T>
struct is_sequence : std::false_type {};
template <class T, class A>
struct is_sequence<std::vector<T, A>> : std::true_type {};
template <class T, class A>
struct is_sequence<std::deque<T, A>> : std::true_type {};
}  // namespace archive_detail

class StateWriter {
 public:
  template <class T>
  void write(const T& value) {
    if constexpr (std::is_same_v<T, std::string>) {
      write(static_cast<std::uint64_t>(value.size()));
      bytes_.append(value);
    } else if constexpr (archive_detail::is_sequence<T>::value) {
      write(static_cast<std::uint64_t>(value.size()));
      using Element = typename T::value_type;
      if constexpr (std::is_same_v<T, std::vector<Element>> &&
                    std::is_trivially_copyable_v<Element> && !std::is_same_v<Element, bool>) {
        append(value.data(), value.size() * sizeof(Element));
      } else {
        for (const auto& element : value) write(static_cast<const Element&>(element));
      }
    } else {
      static_assert(
          std::is_trivially_copyable_v<T>,
          "StateWriter::write: a component's state must be made of numbers, trivially copyable "
          "structs, strings and vectors or deques of those; write the parts of anything else");
      append(&value, sizeof(T));
    }
  }
  /// Writes `bytes` as one length-prefixed block (a nested archive, a saved map).
  void write_block(std::string_view bytes) {
    write(static_cast<std::uint64_t>(bytes.size()));
    bytes_.append(bytes);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  std::string bytes_;
};

/// Reads what a StateWriter wrote, in the same order. Every read is checked against the end of
/// the input: a truncated or mismatched archive throws SerializationError with the byte offset.
class StateReader {
 public:
  StateReader(std::span<const std::byte> bytes, std::string source)
      : bytes_(bytes), source_(std::move(source)) {}
  explicit StateReader(std::string_view bytes, std::string source = "<archive>")
      : StateReader(std::as_bytes(std::span<const char>(bytes.data(), bytes.size())),
                    std::move(source)) {}

  template <class T>
  void read(T& value) {
    if constexpr (std::is_same_v<T, std::string>) {
      const std::size_t size = read_count(1);
      value.assign(reinterpret_cast<const char*>(take(size)), size);
    } else if constexpr (archive_detail::is_sequence<T>::value) {
      using Element = typename T::value_type;
      const std::size_t size =
          read_count(std::is_trivially_copyable_v<Element> ? sizeof(Element) : 1);
      value.clear();
      if constexpr (std::is_same_v<T, std::vector<Element>> &&
                    std::is_trivially_copyable_v<Element> && !std::is_same_v<Element, bool>) {
        value.resize(size);
        if (size) std::memcpy(value.data(), take(size * sizeof(Element)), size * sizeof(Element));
      } else {
        for (std::size_t i = 0; i < size; ++i) {
          Element element{};
          read(element);
          value.push_back(std::move(element));
        }
      }
    } else if constexpr (std::is_same_v<T, bool>) {
      // A bool is one byte, 0 or 1: any other byte copied into a bool is undefined behaviour.
      const std::uint8_t byte = read<std::uint8_t>();
      if (byte > 1)
        throw SerializationError(source_ + ": byte " + std::to_string(offset_ - 1) + " is " +
                                     std::to_string(byte) +
                                     ", expected a bool (0 or 1): a corrupt or foreign file",
                                 offset_ - 1);
      value = byte == 1;
    } else {
      static_assert(std::is_trivially_copyable_v<T>, "StateReader::read: see StateWriter::write");
      std::memcpy(&value, take(sizeof(T)), sizeof(T));
    }
  }
  template <class T>
  T read() {
    T value{};
    read(value);
    return value;
  }
  /// A block written by write_block.
  std::span<const std::byte> read_block() {
    const std::size_t size = read_count(1);
    const std::byte* start = take(size);
    return {start, size};
  }
  bool at_end() const { return offset_ == bytes_.size(); }
  std::size_t size() const { return bytes_.size(); }
  std::size_t offset() const { return offset_; }
  const std::string& source() const { return source_; }

 private:
  /// A count of elements of at least `element_size` bytes each: refused when the rest is too short.
  std::size_t read_count(std::size_t element_size) {
    const auto count = read<std::uint64_t>();
    if (count > (bytes_.size() - offset_) / element_size)
      throw SerializationError(source_ + ": a count of " + std::to_string(count) + " at byte " +
                                   std::to_string(offset_ - 8) + " runs past the end (" +
                                   std::to_string(bytes_.size() - offset_) +
                                   " bytes left): a truncated or foreign file",
                               offset_ - 8);
    return static_cast<std::size_t>(count);
  }
  const std::byte* take(std::size_t size) {
    if (size > bytes_.size() - offset_)
      throw SerializationError(source_ + ": expected " + std::to_string(size) +
                                   " more bytes at byte " + std::to_string(offset_) +
                                   ", the input has " + std::to_string(bytes_.size() - offset_) +
                                   ": a truncated or foreign file",
                               offset_);
    const std::byte* start = bytes_.data() + offset_;
    offset_ += size;
    return start;
  }

  std::span<const std::byte> bytes_;
  std::string source_;
  std::size_t offset_ = 0;
};

}  // namespace morphomap
