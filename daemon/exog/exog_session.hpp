#pragma once
// One connection to the exogenous port: owns its socket and buffers, reads
// lines in an async loop, hands each to the line handler, and writes the
// replies back in order, one write in flight at a time. Lifetime is held by
// the pending async operations (shared_from_this).
#include "exog/exog_line_handler.hpp"
#include "exog/exog_server_config.hpp"
#include "wire/line_framer.hpp"
#include "exog/line_rate_limiter.hpp"

#include <boost/asio.hpp>

#include <array>
#include <functional>
#include <memory>
#include <string>

namespace indigologd::exog {

class ExogSession : public std::enable_shared_from_this<ExogSession> {
public:
    using ClosedCallback = std::function<void(ExogSession&)>;

    ExogSession(boost::asio::ip::tcp::socket socket, ExogLineHandler& handler,
                const ExogServerConfig& config, ClosedCallback on_closed);
    ExogSession(const ExogSession&) = delete;
    ExogSession& operator=(const ExogSession&) = delete;

    // Starts serving lines.
    void start();
    // Sends one error reply and closes, without serving (e.g. too many connections).
    void refuse(const std::string& reply);
    // Closes at once (server shutdown). Idempotent.
    void close();

    const std::string& peer() const { return peer_; }

private:
    void read_more();
    void on_read(const boost::system::error_code& error, std::size_t bytes);
    bool on_line(std::string_view line);
    void queue_reply(std::string_view reply);
    void write_queued();
    void on_written(const boost::system::error_code& error);
    // Last reply sent, then the connection closes (limits, end of input).
    void close_after(std::string_view reply, bool drain_input);
    void finish_when_flushed();
    void drain_input();
    bool reply_backlog_full() const;
    void arm_idle_timer();
    void on_idle_timer();

    boost::asio::ip::tcp::socket socket_;
    boost::asio::steady_timer linger_timer_;
    boost::asio::steady_timer idle_timer_;
    std::chrono::steady_clock::time_point last_line_;
    ExogLineHandler& handler_;
    const ExogServerConfig& config_;
    ClosedCallback on_closed_;
    std::string peer_;

    std::array<char, 16 * 1024> read_buffer_{};
    wire::LineFramer framer_;
    LineRateLimiter rate_;
    std::chrono::steady_clock::time_point chunk_received_;

    std::string writing_;  // the bytes of the write in flight
    std::string queued_;   // replies waiting for it to finish
    bool write_in_flight_ = false;
    bool read_in_flight_ = false;
    bool closing_ = false;        // no more lines are served
    bool drain_on_close_ = false; // read and drop input after the last reply
    bool flushed_ = false;        // the last reply is out; only closing remains
    bool closed_ = false;
};

}  // namespace indigologd::exog
