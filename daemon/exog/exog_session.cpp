#include "exog/exog_session.hpp"

#include "exog/exog_line_text.hpp"
#include "log/log.hpp"

#include <algorithm>
#include <exception>
#include <sstream>

namespace indigologd::exog {

namespace asio = boost::asio;
using boost::system::error_code;

namespace {

constexpr std::string_view kLog = "exog";

std::string peer_name(const asio::ip::tcp::socket& socket) {
    error_code error;
    const auto endpoint = socket.remote_endpoint(error);
    if (error) return "?";
    return endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

}  // namespace

ExogSession::ExogSession(asio::ip::tcp::socket socket, ExogLineHandler& handler,
                         const ExogServerConfig& config, ClosedCallback on_closed)
    : socket_(std::move(socket)),
      linger_timer_(socket_.get_executor()),
      idle_timer_(socket_.get_executor()),
      handler_(handler),
      config_(config),
      on_closed_(std::move(on_closed)),
      peer_(peer_name(socket_)),
      framer_(config.max_line_bytes),
      rate_(config.lines_per_second, config.line_burst) {}

void ExogSession::start() {
    log::debug(kLog) << "connection from " << peer_;
    last_line_ = std::chrono::steady_clock::now();
    arm_idle_timer();
    read_more();
}

// One timer per connection, re-armed only when it fires: a line costs a
// clock read, not a timer operation.
void ExogSession::arm_idle_timer() {
    if (config_.idle_timeout.count() <= 0 || closed_ || closing_) return;
    idle_timer_.expires_at(last_line_ + config_.idle_timeout);
    idle_timer_.async_wait([self = shared_from_this()](const error_code& error) {
        if (!error) self->on_idle_timer();
    });
}

void ExogSession::on_idle_timer() {
    if (closed_ || closing_) return;
    if (std::chrono::steady_clock::now() - last_line_ < config_.idle_timeout) {
        arm_idle_timer();
        return;
    }
    const auto seconds = std::chrono::duration_cast<std::chrono::duration<double>>(config_.idle_timeout).count();
    log::info(kLog) << peer_ << ": no line for " << seconds << " s, closing the connection";
    if (write_in_flight_) {
        // It does not even read its replies: nothing more will get through.
        close();
        return;
    }
    std::ostringstream reply;
    reply << "error idle timeout (no line for " << seconds << " s)";
    // Nothing was sent for a while, so closing right after the reply
    // loses nothing to a reset: no lingering.
    close_after(reply.str(), false);
}

void ExogSession::refuse(const std::string& reply) {
    close_after(reply, true);
}

void ExogSession::close() {
    if (closed_) return;
    closed_ = true;
    error_code ignored;
    linger_timer_.cancel();
    idle_timer_.cancel();
    socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
    log::debug(kLog) << "connection from " << peer_ << " closed";
    if (on_closed_) on_closed_(*this);
}

void ExogSession::read_more() {
    if (closed_ || closing_ || read_in_flight_ || reply_backlog_full()) return;
    read_in_flight_ = true;
    socket_.async_read_some(asio::buffer(read_buffer_),
                            [self = shared_from_this()](const error_code& error, std::size_t bytes) {
                                self->on_read(error, bytes);
                            });
}

void ExogSession::on_read(const error_code& error, std::size_t bytes) {
    read_in_flight_ = false;
    if (closed_) return;
    // Every line completed by this chunk was read now: the event's arrival
    // time for the interrupt latency, and the time the rate is charged at.
    chunk_received_ = std::chrono::steady_clock::now();
    const auto serve = [this](std::string_view line) { return on_line(line); };
    if (error == asio::error::eof) {
        framer_.finish(serve);
        close_after("", false);
        return;
    }
    if (error) {
        log::debug(kLog) << "connection from " << peer_ << ": " << error.message();
        close();
        return;
    }
    const auto status = framer_.feed(std::string_view(read_buffer_.data(), bytes), serve);
    if (status == wire::LineFramer::Status::line_too_long) {
        log::warn(kLog) << peer_ << ": line longer than " << config_.max_line_bytes
                        << " bytes, closing the connection";
        close_after("error line too long (more than " + std::to_string(config_.max_line_bytes) +
                        " bytes)",
                    true);
        return;
    }
    read_more();
}

bool ExogSession::on_line(std::string_view line) {
    if (closing_) return false;
    last_line_ = chunk_received_;
    if (!rate_.allow(chunk_received_)) {
        log::warn(kLog) << peer_ << ": more than " << config_.lines_per_second
                        << " lines/s, closing the connection";
        close_after("error line rate exceeded (more than " +
                        std::to_string(static_cast<long>(config_.lines_per_second)) +
                        " lines/s)",
                    true);
        return false;
    }
    const ExogLineText text = exog_line_text(line);
    if (!text.ok) {
        log::warn(kLog) << peer_ << ": " << text.error << ": " << line_excerpt(line);
        queue_reply("error " + text.error);
        return true;
    }
    try {
        queue_reply(handler_.handle_line(text.text, chunk_received_));
    } catch (const std::exception& e) {
        // A handler failure costs this line, never the connection or the server.
        log::error(kLog) << peer_ << ": line handler failed on " << line_excerpt(line) << ": "
                         << e.what();
        queue_reply(std::string("error internal: ") + e.what());
    }
    return true;
}

void ExogSession::queue_reply(std::string_view reply) {
    const std::size_t start = queued_.size();
    queued_.append(reply);
    // One reply is one line, whatever the handler returned.
    std::replace_if(queued_.begin() + static_cast<std::ptrdiff_t>(start), queued_.end(),
                    [](char c) { return c == '\n' || c == '\r'; }, ' ');
    queued_ += '\n';
    write_queued();
}

void ExogSession::write_queued() {
    if (closed_ || write_in_flight_ || queued_.empty()) return;
    writing_.swap(queued_);
    queued_.clear();
    write_in_flight_ = true;
    asio::async_write(socket_, asio::buffer(writing_),
                      [self = shared_from_this()](const error_code& error, std::size_t) {
                          self->on_written(error);
                      });
}

void ExogSession::on_written(const error_code& error) {
    write_in_flight_ = false;
    writing_.clear();
    if (closed_) return;
    if (error) {
        log::debug(kLog) << "connection from " << peer_ << ": write: " << error.message();
        close();
        return;
    }
    if (!queued_.empty()) {
        write_queued();
    } else if (closing_) {
        finish_when_flushed();
    }
    read_more();  // resumes a connection that paused for its reply backlog
}

void ExogSession::close_after(std::string_view reply, bool drain_input) {
    if (closing_ || closed_) return;
    closing_ = true;
    drain_on_close_ = drain_input;
    if (!reply.empty()) queue_reply(reply);
    finish_when_flushed();
}

void ExogSession::finish_when_flushed() {
    if (closed_ || flushed_ || write_in_flight_ || !queued_.empty()) return;
    flushed_ = true;
    error_code ignored;
    socket_.shutdown(asio::ip::tcp::socket::shutdown_send, ignored);
    if (!drain_on_close_) {
        close();
        return;
    }
    // Closing a socket with unread input sends a reset, and the peer may then
    // lose the reply. Read and drop what it still sends, for a bounded time.
    linger_timer_.expires_after(config_.linger);
    linger_timer_.async_wait([self = shared_from_this()](const error_code& error) {
        if (!error) self->close();
    });
    drain_input();
}

void ExogSession::drain_input() {
    if (closed_) return;
    socket_.async_read_some(asio::buffer(read_buffer_),
                            [self = shared_from_this()](const error_code& error, std::size_t) {
                                if (self->closed_) return;
                                if (error) {
                                    self->close();
                                    return;
                                }
                                self->drain_input();
                            });
}

bool ExogSession::reply_backlog_full() const {
    return queued_.size() + writing_.size() > config_.max_pending_reply_bytes;
}

}  // namespace indigologd::exog
