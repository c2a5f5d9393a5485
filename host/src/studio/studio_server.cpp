#include "studio/studio_server.hpp"

#include <chrono>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "studio/outgoing_queue.hpp"
#include "studio/studio_http.hpp"

namespace morphomap::host::studio {
namespace {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr std::size_t kMaxClientMessage = 64u << 20;  // a model text is far smaller

// One page's WebSocket; what it sends waits in an OutgoingQueue (outgoing_queue.hpp).
class WsSession : public std::enable_shared_from_this<WsSession>, public StudioOutput {
 public:
  // the session, not the server: the session outlives the io_context, which may destroy this
  WsSession(tcp::socket socket, StudioSession& session, std::shared_ptr<WriteGauge> gauge,
            std::shared_ptr<SessionGate> gate)
      : ws_(std::move(socket)),
        session_(session),
        gauge_(std::move(gauge)),
        gate_(std::move(gate)) {}
  ~WsSession() override { detach(); }

  void run(HttpRequest request) {
    request_ = std::move(request);
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(kMaxClientMessage);
    // one frame per message: fragments of 4 KB (Beast's default) would each be a handler of
    // their own, a 12 MB frame thousands of them between the engine's slices
    ws_.auto_fragment(false);
    ws_.async_accept(request_,
                     beast::bind_front_handler(&WsSession::on_accept, shared_from_this()));
  }

  void text(std::string json) override {
    if (!attached_) return;
    queue_.push_text(std::move(json));
    write_next();
  }

  void binary(std::shared_ptr<const std::string> bytes, FrameContent content) override {
    if (!attached_) return;
    gauge_->binaries_pending -= static_cast<int>(queue_.push_binary(std::move(bytes), content));
    ++gauge_->binaries_pending;
    write_next();
  }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) return;
    attached_ = true;
    gate_->run([self = shared_from_this()] {
      if (self->attached_) self->session_.attach(*self);
    });
    read();
  }

  void read() {
    ws_.async_read(buffer_, beast::bind_front_handler(&WsSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) {  // closed by the page, or broken
      detach();
      return;
    }
    const bool text = ws_.got_text();
    std::string message = text ? beast::buffers_to_string(buffer_.data()) : std::string();
    buffer_.consume(buffer_.size());
    gate_->run([self = shared_from_this(), text, message = std::move(message)] {
      if (!self->attached_) return;
      if (text)
        self->session_.handle(*self, message);
      else
        self->session_.handle_binary(*self);
    });
    read();
  }

  void write_next() {
    const OutgoingQueue::Message* next = queue_.start_sending();
    if (!next) return;
    ws_.text(!next->binary);
    const net::const_buffer data = next->binary
                                       ? net::buffer(next->bytes->data(), next->bytes->size())
                                       : net::buffer(next->text);
    ws_.async_write(data, beast::bind_front_handler(&WsSession::on_write, shared_from_this()));
  }

  void on_write(beast::error_code ec, std::size_t) {
    if (queue_.sent()) --gauge_->binaries_pending;
    if (ec) {
      detach();
      gauge_->binaries_pending -= static_cast<int>(queue_.clear());
      return;
    }
    write_next();
  }

  void detach() {
    if (!attached_) return;
    attached_ = false;
    session_.detach(*this);
  }

  websocket::stream<beast::tcp_stream> ws_;
  StudioSession& session_;
  std::shared_ptr<WriteGauge> gauge_;
  std::shared_ptr<SessionGate> gate_;
  HttpRequest request_;
  beast::flat_buffer buffer_;
  OutgoingQueue queue_;
  bool attached_ = false;
};

// One TCP connection's HTTP requests, in turn, until it upgrades to a WebSocket or closes.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, StudioServer& server)
      : stream_(std::move(socket)), server_(server) {}

  void read() {
    request_ = {};
    stream_.expires_after(std::chrono::seconds(60));
    http::async_read(stream_, buffer_, request_,
                     beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
  }

 private:
  void on_read(beast::error_code ec, std::size_t) {
    if (ec) {
      stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
      return;
    }
    if (websocket::is_upgrade(request_) && authorised(request_, server_.options().token) &&
        request_path(request_) == "/ws") {
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), server_.session(), server_.gauge(),
                                  server_.gate())
          ->run(std::move(request_));
      return;
    }
    const HttpRoutes routes{server_.session(), server_.options().token, server_.options().assets};
    auto response = std::make_shared<HttpResponse>(
        websocket::is_upgrade(request_) && !authorised(request_, server_.options().token)
            ? forbidden(request_)
            : answer(routes, request_));
    if (websocket::is_upgrade(request_)) response->keep_alive(false);
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code e, std::size_t) {
                        self->on_write(e, response->need_eof());
                      });
  }

  void on_write(beast::error_code ec, bool close) {
    if (ec) return;
    if (close) {
      stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
      return;
    }
    read();
  }

  beast::tcp_stream stream_;
  StudioServer& server_;
  beast::flat_buffer buffer_;
  HttpRequest request_;
};

}  // namespace

