#include "inspector/http_session.hpp"

#include "inspector/http_server.hpp"
#include "log/log.hpp"

namespace indigologd::inspector {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using boost::system::error_code;

namespace {
constexpr std::string_view kLog = "inspector";
}  // namespace

HttpSession::HttpSession(asio::ip::tcp::socket socket, HttpServer& server, ApiRouter& router, RecordRing& ring,
                         Closed closed)
    : stream_(std::move(socket)),
      server_(server),
      router_(router),
      ring_(ring),
      config_(server.config()),
      closed_(std::move(closed)),
      heartbeat_timer_(stream_.get_executor()) {}

HttpSession::~HttpSession() {
    if (streaming_) server_.stream_closed();
    if (closed_) closed_(this);
}

void HttpSession::start() { read_next(); }

void HttpSession::refuse(const std::string& message) {
    close_after_write_ = true;
    answer(error_response(503, message), false);
}

void HttpSession::read_next() {
    parser_.emplace();
    parser_->body_limit(config_.max_body_bytes);
    parser_->header_limit(static_cast<std::uint32_t>(config_.max_header_bytes));
    stream_.expires_after(config_.idle_timeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](const error_code& error, std::size_t) { self->on_read(error); });
}

void HttpSession::on_read(const error_code& error) {
    if (error == http::error::end_of_stream || error == beast::error::timeout ||
        error == asio::error::operation_aborted || error == asio::error::connection_reset ||
        error == asio::error::eof) {
        close();
        return;
    }
    if (error) {
        // The request could not be read: say why, then close (what follows
        // on the connection cannot be framed any more).
        close_after_write_ = true;
        if (error == http::error::body_limit)
            answer(error_response(413, "the body is larger than " + std::to_string(config_.max_body_bytes) +
                                           " bytes"),
                   false);
        else if (error == http::error::header_limit)
            answer(error_response(431, "the request's header is larger than " +
                                           std::to_string(config_.max_header_bytes) + " bytes"),
                   false);
        else
            answer(error_response(400, "bad request: " + error.message()), false);
        return;
    }
    const auto& message = parser_->get();
    HttpRequest request;
    request.method = std::string(message.method_string());
    request.target = std::string(message.target());
    request.host = std::string(message[http::field::host]);
    request.origin = std::string(message[http::field::origin]);
    request.body = message.body();
    const bool keep_alive = message.keep_alive();
    HttpResponse reply;
    try {
        reply = router_.handle(request);
    } catch (const std::exception& e) {
        log::error(kLog) << request.method << " " << request.target << ": " << e.what();
        reply = error_response(500, std::string("internal error: ") + e.what());
    }
    if (reply.stream) {
        if (!server_.admit_stream()) {
            close_after_write_ = true;
            answer(error_response(503, "too many live streams (at most " + std::to_string(config_.max_streams) + ")"),
                   false);
            return;
        }
        start_stream(reply.stream_from);
        return;
    }
    close_after_write_ = !keep_alive;
    answer(reply, keep_alive);
}

void HttpSession::answer(const HttpResponse& reply, bool keep_alive) {
    auto response = std::make_shared<Response>(static_cast<http::status>(reply.status), 11);
    response->set(http::field::server, "indigologd");
    response->set(http::field::content_type, reply.content_type);
    response->set(http::field::cache_control, "no-store");
    response->set("X-Content-Type-Options", "nosniff");
    if (!reply.allow.empty()) response->set(http::field::allow, reply.allow);
    response->keep_alive(keep_alive);
    response->body() = reply.body;
    response->prepare_payload();
    send(std::move(response));
}

void HttpSession::send(std::shared_ptr<Response> response) {
    response_ = std::move(response);
    stream_.expires_after(config_.idle_timeout);
    http::async_write(stream_, *response_, [self = shared_from_this()](const error_code& error, std::size_t) {
        self->response_.reset();
        if (error) {
            self->close();
            return;
        }
        if (self->close_after_write_) {
            self->finish_then_drain();
            return;
        }
        self->read_next();
    });
}

