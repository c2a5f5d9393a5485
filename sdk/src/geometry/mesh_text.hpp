#pragma once
// Internal: what MorphoMap's own mesh readers (OBJ, OFF, PLY) share. A whole file read at once
// (size, then one read), words of a text line by line with the line number for messages, and
// numbers by std::from_chars that must fill their whole word.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>

#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap::geometry_detail {

/// A file's bytes, read with one read into memory that is not cleared first (a mesh file can be
/// hundreds of megabytes).
class MeshFileBytes {
 public:
  /// MeshImportError naming the file when it cannot be opened or read.
  explicit MeshFileBytes(const std::filesystem::path& file);
  std::string_view view() const { return {data_.get(), size_}; }

 private:
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
};

/// Whether `word` is a number of type T to its last character (a word of "" is not).
template <class T>
bool parse_whole_word(std::string_view word, T& value) {
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  return !word.empty() && ec == std::errc() && end == word.data() + word.size();
}

/// A count of decimal digits only (no sign); a count beyond 2^64 saturates (no file holds it).
inline bool parse_count_word(std::string_view word, std::uint64_t& value) {
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (word.empty() || end != word.data() + word.size()) return false;
  if (ec == std::errc::result_out_of_range) value = std::numeric_limits<std::uint64_t>::max();
  return ec == std::errc() || ec == std::errc::result_out_of_range;
}

/// A text's lines one at a time, cut into words at blanks (spaces, tabs), a '\r' before the '\n'
/// dropped and, when `hash_comments`, everything from a '#' on. fail() names source:line.
class MeshTextLines {
 public:
  MeshTextLines(std::string_view text, const std::string& source, bool hash_comments)
      : text_(text), source_(source), hash_comments_(hash_comments) {}

  /// Moves to the next line; false at the end of the text.
  bool next() {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    line_ = text_.substr(pos_, end - pos_);
    if (hash_comments_)
      if (const auto hash = line_.find('#'); hash != std::string_view::npos)
        line_ = line_.substr(0, hash);
    if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  /// The next word of the line ("" at its end).
  std::string_view word() {
    std::size_t b = 0;
    while (b < line_.size() && (line_[b] == ' ' || line_[b] == '\t')) ++b;
    std::size_t e = b;
    while (e < line_.size() && line_[e] != ' ' && line_[e] != '\t') ++e;
    const std::string_view w = line_.substr(b, e - b);
    line_ = line_.substr(e);
    return w;
  }
  /// The next word, on this line or a later one ("" at the end of the text).
  std::string_view word_across_lines() {
    for (;;) {
      const std::string_view w = word();
      if (!w.empty() || !next()) return w;
    }
  }
  /// Whether the rest of the line is blank.
  bool line_done() const { return line_.find_first_not_of(" \t") == std::string_view::npos; }
  /// The next word as a finite float (`what` names it in the message otherwise).
  float number(const char* what) {
    const std::string_view w = word();
    float v = 0.0f;
    if (!parse_whole_word(w, v) || !std::isfinite(v))
      fail("expected " + std::string(what) + " as a finite number, found '" + shown(w) + "'");
    return v;
  }
  /// The rest of the line without surrounding blanks (a material or group name).
  std::string_view rest() {
    std::string_view r = line_;
    while (!r.empty() && (r.front() == ' ' || r.front() == '\t')) r.remove_prefix(1);
    while (!r.empty() && (r.back() == ' ' || r.back() == '\t')) r.remove_suffix(1);
    line_ = {};
    return r;
  }
  /// The line number of the current line (1 for the first).
  std::size_t line_number() const { return number_; }
  /// The offset of the byte after the current line's '\n'.
  std::size_t next_offset() const { return std::min(pos_, text_.size()); }
  /// The bytes from the next word on, to the end of the text (a '\r' and a comment cut off the
  /// current line not counted).
  std::size_t bytes_left() const { return line_.size() + (text_.size() - next_offset()); }
  const std::string& source() const { return source_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw MeshImportError(source_ + ":" + std::to_string(number_) + ": " + what);
  }
  /// A word as a message quotes it: at most 40 characters.
  static std::string shown(std::string_view w) {
    return w.size() > 40 ? std::string(w.substr(0, 40)) + "..." : std::string(w);
  }

 private:
  std::string_view text_, line_;
  const std::string& source_;
  bool hash_comments_;
  std::size_t pos_ = 0, number_ = 0;
};

}  // namespace morphomap::geometry_detail
