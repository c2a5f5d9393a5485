#pragma once
// The studio's network part (docs/design/0016-studio.md): a listener, one HTTP session per
// connection, and a WebSocket session per page with a write queue (Beast writes one message at a
// time). Everything runs on one io_context thread, the session's slices too: wake() posts them
// one after the other, so messages are handled between two slices.
//
// The StudioSession must outlive the io_context: connections detach from it when they end,
// also when the io_context is destroyed with them still pending.

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "studio/studio_session.hpp"

namespace morphomap::host::studio {

/// Binary messages queued for pages or being written (the server paces slices by it).
struct WriteGauge {
  int binaries_pending = 0;
};

struct ServerOptions {
  std::string address = "127.0.0.1";
  unsigned short port = 0;  // 0: a free one
  std::string token;
  std::filesystem::path assets;
};

class StudioServer {
 public:
  /// Binds and listens (throws boost::system::system_error when it cannot); start() accepts.
  StudioServer(boost::asio::io_context& io, StudioSession& session, ServerOptions options);
  ~StudioServer();
  StudioServer(const StudioServer&) = delete;
  StudioServer& operator=(const StudioServer&) = delete;

  /// The port listened on (the one picked when asked for 0).
  unsigned short port() const { return port_; }
  /// Accepts connections, polls the model file every 500 ms, runs the session's slices.
  void start();
  /// Stops accepting and polling; open connections end with the io_context.
  void stop();

  StudioSession& session() { return session_; }
  const ServerOptions& options() const { return options_; }
  /// Posts the session's next slice unless one is already posted.
  void wake();
  const std::shared_ptr<WriteGauge>& gauge() const { return gauge_; }

 private:
  void accept();
  void poll();
  void schedule_tick();

  boost::asio::io_context& io_;
  StudioSession& session_;
  ServerOptions options_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer poll_timer_;
  boost::asio::steady_timer pace_timer_;
  std::shared_ptr<WriteGauge> gauge_ = std::make_shared<WriteGauge>();
  std::chrono::steady_clock::time_point pace_start_;
  unsigned short port_ = 0;
  bool tick_posted_ = false;
  bool stopped_ = false;
  std::shared_ptr<bool> alive_;  // posted handlers check it: the server may be gone
};

}  // namespace morphomap::host::studio
