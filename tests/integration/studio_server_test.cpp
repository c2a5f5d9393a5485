// The studio's server over a real socket on 127.0.0.1 (a free port): the token on HTTP and on
// the WebSocket upgrade, the endpoints, and a page's session through Beast's client. The server
// runs on its own thread and is stopped by the fixture, also when a test fails.

#include <sys/socket.h>
#include <sys/time.h>

#include <thread>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "spec_json.hpp"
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
      beast::flat_buffer buffer;
      ws_.read(buffer);
      std::string data = beast::buffers_to_string(buffer.data());
      if (!ws_.got_text()) {
        frames.push_back(std::move(data));
        continue;
      }
      json m = json::parse(data);
      EXPECT_EQ(test::server_schema().check(m), "") << data.substr(0, 800);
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

}  // namespace
}  // namespace morphomap::host::studio
