// CSV motion: `frame,point,x[,y[,z]]`, one line per (frame, point), read in any order and checked
// to hold every pair exactly once; written frame-major in the shortest exact form of each float.
#include <charconv>
#include <cmath>
#include <limits>
#include <ostream>
#include <system_error>
#include <vector>

#include "cache_layout.hpp"
#include "morphomap/io/write_atomically.hpp"

namespace morphomap {

namespace {

constexpr std::string_view kRateKey = "frame_rate=";
constexpr std::string_view kStartKey = "start_time=";

class CsvReader {
 public:
  CsvReader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  AnimationFunctionsSet read() {
    MotionInfo info;
    std::string_view line;
    // Comments, ours carrying the frame rate and start time.
    while (next_line(line) && !line.empty() && line.front() == '#') {
      read_setting(line, kRateKey, info.frame_rate);
      read_setting(line, kStartKey, info.start_time);
    }
    if (line_start_ >= text_.size() && line.empty())
      fail(text_.size(), "the file ends before the header; expected `frame,point,x[,y[,z]]`");
    info.dimension = header_dimension(line);
    if (!(std::isfinite(info.frame_rate) && info.frame_rate > 0.0))
      fail(0, "the frame rate in the comment must be a positive number");

    std::vector<std::uint32_t> frame_of, point_of;
    std::vector<float> values;
    std::vector<std::uint64_t> line_offset;
    std::uint32_t frames = 0, points = 0;
    while (next_line(line)) {
      if (line.empty()) continue;
      const std::uint64_t at = line_start_;
      std::size_t pos = 0;
      const auto f = index(line, pos, at, "a frame index");
      const auto p = index(line, pos, at, "a point index");
      for (std::uint32_t c = 0; c < info.dimension; ++c) {
        float v = 0.0f;
        const auto from = line.data() + pos;
        const auto [ptr, ec] = std::from_chars(from, line.data() + line.size(), v);
        if (ec != std::errc{})
          fail(at + pos, "frame " + std::to_string(f) + ", point " + std::to_string(p) +
                             ": expected a number for " + "xyz"[c]);
        if (!std::isfinite(v))
          fail(at + pos, "frame " + std::to_string(f) + ", point " + std::to_string(p) + ": " +
                             "xyz"[c] + " is " + (std::isnan(v) ? "NaN" : "infinite") +
                             "; expected a finite number");
        pos = static_cast<std::size_t>(ptr - line.data());
        values.push_back(v);
        if (c + 1 < info.dimension) comma(line, pos, at);
      }
      if (pos != line.size())
        fail(at + pos, "expected the end of the line after " + std::to_string(info.dimension) +
                           " coordinates");
      frame_of.push_back(f);
      point_of.push_back(p);
      line_offset.push_back(at);
      frames = std::max(frames, f + 1);
      points = std::max(points, p + 1);
    }
    if (std::uint64_t{frames} * points != frame_of.size())
      fail(text_.size(), std::to_string(frame_of.size()) + " rows for frames 0.." +
                             std::to_string(frames == 0 ? 0 : frames - 1) + " and points 0.." +
                             std::to_string(points == 0 ? 0 : points - 1) +
                             "; expected one row per frame and point (" +
                             std::to_string(std::uint64_t{frames} * points) + ")");
    info.frames = frames;
    info.points = points;
    AnimationFunctionsSet afs(info);
    std::vector<std::uint8_t> seen(std::size_t{frames} * points, 0);
    auto data = afs.data();
    for (std::size_t r = 0; r < frame_of.size(); ++r) {
      const std::size_t slot = std::size_t{frame_of[r]} * points + point_of[r];
      if (seen[slot])
        fail(line_offset[r], "frame " + std::to_string(frame_of[r]) + ", point " +
                                 std::to_string(point_of[r]) + " appears a second time");
      seen[slot] = 1;
      for (std::uint32_t c = 0; c < info.dimension; ++c)
        data[slot * info.dimension + c] = values[r * info.dimension + c];
    }
    return afs;
  }

 private:
  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
    throw MotionFormatError(source_ + ": byte " + std::to_string(at) + ": " + what, at);
  }

  // The next line without its end ("\n" or "\r\n"); false at the end of the text.
  bool next_line(std::string_view& line) {
    if (next_ >= text_.size()) {
      line = {};
      line_start_ = text_.size();
      return false;
    }
    line_start_ = next_;
    auto end = text_.find('\n', next_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(next_, end - next_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    next_ = end + 1;
    return true;
  }

  void read_setting(std::string_view line, std::string_view key, double& value) const {
    const auto k = line.find(key);
    if (k == std::string_view::npos) return;
    const auto from = line.data() + k + key.size();
    const auto [ptr, ec] = std::from_chars(from, line.data() + line.size(), value);
    if (ec != std::errc{} || !std::isfinite(value))
      fail(line_start_ + k + key.size(), "expected a finite number after " + std::string(key));
  }

  std::uint32_t header_dimension(std::string_view line) const {
    if (line == "frame,point,x") return 1;
    if (line == "frame,point,x,y") return 2;
    if (line == "frame,point,x,y,z") return 3;
    fail(line_start_,
         "expected the header `frame,point,x`, `frame,point,x,y` or "
         "`frame,point,x,y,z`, found `" +
             std::string(line.substr(0, 60)) + "`");
  }

  std::uint32_t index(std::string_view line, std::size_t& pos, std::uint64_t at,
                      const char* what) const {
    std::uint32_t v = 0;
    const auto [ptr, ec] = std::from_chars(line.data() + pos, line.data() + line.size(), v);
    if (ec != std::errc{}) fail(at + pos, std::string("expected ") + what);
    // The counts are the largest index + 1, and a count is 32 bits: the top index has no count.
    if (v == std::numeric_limits<std::uint32_t>::max())
      fail(at + pos, std::string(what) + " of " + std::to_string(v) +
                         " is too large; expected at most " + std::to_string(v - 1));
    pos = static_cast<std::size_t>(ptr - line.data());
    comma(line, pos, at);
    return v;
  }

  void comma(std::string_view line, std::size_t& pos, std::uint64_t at) const {
    if (pos >= line.size() || line[pos] != ',') fail(at + pos, "expected ','");
    ++pos;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t next_ = 0;
  std::uint64_t line_start_ = 0;
};

template <class T>
void put_number(std::ostream& out, T v) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.write(buffer, ptr - buffer);
}

}  // namespace

AnimationFunctionsSet read_csv(std::string_view text, const std::string& source) {
  return CsvReader(text, source).read();
}

void write_csv(const MotionSource& motion, const std::filesystem::path& file) {
  const auto& info = motion.info();
  write_atomically(file, [&](std::ostream& out) {
    out << "# morphomap motion: " << kRateKey;
    put_number(out, info.frame_rate);
    out << ' ' << kStartKey;
    put_number(out, info.start_time);
    out << "\nframe,point,x" << (info.dimension >= 2 ? ",y" : "")
        << (info.dimension >= 3 ? ",z" : "") << '\n';
    for (std::uint32_t f = 0; f < info.frames; ++f) {
      const auto frame = motion.frame(f);
      detail::check_writable(frame, f, file);
      const auto raw = frame.raw();
      for (std::uint32_t p = 0; p < info.points; ++p) {
        out << f << ',' << p;
        for (std::uint32_t c = 0; c < info.dimension; ++c) {
          out << ',';
          put_number(out, raw[std::size_t{p} * info.dimension + c]);
        }
        out << '\n';
      }
    }
  });
}

}  // namespace morphomap
