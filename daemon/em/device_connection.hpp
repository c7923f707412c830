#pragma once
// One device manager's TCP connection, in the shape of Asio's chat server:
// it owns its socket and read buffer, runs an async read loop that frames the
// bytes (FrameDecoder) and hands each complete message to its owner, and
// sends each frame from the caller's thread (queued frames one at a time
// from the io thread when the socket is full). Its lifetime is held by the pending
// asynchronous operations (shared_from_this). All handlers run on the
// io_context's thread; send() may be called from any thread.
#include <boost/asio.hpp>

#include <array>
#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "wire/frame_decoder.hpp"
#include "wire/framing.hpp"

namespace indigologd::em {

class DeviceConnection : public std::enable_shared_from_this<DeviceConnection> {
public:
    using Pointer = std::shared_ptr<DeviceConnection>;
    struct Handlers {
        std::function<void(const Pointer&, const wire::Message&)> on_message;
        // Once per connection: end of file, a socket error, a fatal framing
        // error or close(); `reason` says which.
        std::function<void(const Pointer&, const std::string& reason)> on_closed;
    };

    DeviceConnection(boost::asio::ip::tcp::socket socket, wire::FrameLimits limits, Handlers handlers);

    void start();
    // Queues `message` in the connection's framing (see prefer_framing).
    void send(const wire::Message& message);
    void close(const std::string& reason);

    // io thread only (the owner's handlers), before or after start():
    // The framing to write in when the first frame goes out before the
    // device's own bytes have shown its framing. Once something is written,
    // the framing of this direction never changes: a device that has read
    // one framing keeps reading it.
    void prefer_framing(wire::Framing framing);  // any thread
    // For log lines: the device name once bound, else the peer address.
    void set_label(const std::string& label);
    std::string label() const;
    // The peer's address, as accepted (for the log lines about refusals).
    const std::string& peer() const { return peer_; }
    // The framing the peer writes, from its first significant byte; unknown
    // while it has sent nothing (io thread only).
    wire::Framing read_framing() const { return decoder_.framing(); }
    // Frames received and handed on so far (io thread only).
    long frames_seen() const { return frames_seen_; }
    long bad_frames() const { return bad_frames_; }

private:
    void read_more();
    void handle_bytes(std::size_t n);
    void write_next();
    void closed(const std::string& reason);
    wire::Framing write_framing_locked();  // write_mutex_ held

    boost::asio::ip::tcp::socket socket_;
    wire::FrameDecoder decoder_;
    Handlers handlers_;
    std::array<char, 16 * 1024> read_buffer_{};
    // send() runs on any thread; the io thread writes what it could not.
    std::mutex write_mutex_;
    std::deque<std::string> write_queue_;  // write_mutex_
    std::atomic<wire::Framing> preferred_{wire::Framing::legacy_term};
    std::atomic<wire::Framing> read_framing_{wire::Framing::unknown};  // as the decoder found it
    wire::Framing written_ = wire::Framing::unknown;  // write_mutex_; fixed by the first frame sent
    std::string label_;
    std::string peer_;
    long frames_seen_ = 0;
    long bad_frames_ = 0;
    bool closed_ = false;  // write_mutex_ (written on the io thread only)
    // Set by close() on any thread: no more frames are handed on, even those
    // already read, from the moment the owner decided to close.
    std::atomic<bool> closing_{false};
};

}  // namespace indigologd::em
