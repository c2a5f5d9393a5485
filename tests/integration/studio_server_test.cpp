// The studio's server over a real socket on 127.0.0.1 (a free port): the token on HTTP and on
// the WebSocket upgrade, the endpoints, and a page's session through Beast's client. The server
// runs on its own thread and is stopped by the fixture, also when a test fails.

#include <sys/socket.h>
#include <sys/time.h>

#include <chrono>
#include <iostream>
#include <thread>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "morphomap/host/engine.hpp"
#include "spec_json.hpp"
#include "studio/outgoing_queue.hpp"
#include "studio/studio_server.hpp"
#include "studio_test_support.hpp"

namespace morphomap::host::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using test::decode_frame;
using test::file_text;

constexpr const char* kToken = "0123456789abcdef0123456789abcdef";

// A blocking read that never returns would hang the suite: every client socket gives up.
void give_up_after(tcp::socket& socket, int seconds) {
  timeval tv{seconds, 0};
  ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
}

class StudioServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fabric_copy(::testing::UnitTest::GetInstance()->current_test_info()->name());
    session_ = std::make_unique<StudioSession>(test::studio_packs(),
                                               StudioOptions{dir_ / "model.json", dir_ / "out"});
    server_ = std::make_unique<StudioServer>(
        io_, *session_, ServerOptions{"127.0.0.1", 0, kToken, dir_ / "assets"});
    server_->start();
    thread_ = std::thread([this] { io_.run(); });
  }
  void TearDown() override {
    net::post(io_, [this] {
      server_->stop();
      io_.stop();
    });
    thread_.join();
    server_.reset();
  }

  beast::http::response<beast::http::string_body> get(
      const std::string& target, beast::http::verb verb = beast::http::verb::get,
      const std::string& header_token = {}, bool upgrade = false) {
    net::io_context io;
    tcp::socket socket(io);
    socket.connect({net::ip::make_address("127.0.0.1"), server_->port()});
    give_up_after(socket, 20);
    beast::http::request<beast::http::string_body> request{verb, target, 11};
    request.set(beast::http::field::host, "127.0.0.1");
    if (!header_token.empty()) request.set("X-MorphoMap-Token", header_token);
    if (upgrade) {  // a WebSocket handshake, written out to read the refusal's status
      request.set(beast::http::field::connection, "Upgrade");
      request.set(beast::http::field::upgrade, "websocket");
      request.set(beast::http::field::sec_websocket_version, "13");
      request.set(beast::http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
    }
    request.prepare_payload();
    beast::http::write(socket, request);
    beast::flat_buffer buffer;
    beast::http::response<beast::http::string_body> response;
    beast::http::read(socket, buffer, response);
    return response;
  }

  fs::path dir_;
  std::unique_ptr<StudioSession> session_;  // outlives the io_context and its connections
  net::io_context io_;
  std::unique_ptr<StudioServer> server_;
  std::thread thread_;
};

TEST_F(StudioServerTest, HttpNeedsTheToken) {
  namespace http = beast::http;
  EXPECT_EQ(get("/api/session").result(), http::status::forbidden);
  EXPECT_EQ(get("/api/session?token=wrong").result(), http::status::forbidden);
  EXPECT_EQ(get("/").result(), http::status::forbidden);
  EXPECT_EQ(get("/api/session", http::verb::get, "wrong").result(), http::status::forbidden);

  const auto session = get(std::string("/api/session?token=") + kToken);
  ASSERT_EQ(session.result(), http::status::ok);
  const json s = json::parse(session.body());
  EXPECT_EQ(s["model_file"], (dir_ / "model.json").string());
  EXPECT_EQ(s["text"], file_text(dir_ / "model.json"));
  EXPECT_TRUE(s["valid"].get<bool>());
  EXPECT_EQ(get("/api/session", http::verb::get, kToken).result(), http::status::ok);
}

