#include "em/device_connection.hpp"

#include <fcntl.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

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

wire::Framing DeviceConnection::write_framing_locked() {
    if (written_ == wire::Framing::unknown) {
        const wire::Framing read = read_framing_.load();
        written_ = read != wire::Framing::unknown ? read : preferred_.load();
    }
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
        if (read_framing_.load() == wire::Framing::unknown) read_framing_ = decoder_.framing();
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
    std::lock_guard<std::mutex> lock(write_mutex_);
    if (closed_) return;
    std::string frame = wire::encode_message(write_framing_locked(), message);
    if (frame.empty()) return;
    if (write_queue_.empty()) {
        // Nothing queued: written here, on the caller's thread, with one
        // send(2) and no hand-off to the io thread (an action's order is on
        // the wire before the caller starts waiting). The socket is ours to
        // write while the mutex is held: closed() takes it too.
        const ssize_t n = ::send(socket_.native_handle(), frame.data(), frame.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
        if (n == static_cast<ssize_t>(frame.size())) return;
        if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
            const std::string why = std::string("write failed: ") + std::strerror(errno);
            auto self = shared_from_this();
            asio::post(socket_.get_executor(), [self, why] { self->closed(why); });
            return;
        }
        if (n > 0) frame.erase(0, static_cast<std::size_t>(n));
    }
    // The rest (a full socket buffer, or frames before it still queued) goes
    // out from the io thread, in order.
    write_queue_.push_back(std::move(frame));
    if (write_queue_.size() == 1) {
        auto self = shared_from_this();
        asio::post(socket_.get_executor(), [self] { self->write_next(); });
    }
}

void DeviceConnection::write_next() {
    // io thread; the front frame stays put while it is written (a deque
    // keeps its elements where they are when others are pushed).
    const std::string* front = nullptr;
    {
        std::lock_guard<std::mutex> lock(write_mutex_);
        if (closed_ || write_queue_.empty()) return;
        front = &write_queue_.front();
    }
    auto self = shared_from_this();
    asio::async_write(socket_, asio::buffer(*front), [self](const boost::system::error_code& ec, std::size_t) {
        if (ec) {
            self->closed("write failed: " + ec.message());
            return;
        }
        bool more;
        {
            std::lock_guard<std::mutex> lock(self->write_mutex_);
            if (!self->write_queue_.empty()) self->write_queue_.pop_front();
            more = !self->write_queue_.empty();
        }
        if (more) self->write_next();
    });
}

void DeviceConnection::close(const std::string& reason) {
    closing_ = true;
    auto self = shared_from_this();
    // Always posted: a caller holding its own lock must not re-enter on_closed.
    asio::post(socket_.get_executor(), [self, reason] { self->closed(reason); });
}

void DeviceConnection::closed(const std::string& reason) {
    {
        // Under the write lock: a caller writing directly never meets a
        // closed (or reused) descriptor.
        std::lock_guard<std::mutex> lock(write_mutex_);
        if (closed_) return;
        closed_ = true;
        boost::system::error_code ignored;
        socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
        socket_.close(ignored);
    }
    if (handlers_.on_closed) handlers_.on_closed(shared_from_this(), reason);
}

}  // namespace indigologd::em
