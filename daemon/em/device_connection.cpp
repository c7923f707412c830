#include "em/device_connection.hpp"

#include <fcntl.h>

#include "log/log.hpp"

namespace indigologd::em {

namespace asio = boost::asio;

DeviceConnection::DeviceConnection(asio::ip::tcp::socket socket, wire::FrameLimits limits, Handlers handlers)
    : socket_(std::move(socket)), decoder_(limits), handlers_(std::move(handlers)) {
    boost::system::error_code ec;
    const auto peer = socket_.remote_endpoint(ec);
    label_ = ec ? std::string("unknown peer") : peer.address().to_string() + ":" + std::to_string(peer.port());
    peer_ = label_;
    socket_.set_option(asio::ip::tcp::no_delay(true), ec);  // one small frame per action: no Nagle delay
    // Device processes started later must not inherit this connection: a
    // dead device would otherwise never show end of file.
    ::fcntl(socket_.native_handle(), F_SETFD, FD_CLOEXEC);
}

void DeviceConnection::start() { read_more(); }

void DeviceConnection::set_label(const std::string& label) { label_ = label; }

std::string DeviceConnection::label() const { return label_; }

void DeviceConnection::prefer_framing(wire::Framing framing) { preferred_ = framing; }

wire::Framing DeviceConnection::write_framing() {
    if (written_ == wire::Framing::unknown) written_ = decoder_.framing() != wire::Framing::unknown ? decoder_.framing() : preferred_;
    return written_;
}

void DeviceConnection::read_more() {
    auto self = shared_from_this();
    socket_.async_read_some(asio::buffer(read_buffer_), [self](const boost::system::error_code& ec, std::size_t n) {
        if (ec) {
            self->closed(ec == asio::error::eof ? "end of file" : ec.message());
            return;
        }
        self->handle_bytes(n);
    });
}

void DeviceConnection::handle_bytes(std::size_t n) {
    decoder_.feed(std::string_view(read_buffer_.data(), n));
    while (auto event = decoder_.next()) {
        if (closing_) return;
        if (event->kind == wire::FrameEvent::Kind::bad_frame) {
            ++bad_frames_;
            log::warn("em") << "device " << label_ << ": bad frame dropped (" << event->error
                            << "): " << event->frame.substr(0, 200);
            continue;
        }
        ++frames_seen_;
        if (handlers_.on_message) handlers_.on_message(shared_from_this(), event->message);
        if (closed_ || closing_) return;
    }
    if (decoder_.failed()) {
        log::error("em") << "device " << label_ << ": closing connection: " << decoder_.failure();
        close(decoder_.failure());
        return;
    }
    read_more();
}

void DeviceConnection::send(const wire::Message& message) {
    auto self = shared_from_this();
    asio::post(socket_.get_executor(), [self, message] {
        if (self->closed_) return;
        std::string frame = wire::encode_message(self->write_framing(), message);
        if (frame.empty()) return;
        self->write_queue_.push_back(std::move(frame));
        if (self->write_queue_.size() == 1) self->write_next();
    });
}

void DeviceConnection::write_next() {
    auto self = shared_from_this();
    asio::async_write(socket_, asio::buffer(write_queue_.front()),
                      [self](const boost::system::error_code& ec, std::size_t) {
                          if (ec) {
                              self->closed("write failed: " + ec.message());
                              return;
                          }
                          self->write_queue_.pop_front();
                          if (!self->write_queue_.empty()) self->write_next();
                      });
}

void DeviceConnection::close(const std::string& reason) {
    closing_ = true;
    auto self = shared_from_this();
    // Always posted: a caller holding its own lock must not re-enter on_closed.
    asio::post(socket_.get_executor(), [self, reason] { self->closed(reason); });
}

void DeviceConnection::closed(const std::string& reason) {
    if (closed_) return;
    closed_ = true;
    boost::system::error_code ignored;
    socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
    if (handlers_.on_closed) handlers_.on_closed(shared_from_this(), reason);
}

}  // namespace indigologd::em