TEST_F(StudioServerTest, Endpoints) {
  namespace http = beast::http;
  const std::string t = std::string("?token=") + kToken;
  const auto components = get("/api/components" + t);
  ASSERT_EQ(components.result(), http::status::ok);
  EXPECT_EQ(json::parse(components.body()),
            json::parse(all_specs_json(test::studio_packs()).dump()))
      << "what morphomap components --json prints";
  const auto protocol = get("/api/schema/protocol" + t);
  EXPECT_EQ(json::parse(protocol.body()), json::parse(file_text(MORPHOMAP_TEST_PROTOCOL_SCHEMA)));
  EXPECT_EQ(json::parse(get("/api/schema/model" + t).body())["$schema"],
            "http://json-schema.org/draft-07/schema#");
  const auto missing = get("/api/nothing" + t);
  EXPECT_EQ(missing.result(), http::status::not_found);
  EXPECT_TRUE(json::parse(missing.body()).contains("error"));
  EXPECT_EQ(get("/api/session" + t, http::verb::post).result(), http::status::method_not_allowed);

  // no front end built: the page says so; the API above still works
  const auto page = get("/" + t);
  EXPECT_EQ(page.result(), http::status::internal_server_error);
  EXPECT_NE(page.body().find("not built"), std::string::npos);

  fs::create_directories(dir_ / "assets" / "assets");
  std::ofstream(dir_ / "assets" / "index.html") << "<!doctype html><title>studio</title>";
  std::ofstream(dir_ / "assets" / "assets" / "app.js") << "console.log(1);";
  const auto index = get("/" + t);
  EXPECT_EQ(index.result(), http::status::ok);
  EXPECT_EQ(index[http::field::content_type], "text/html; charset=utf-8");
  const auto script = get("/assets/app.js" + t);
  EXPECT_EQ(script.result(), http::status::ok);
  EXPECT_EQ(script.body(), "console.log(1);");
  EXPECT_EQ(script[http::field::content_type], "text/javascript; charset=utf-8");
  // outside the assets folder: the model beside it is not served, however it is spelled
  EXPECT_EQ(get("/../model.json" + t).result(), http::status::not_found);
  EXPECT_EQ(get("/%2e%2e/model.json" + t).result(), http::status::not_found);
  EXPECT_EQ(get("/assets/..%2F..%2Fmodel.json" + t).result(), http::status::not_found);
}

class WsClient {
 public:
  explicit WsClient(unsigned short port) : ws_(io_) {
    ws_.next_layer().connect({net::ip::make_address("127.0.0.1"), port});
    give_up_after(ws_.next_layer(), 60);
    ws_.read_message_max(std::size_t{1} << 30);  // a million vertices' faces: ~40 MB
  }
  /// 101 when the upgrade was accepted, 0 when refused.
  unsigned handshake(const std::string& target) {
    beast::error_code ec;
    ws_.handshake("127.0.0.1", target, ec);
    return ec ? 0u : 101u;
  }
  void send_text(const std::string& text) {
    ws_.text(true);
    ws_.write(net::buffer(text));
  }
  void send_binary(const std::string& bytes) {
    ws_.binary(true);
    ws_.write(net::buffer(bytes));
  }
  /// The next text message (binary ones met on the way are kept in `frames`), schema-checked.
  json next() {
    for (;;) {
      buffer_.consume(buffer_.size());  // one buffer for every message: no regrowth per frame
      ws_.read(buffer_);
      const auto data = buffer_.data();
      if (!ws_.got_text()) {
        frames.emplace_back(static_cast<const char*>(data.data()), data.size());
        continue;
      }
      const std::string_view text(static_cast<const char*>(data.data()), data.size());
      json m = json::parse(text);
      EXPECT_EQ(test::server_schema().check(m), "") << text.substr(0, 800);
      return m;
    }
  }
  json until(const std::string& type) {
    for (int i = 0; i < 10000; ++i)
      if (json m = next(); m["type"] == type) return m;
    ADD_FAILURE() << "no " << type;
    return json();
  }
  void close() { ws_.close(websocket::close_code::normal); }

  std::vector<std::string> frames;

 private:
  net::io_context io_;
  websocket::stream<tcp::socket> ws_;
  beast::flat_buffer buffer_;
};