StudioServer::StudioServer(net::io_context& io, StudioSession& session, ServerOptions options)
    : io_(io),
      session_(session),
      options_(std::move(options)),
      acceptor_(io),
      poll_timer_(io),
      pace_timer_(io),
      alive_(std::make_shared<bool>(true)) {
  const tcp::endpoint endpoint(net::ip::make_address(options_.address), options_.port);
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(net::socket_base::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen(net::socket_base::max_listen_connections);
  port_ = acceptor_.local_endpoint().port();
}

StudioServer::~StudioServer() {
  session_.set_background_ready({});  // a build finishing from now on posts nothing here
  *alive_ = false;
  engine_thread_.join();  // a frame being computed ends; its completion is not run
  gate_->drop();          // held messages for a session that will not complete its frame
  session_.set_wake({});
}

void StudioServer::start() {
  // The engine thread yields to the pages' drawing on a machine it shares with the browser: a
  // run computes with what the page leaves (nice 10; nothing to do if the system refuses).
  net::post(engine_thread_,
            [] { ::setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 10); });
  session_.set_wake([this] { wake(); });
  // a pack build's thread: its result is delivered here, at the gate like a message
  session_.set_background_ready([this, alive = alive_] {
    net::post(io_, [this, alive] {
      if (!*alive) return;
      gate_->run([this] { session_.deliver_background(); });
    });
  });
  accept();
  poll();
  wake();
}

void StudioServer::stop() {
  stopped_ = true;
  beast::error_code ec;
  acceptor_.close(ec);
  poll_timer_.cancel();
  pace_timer_.cancel();
}

void StudioServer::wake() {
  if (tick_posted_ || stopped_) return;
  tick_posted_ = true;
  pace_start_ = std::chrono::steady_clock::now();
  schedule_tick();
}

// A frame's geometry (megabytes) is written in many partial writes, each waiting for the reactor,
// which a chain of slices run on this thread would starve: such a slice waits, a little, for the
// geometry still queued or being written. A frame computed on the engine thread overlaps the
// writing of the one before it, but waits, as little, for older ones: frames no page can take
// would only take the processors from the page. A page slower than that gets the newest frame in
// place of those it missed.
void StudioServer::schedule_tick() {
  constexpr auto kPaceBudget = std::chrono::milliseconds(100);
  const int may_wait = session_.next_slice_is_a_frame() ? 1 : 0;
  if (gauge_->binaries_pending > may_wait &&
      std::chrono::steady_clock::now() - pace_start_ < kPaceBudget) {
    pace_timer_.expires_after(std::chrono::milliseconds(1));
    pace_timer_.async_wait([this, alive = alive_](beast::error_code ec) {
      if (!*alive) return;
      if (ec || stopped_) {
        tick_posted_ = false;
        return;
      }
      schedule_tick();
    });
    return;
  }
  net::post(io_, [this, alive = alive_] {
    if (!*alive) return;
    tick();
  });
}

void StudioServer::tick() {
  tick_posted_ = false;
  if (gate_->closed()) return;  // a frame is being computed; its completion wakes
  if (session_.next_slice_is_a_frame()) {
    compute_frame_apart();
    return;
  }
  if (session_.tick()) wake();
}

// The engine thread computes; messages wait at the gate; the io thread goes on writing.
void StudioServer::compute_frame_apart() {
  gate_->close();
  net::post(engine_thread_, [this, alive = alive_] {
    session_.compute_frame();
    net::post(io_, [this, alive] {
      if (!*alive) return;
      const bool more = session_.complete_frame();
      gate_->open();
      if (more) wake();
    });
  });
}

void StudioServer::accept() {
  acceptor_.async_accept([this, alive = alive_](beast::error_code ec, tcp::socket socket) {
    if (!*alive || stopped_) return;
    if (!ec) std::make_shared<HttpSession>(std::move(socket), *this)->read();
    accept();
  });
}

void StudioServer::poll() {
  poll_timer_.expires_after(std::chrono::milliseconds(500));
  poll_timer_.async_wait([this, alive = alive_](beast::error_code ec) {
    if (ec || !*alive || stopped_) return;
    session_.poll_file();
    poll();
  });
}

}  // namespace morphomap::host::studio
