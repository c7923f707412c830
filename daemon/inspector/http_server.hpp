#pragma once
// The inspector's HTTP server: Boost.Beast on an io_context and a thread of
// its own, loopback only. Each connection is an HttpSession; ApiRouter says
// what to answer. The live streams are woken when the RecordRing gets
// records, never the other way round: nothing here makes the cycle or the
// trace writer wait. A wake-up is a post to this thread, so that the
// writer's thread pays for one at most every kStreamTick (and none while no
// stream is open), however fast records come.
#include <boost/asio.hpp>

#include <atomic>
#include <memory>
#include <thread>
#include <unordered_map>

#include "inspector/api_router.hpp"
#include "inspector/http_server_config.hpp"
#include "inspector/record_ring.hpp"

namespace indigologd::inspector {

class HttpSession;

class HttpServer {
public:
    // The router and the ring must outlive the server.
    HttpServer(HttpServerConfig config, ApiRouter& router, RecordRing& ring);
    HttpServer(const HttpServer&) = delete;
    HttpServer& operator=(const HttpServer&) = delete;
    ~HttpServer();

    // Binds and listens, then serves on its own thread. Throws
    // std::runtime_error for an address that is not loopback, and
    // boost::system::system_error when the port cannot be bound.
    void start();
    // Closes the port and every connection, joins the thread. Idempotent.
    void stop();

    unsigned short port() const { return bound_port_.load(); }
    std::size_t connection_count() const { return connection_count_.load(); }
    const HttpServerConfig& config() const { return config_; }

    // Server thread (sessions): a session asks to become a live stream.
    bool admit_stream();
    void stream_closed() { --stream_count_; }

    static constexpr std::chrono::milliseconds kStreamTick{20};

private:
    void accept_next();
    void on_accept(const boost::system::error_code& error, boost::asio::ip::tcp::socket socket);
    void wake_streams();
    void pump_streams();
    void close_everything();

    HttpServerConfig config_;
    ApiRouter& router_;
    RecordRing& ring_;
    // Before io_: destroyed after it, so that sessions whose handlers die
    // with the io_context can still take themselves out.
    std::unordered_map<HttpSession*, std::weak_ptr<HttpSession>> sessions_;
    boost::asio::io_context io_;
    boost::asio::ip::tcp::acceptor acceptor_;
    boost::asio::steady_timer accept_retry_;
    std::thread thread_;
    std::atomic<unsigned short> bound_port_{0};
    std::atomic<std::size_t> connection_count_{0};
    std::atomic<std::size_t> stream_count_{0};
    boost::asio::steady_timer stream_tick_;
    bool started_ = false;
    bool stopped_ = false;
};

}  // namespace indigologd::inspector