TEST_F(StudioServerTest, WebSocketUpgradeNeedsTheToken) {
  namespace http = beast::http;
  EXPECT_EQ(get("/ws", http::verb::get, {}, true).result(), http::status::forbidden);
  EXPECT_EQ(get("/ws?token=nope", http::verb::get, {}, true).result(), http::status::forbidden);
  EXPECT_EQ(get("/ws", http::verb::get, "nope", true).result(), http::status::forbidden);
  EXPECT_EQ(WsClient(server_->port()).handshake("/ws?token=nope"), 0u) << "Beast's client refused";
  EXPECT_EQ(WsClient(server_->port()).handshake(std::string("/ws?token=") + kToken), 101u);
  EXPECT_EQ(get("/ws", http::verb::get, kToken, true).result(), http::status::switching_protocols)
      << "the header token is accepted too";
}

TEST_F(StudioServerTest, APageSession) {
  WsClient page(server_->port());
  ASSERT_EQ(page.handshake(std::string("/ws?token=") + kToken), 101u);
  EXPECT_EQ(page.next()["type"], "hello");
  EXPECT_EQ(page.next()["type"], "model");
  EXPECT_EQ(page.next()["type"], "state");

  page.send_text("{\"type\": ");
  EXPECT_EQ(page.next()["type"], "error");
  page.send_text(R"({"type": "step", "granularity": "sideways", "id": 2})");
  json error = page.next();
  EXPECT_EQ(error["type"], "error");
  EXPECT_EQ(error["id"], 2);
  page.send_text(R"({"type": "teleport"})");
  EXPECT_EQ(page.next()["type"], "error");
  page.send_binary(std::string("\x01\x02\x03", 3));
  EXPECT_EQ(page.next()["type"], "error");
  page.send_text(R"({"type": "ping", "id": 11})");
  EXPECT_EQ(page.next(), json({{"type", "reply"}, {"id", 11}})) << "still answering";

  page.send_text(R"({"type": "step", "granularity": "frame", "count": 2, "id": 12})");
  const json first = page.until("frame_done");
  EXPECT_EQ(first["frame"], 0);
  const json second = page.until("frame_done");
  EXPECT_EQ(second["frame"], 1);
  EXPECT_EQ(page.until("reply")["id"], 12);
  ASSERT_EQ(page.frames.size(), 2u) << "each frame's geometry follows its frame_done";
  const auto g0 = decode_frame(page.frames[0]);
  const auto g1 = decode_frame(page.frames[1]);
  EXPECT_EQ(g0.magic, 0x314D4D46u);
  EXPECT_TRUE(g0.length_matches);
  EXPECT_TRUE(g1.length_matches);
  EXPECT_EQ(g0.frame, 0);
  EXPECT_EQ(g1.frame, 1);
  EXPECT_TRUE(g0.flags & 1) << "a page's first frame carries the faces";
  EXPECT_EQ(g0.V, g1.V);
  EXPECT_GT(g0.F, 0u);
  page.close();
}

// A server of its own, stopped when it goes out of scope (also when a test fails).
struct RunningServer {
  RunningServer(const fs::path& model, const fs::path& out)
      : session(std::make_unique<StudioSession>(test::studio_packs(), StudioOptions{model, out})),
        server(std::make_unique<StudioServer>(io, *session,
                                              ServerOptions{"127.0.0.1", 0, kToken, out})) {
    server->start();
    thread = std::thread([this] { io.run(); });
  }
  ~RunningServer() {
    net::post(io, [this] {
      server->stop();
      io.stop();
    });
    thread.join();
    server.reset();
  }
  std::unique_ptr<StudioSession> session;
  net::io_context io;
  std::unique_ptr<StudioServer> server;
  std::thread thread;
};

