// The studio's message handler: a session on tests/fuzz/small_model.json (copied, since save
// writes it) takes each line of the input as one text message from a page, then runs a few of
// the slices they asked for. handle() never throws; everything the session sends is a server
// message of the protocol's schema.
#include <filesystem>
#include <string_view>

#include "fuzz_target.hpp"
#include "host_fixture.hpp"
#include "studio/studio_protocol.hpp"
#include "studio/studio_session.hpp"

namespace morphomap::fuzz {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A slice is one frame of the small model, or one component of it.
constexpr int kSlicesPerInput = 24;

/// A page that checks what it receives.
struct CheckingPage final : host::studio::StudioOutput {
  bool refused = false;  // the session answered an error
  void text(std::string message) override {
    const json m = json::parse(message);  // a parse error here is itself a finding
    const std::string why = host::studio::check_server_message(m);
    require(why.empty(), "the session sent a message outside the protocol: " + why + "\n" +
                             message.substr(0, 2000));
    if (m.value("type", "") == "error") refused = true;
  }
  void binary(std::shared_ptr<const std::string> bytes, host::studio::FrameContent) override {
    require(bytes && !bytes->empty(), "an empty geometry message");
  }
};

/// A fresh folder with the small model in it, for one input.
fs::path fresh_model() {
  const fs::path dir = scratch_dir() / "studio";
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  fs::copy_file(small_model_file(), dir / "model.json");
  return dir / "model.json";
}

/// Edits, parameter changes and reloads may ask for any model the schema allows (a grid of
/// 100000 x 100000 quads): loading it is checked, running it is not what this target is for.
bool may_change_the_model(std::string_view input) {
  for (const char* type : {"\"edit\"", "\"set_param\"", "\"reload\"", "\"save\""})
    if (input.find(type) != std::string_view::npos) return true;
  return false;
}

MORPHOMAP_FUZZ_TARGET(studio, [](Bytes bytes) {
  const std::string input = as_text(bytes);
  const fs::path model = fresh_model();
  host::studio::StudioSession session(core_packs(), {model, model.parent_path() / "out"});
  CheckingPage page;
  session.attach(page);
  std::size_t start = 0;
  while (start <= input.size()) {
    const std::size_t end = std::min(input.find('\n', start), input.size());
    session.handle(page, std::string_view(input).substr(start, end - start));
    start = end + 1;
  }
  if (!may_change_the_model(input))
    for (int i = 0; i < kSlicesPerInput && session.tick(); ++i) {
    }
  session.poll_file();
  session.detach(page);
  return page.refused ? Verdict::refused : Verdict::accepted;
});

}  // namespace
}  // namespace morphomap::fuzz