void HttpSession::finish_then_drain() {
    // Half-close and read what the peer still sends (the rest of an oversize
    // body, say) for a moment: closing at once could reset the connection
    // and lose the reply on its way.
    error_code ignored;
    stream_.socket().shutdown(asio::ip::tcp::socket::shutdown_send, ignored);
    stream_.expires_after(std::chrono::seconds(1));
    drain();
}

void HttpSession::drain() {
    stream_.async_read_some(asio::buffer(scratch_), [self = shared_from_this()](const error_code& error, std::size_t) {
        if (error) {
            self->close();
            return;
        }
        self->drain();
    });
}

void HttpSession::start_stream(long from) {
    streaming_ = true;
    next_seq_ = from;
    stream_.expires_never();
    // The header by hand: the body never ends.
    out_ = std::make_shared<std::string>(
        "HTTP/1.1 200 OK\r\nServer: indigologd\r\nContent-Type: text/event-stream\r\n"
        "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: keep-alive\r\n\r\n"
        "retry: 1000\n\n");
    writing_ = true;
    asio::async_write(stream_.socket(), asio::buffer(*out_), [self = shared_from_this()](const error_code& error, std::size_t) {
        self->writing_ = false;
        if (error) {
            self->close();
            return;
        }
        self->pump();
    });
    // Whatever the peer sends now is dropped; its end closes the stream.
    // This read holds the session while the stream lives.
    watch_peer();
    heartbeat();
}

void HttpSession::watch_peer() {
    stream_.socket().async_read_some(asio::buffer(scratch_), [self = shared_from_this()](const error_code& error, std::size_t) {
        if (error) {
            self->close();
            return;
        }
        self->watch_peer();
    });
}

void HttpSession::wake() {
    if (streaming_) pump();
}

void HttpSession::pump() {
    if (!streaming_ || writing_ || !stream_.socket().is_open()) return;
    const RecordRing::Slice slice = ring_.since(next_seq_, config_.stream_batch);
    if (slice.records.empty()) return;
    auto text = std::make_shared<std::string>();
    if (slice.records.front().seq > next_seq_) {
        // The reader fell behind the ring (or asked for records no longer
        // kept): say which are missing, then go on with what is there.
        *text += "event: gap\ndata: {\"from\":" + std::to_string(next_seq_) +
                 ",\"to\":" + std::to_string(slice.records.front().seq - 1) + "}\n\n";
    }
    for (const RecordRing::Record& record : slice.records) {
        *text += "id: " + std::to_string(record.seq) + "\ndata: " + record.json + "\n\n";
    }
    next_seq_ = slice.records.back().seq + 1;
    out_ = text;
    writing_ = true;
    asio::async_write(stream_.socket(), asio::buffer(*out_), [self = shared_from_this()](const error_code& error, std::size_t) {
        self->writing_ = false;
        if (error) {
            self->close();
            return;
        }
        self->pump();  // more may have come meanwhile
    });
}

void HttpSession::heartbeat() {
    heartbeat_timer_.expires_after(config_.heartbeat);
    std::weak_ptr<HttpSession> weak = shared_from_this();
    heartbeat_timer_.async_wait([weak](const error_code& error) {
        auto self = weak.lock();
        if (!self || error || !self->stream_.socket().is_open()) return;
        if (!self->writing_) {
            self->out_ = std::make_shared<std::string>(": alive\n\n");
            self->writing_ = true;
            asio::async_write(self->stream_.socket(), asio::buffer(*self->out_),
                              [self](const error_code& write_error, std::size_t) {
                                  self->writing_ = false;
                                  if (write_error) {
                                      self->close();
                                      return;
                                  }
                                  self->pump();
                              });
        }
        self->heartbeat();
    });
}

void HttpSession::close() {
    error_code ignored;
    heartbeat_timer_.cancel();
    auto& socket = stream_.socket();
    if (socket.is_open()) {
        socket.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
        socket.close(ignored);
    }
}

}  // namespace indigologd::inspector