// Issue 25: a 1000 x 1000 quad cloth streams end to end over the socket; a page that reads slower
// than frames are made skips frames, never the newest one. (Its speed: studio_stream_bench, and
// the browser's figure in tests/browser/perf.test.mjs.)
TEST(StudioServerBigGrid, StreamsAMillionVerticesOverTheSocket) {
  const fs::path dir =
      fs::temp_directory_path() / ("morphomap_studio_socket_big_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "model.json") << R"({"morphomap": 1, "packs": ["core"],
    "frames": {"first": 0, "last": 20},
    "components": {"grid": {"type": "core.QuadGrid",
                            "params": {"width": 1000, "height": 1000, "cell_size": 0.01}},
                   "wave": {"type": "core.Wave"}},
    "lines": {"initial_geometry": ["grid"], "animation": ["wave"]}})";
  {
    RunningServer running(dir / "model.json", dir / "out");
    WsClient page(running.server->port());
    ASSERT_EQ(page.handshake(std::string("/ws?token=") + kToken), 101u);
    page.until("state");
    page.send_text(R"({"type": "step", "granularity": "frame", "id": 1})");  // builds the map
    page.until("reply");
    ASSERT_EQ(page.frames.size(), 1u);
    page.send_text(R"({"type": "run", "id": 2})");
    const auto start = std::chrono::steady_clock::now();
    int done = 0;
    for (json m = page.next(); !(m["type"] == "state" && m["status"] == "done"); m = page.next())
      done += m["type"] == "frame_done";
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    page.send_text(R"({"type": "ping", "id": 3})");
    page.until("reply");  // the last frame's geometry, if still on its way, is before this
    EXPECT_EQ(done, 20);
    ASSERT_GE(page.frames.size(), 2u);
    EXPECT_LE(page.frames.size(), 21u);
    const auto last = decode_frame(page.frames.back());
    EXPECT_EQ(last.frame, 20) << "the newest frame is never the one skipped";
    EXPECT_TRUE(last.length_matches);
    EXPECT_EQ(last.V, 1001u * 1001u);
    std::cout << "1000 x 1000 grid over the socket: " << done / seconds << " frames/s, "
              << page.frames.size() - 1 << " of " << done << " geometry frames received\n";
    page.close();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace morphomap::host::studio

// A slow page: frames pile up while one is being written. The newest frame always stays queued,
// and a frame replaces only the unsent frames whose content it covers: a full connectivity
// stands alone, a (cumulative) corner patch covers an older patch, colours stay until a frame with
// colours replaces them.
TEST(StudioOutgoingQueue, KeepsTheNewestFrameAndTheConnectivityAndColoursItNeeds) {
  using morphomap::host::studio::FrameContent;
  using morphomap::host::studio::OutgoingQueue;
  using Connectivity = FrameContent::Connectivity;
  const auto frame = [](const char* name) { return std::make_shared<const std::string>(name); };
  const auto binaries = [](const OutgoingQueue& q) {
    std::string out;
    for (const auto& m : q.messages()) out += m.binary ? *m.bytes + " " : "text ";
    return out;
  };
  const FrameContent positions{}, full{Connectivity::full, true}, patch{Connectivity::patch, false},
      colours{Connectivity::none, true}, patch_colours{Connectivity::patch, true};
  OutgoingQueue q;
  q.push_binary(frame("f0+full"), full);
  ASSERT_NE(q.start_sending(), nullptr);  // f0 is on the wire: never replaced
  EXPECT_EQ(q.push_binary(frame("f1"), positions), 0u);
  q.push_text("frame_done 2");
  EXPECT_EQ(q.push_binary(frame("f2"), positions), 1u);  // f1 skipped
  EXPECT_EQ(binaries(q), "f0+full text f2 ");
  EXPECT_EQ(q.push_binary(frame("f3+full"), full), 1u);  // a full connectivity stands alone
  EXPECT_EQ(q.push_binary(frame("f4"), positions), 0u);  // the page needs f3's faces
  EXPECT_EQ(q.push_binary(frame("f5+patch"), patch), 1u);
  EXPECT_EQ(q.push_binary(frame("f6+patch"), patch), 1u);      // cumulative: f5's patch is in it
  EXPECT_EQ(q.push_binary(frame("f7+colours"), colours), 0u);  // a patch is not in it
  EXPECT_EQ(binaries(q), "f0+full text f3+full f6+patch f7+colours ");
  EXPECT_EQ(q.push_binary(frame("f8+patch+colours"), patch_colours), 2u);
  EXPECT_EQ(binaries(q), "f0+full text f3+full f8+patch+colours ");
  EXPECT_TRUE(q.sent());
  const auto* next = q.start_sending();
  ASSERT_NE(next, nullptr);
  EXPECT_FALSE(next->binary);
  EXPECT_EQ(q.start_sending(), nullptr) << "one message at a time";
  EXPECT_FALSE(q.sent());
  EXPECT_EQ(q.clear(), 2u);
  EXPECT_TRUE(q.empty());
}
