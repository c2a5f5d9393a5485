#pragma once
// Shared by the studio tests: every server message checked against the protocol's schema (read
// from host/studio/protocol.schema.json here, not the copy compiled into the server), a page
// that records what it receives, and a decoder of the binary geometry frame.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "morphomap/host/pack_registry.hpp"
#include "studio/studio_session.hpp"

namespace morphomap::host::studio::test {

namespace fs = std::filesystem;
using nlohmann::json;

/// The schema's #/definitions/server_message, compiled once.
class ServerMessageSchema {
 public:
  ServerMessageSchema() {
    std::ifstream in(MORPHOMAP_TEST_PROTOCOL_SCHEMA);
    document_ = json::parse(in);
    document_.erase("oneOf");
    document_.erase("$id");
    document_["$ref"] = "#/definitions/server_message";
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(document_);
    parser.populateSchema(adapter, schema_);
  }
  /// Empty when valid; else valijson's errors.
  std::string check(const json& message) const {
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(message);
    if (validator.validate(schema_, target, &results)) return {};
    std::string out;
    for (const auto& e : results) {
      for (const auto& c : e.context) out += c;
      out += ": " + e.description + "\n";
    }
    return out;
  }

 private:
  json document_;
  valijson::Schema schema_;
};

inline const ServerMessageSchema& server_schema() {
  static const ServerMessageSchema schema;
  return schema;
}

/// One binary geometry message, decoded by the layout of docs/design/0016-studio.md.
struct GeometryFrame {
  std::uint32_t magic = 0, flags = 0;
  std::int64_t frame = 0;
  std::uint32_t V = 0, F = 0, C = 0, P = 0, H = 0, revision = 0;
  std::vector<float> positions, points;
  std::vector<std::uint32_t> offsets, corners, cluster, piece, highlight;
  std::uint32_t patch_base = 0;
  std::vector<std::uint32_t> patch;  // (corner, vertex) pairs, flattened
  bool length_matches = false;       // the message is exactly as long as its counts say
};

inline GeometryFrame decode_frame(const std::string& bytes) {
  GeometryFrame g;
  if (bytes.size() < 40) return g;
  std::size_t at = 0;
  auto take = [&](auto& value) {
    if (at + sizeof value > bytes.size()) return;
    std::memcpy(&value, bytes.data() + at, sizeof value);
    at += sizeof value;
  };
  auto take_array = [&](auto& vec, std::size_t n) {
    using T = typename std::decay_t<decltype(vec)>::value_type;
    if (at + n * sizeof(T) > bytes.size()) {
      at = bytes.size() + 1;  // too short
      return;
    }
    vec.resize(n);
    if (n) std::memcpy(vec.data(), bytes.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  };
  take(g.magic);
  take(g.flags);
  take(g.frame);
  for (std::uint32_t* n : {&g.V, &g.F, &g.C, &g.P, &g.H, &g.revision}) take(*n);
  take_array(g.positions, 3 * std::size_t{g.V});
  if (g.flags & 1) {
    take_array(g.offsets, g.F + 1);
    take_array(g.corners, g.C);
  }
  if (g.flags & 16) {
    take(g.patch_base);
    take_array(g.patch, 2 * std::size_t{g.C});
  }
  if (g.flags & 2) {
    take_array(g.cluster, g.F);
    take_array(g.piece, g.F);
  }
  if (g.flags & 4) take_array(g.points, 3 * std::size_t{g.P});
  if (g.flags & 8) take_array(g.highlight, g.H);
  g.length_matches = at == bytes.size();
  return g;
}

/// A page without a socket: records every message; checks each text one against the schema.
class RecordingPage : public StudioOutput {
 public:
  void text(std::string text) override {
    json m = json::parse(text);
    EXPECT_EQ(server_schema().check(m), "")
        << "not a valid server message: " << text.substr(0, 800);
    messages.push_back(std::move(m));
  }
  void binary(std::shared_ptr<const std::string> bytes, FrameContent content) override {
    frames.push_back(*bytes);
    contents.push_back(content);
  }

  std::vector<json> of_type(const std::string& type) const {
    std::vector<json> out;
    for (const auto& m : messages)
      if (m["type"] == type) out.push_back(m);
    return out;
  }
  json last(const std::string& type) const {
    for (auto it = messages.rbegin(); it != messages.rend(); ++it)
      if ((*it)["type"] == type) return *it;
    return json();
  }
  void clear() {
    messages.clear();
    frames.clear();
    contents.clear();
  }

  std::vector<json> messages;
  std::vector<std::string> frames;
  std::vector<FrameContent> contents;
};

/// What a page holds after the frames it took: the connectivity (full ones replace it, corner
/// patches set corners) and the colours. apply() returns what was wrong with a frame, or "".
struct PageGeometry {
  std::uint32_t revision = ~std::uint32_t{0};
  std::vector<std::uint32_t> offsets, corners, piece;
  bool has_faces = false;

  std::string apply(const GeometryFrame& g) {
    if ((g.flags & 1) && (g.flags & 16)) return "a full connectivity and a patch in one frame";
    if (g.flags & 1) {
      offsets = g.offsets;
      corners = g.corners;
      has_faces = true;
    } else if (g.flags & 16) {
      if (!has_faces) return "a patch for a page without connectivity";
      if (revision < g.patch_base || revision == ~std::uint32_t{0})
        return "a patch from revision " + std::to_string(g.patch_base) + " for a page at " +
               std::to_string(revision);
      for (std::size_t k = 0; k + 1 < g.patch.size(); k += 2) {
        if (g.patch[k] >= corners.size()) return "a patch past the corners";
        corners[g.patch[k]] = g.patch[k + 1];
      }
    } else if (has_faces && g.revision != revision) {
      return "the revision changed without connectivity";
    }
    if (g.flags & 2) piece = g.piece;
    revision = g.revision;
    return "";
  }
};

inline PackRegistry& studio_packs() {
  static PackRegistry registry = [] {
    PackRegistry r;
    r.add_directory(MORPHOMAP_TEST_PACK_DIR);
    r.add_directory(MORPHOMAP_TEST_TEST_PACK_DIR);
    return r;
  }();
  return registry;
}

/// A fresh folder with the fabric example's model and scene (tests write beside the model).
inline fs::path fabric_copy(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("morphomap_studio_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"model.json", "scene.json"})
    fs::copy_file(fs::path(MORPHOMAP_TEST_FABRIC_DIR) / f, dir / f);
  return dir;
}

inline std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace morphomap::host::studio::test
