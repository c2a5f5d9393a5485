#pragma once
// The studio's network part (docs/design/0016-studio.md): a listener, one HTTP session per
// connection, and a WebSocket session per page with a write queue (Beast writes one message at a
// time). The network and the session run on one io_context thread; a slice that is a whole frame
// computes its engine step and geometry on the engine thread (StudioSession::compute_frame),
// while the pages' sockets go on writing the frames before it. Messages that arrive meanwhile wait
// in the SessionGate and are handled, in order, once the frame is complete.
//
// The StudioSession must outlive the io_context: connections detach from it when they end,
// also when the io_context is destroyed with them still pending.

#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <boost/asio/thread_pool.hpp>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "studio/studio_session.hpp"

namespace morphomap::host::studio {

/// Binary messages queued for pages or being written (the server paces slices by it).
struct WriteGauge {
  int binaries_pending = 0;
};

/// Session calls from the network thread: run now, or held while the engine thread computes a
/// frame and run in order after it.
class SessionGate {
 public:
  void run(std::function<void()> call) {
    if (closed_)
      held_.push_back(std::move(call));
    else
      call();
  }
  void close() { closed_ = true; }
  /// Runs what was held; a call that closes the gate again holds the rest.
  void open() {
    closed_ = false;
    while (!closed_ && !held_.empty()) {
      auto call = std::move(held_.front());
      held_.pop_front();
      call();
    }
  }
  bool closed() const { return closed_; }
  void drop() { held_.clear(); }

 private:
  bool closed_ = false;
  std::deque<std::function<void()>> held_;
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
  const std::shared_ptr<SessionGate>& gate() const { return gate_; }

 private:
  void accept();
  void poll();
  void schedule_tick();
  void tick();
  void compute_frame_apart();

  boost::asio::io_context& io_;
  StudioSession& session_;
  ServerOptions options_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer poll_timer_;
  boost::asio::steady_timer pace_timer_;
  std::shared_ptr<WriteGauge> gauge_ = std::make_shared<WriteGauge>();
  std::shared_ptr<SessionGate> gate_ = std::make_shared<SessionGate>();
  boost::asio::thread_pool engine_thread_{1};
  std::chrono::steady_clock::time_point pace_start_;
  unsigned short port_ = 0;
  bool tick_posted_ = false;
  bool stopped_ = false;
  std::shared_ptr<bool> alive_;  // posted handlers check it: the server may be gone
};

}  // namespace morphomap::host::studio
