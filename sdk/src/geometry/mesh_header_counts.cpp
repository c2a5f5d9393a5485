#include "mesh_header_counts.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "morphomap/geometry/polygon_soup.hpp"
#include "openmesh_io.hpp"
#include "ply_lists.hpp"

namespace morphomap::geometry_detail {

namespace {

// A header is short; a PLY's comments are not worth reading past this.
constexpr std::size_t kHeaderBytes = 1 << 16;

struct Claim {
  std::string element;
  unsigned long long count = 0;
};

bool all_digits(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// A count in decimal; one of more than 18 digits saturates (no file is that large).
unsigned long long count_of(const std::string& digits) {
  return digits.size() > 18 ? 1ull << 62 : std::stoull(digits);
}

std::string head_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(kHeaderBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

/// ASCII OFF: the keyword ([ST][C][N][4][n]OFF), n's dimension, then the vertex and face counts,
/// comment lines (#) skipped. Binary OFF holds its counts in binary: nothing read here. A header
/// that names OFF but whose keyword or counts cannot be read is refused here: OpenMesh's reader
/// goes on from such a header with counts it never read (and ran out of memory on one, found by
/// fuzzing).
std::vector<Claim> off_claims(const std::string& head, const std::string& name) {
  std::istringstream in(head);
  std::string keyword;
  if (!(in >> keyword) || keyword.find("OFF") == std::string::npos ||
      head.find("BINARY") != std::string::npos)
    return {};
  static const std::regex kKeyword("(ST)?C?N?4?n?OFF");
  auto refuse = [&](const std::string& what) {
    throw MeshImportError(name + ": not an OFF header: " + what);
  };
  if (!std::regex_match(keyword, kKeyword))
    refuse("expected the keyword [ST][C][N][4][n]OFF, found '" + keyword.substr(0, 40) + "'");
  std::vector<unsigned long long> numbers;
  const std::size_t wanted = keyword.find('n') != std::string::npos ? 3 : 2;
  for (std::string token; numbers.size() < wanted && in >> token;) {
    if (token[0] == '#') {
      std::getline(in, token);
      continue;
    }
    if (!all_digits(token))
      refuse("expected " + std::string(wanted == 3 ? "the dimension, then " : "") +
             "the vertex and face counts after " + keyword + ", found '" + token.substr(0, 40) +
             "'");
    numbers.push_back(count_of(token));
  }
  if (numbers.size() < wanted)
    refuse("the vertex and face counts after " + keyword + " are missing");
  return {{"vertices", numbers[wanted - 2]}, {"faces", numbers[wanted - 1]}};
}

/// PLY: every `element NAME COUNT` line of the header.
[[noreturn]] void refuse_ply(const std::string& name, std::size_t line, const std::string& what) {
  throw MeshImportError(name + ": PLY header line " + std::to_string(line) + ": " + what);
}

/// The header is checked line by line against the format's keywords, and must end (end_header)
/// within its first 64 KiB: OpenMesh's reader spent over 10 s on a 208-byte file without one
/// (found by fuzzing).
std::vector<Claim> ply_claims(const std::string& head, const std::string& name) {
  std::istringstream in(head);
  std::vector<Claim> claims;
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word.empty()) continue;  // not in the format, but harmless
    if (number == 1) {
      if (word != "ply") refuse_ply(name, 1, "expected 'ply', found '" + line.substr(0, 40) + "'");
      continue;
    }
    if (word == "end_header") return claims;
    if (word == "element") {
      std::string element, count;
      if (!(words >> element >> count) || !all_digits(count))
        refuse_ply(name, number,
                   "expected 'element NAME COUNT', found '" + line.substr(0, 60) + "'");
      claims.push_back({element, count_of(count)});
    } else if (word != "format" && word != "property" && word != "comment" && word != "obj_info") {
      refuse_ply(name, number,
                 "'" + word.substr(0, 40) +
                     "' is not a header keyword (format, element, property, comment, "
                     "obj_info, end_header)");
    }
  }
  refuse_ply(name, number,
             "the header has no end_header line in the file's first " +
                 std::to_string(kHeaderBytes) + " bytes");
}

std::uint64_t file_size_or_zero(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  return ec ? 0 : size;
}

}  // namespace

void check_header_counts(const std::filesystem::path& file) {
  const std::string ext = lower_extension(file);
  if (ext != ".off" && ext != ".ply") return;
  const auto size = file_size_or_zero(file);  // 0 when unreadable: OpenMesh says why
  const std::string head = head_of(file);
  const auto claims =
      ext == ".off" ? off_claims(head, file.string()) : ply_claims(head, file.string());
  unsigned long long total = 0;  // of counts each at most 2^62: no overflow
  for (const auto& c : claims) {
    total += c.count;
    if (total > size)
      throw MeshImportError(file.string() + ": the header claims " + std::to_string(c.count) + " " +
                            c.element + ", more elements than the file's " + std::to_string(size) +
                            " bytes can hold (one byte each at least): a broken or hostile header");
  }
  if (ext == ".ply") check_ply_lists(file);
}

}  // namespace morphomap::geometry_detail
