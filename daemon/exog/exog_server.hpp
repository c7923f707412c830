#pragma once
// The exogenous-event port (docs/exog-port.md): a line-oriented TCP server on
// loopback that a person with `nc` or a script can feed exogenous events and
// system requests. It frames lines and enforces the limits of
// ExogServerConfig; what a line means is up to the ExogLineHandler it is
// given. It knows no Prolog and no cycle.
#include "wire/accept_backoff.hpp"
#include "exog/exog_line_handler.hpp"
#include "exog/exog_server_config.hpp"

#include <boost/asio.hpp>

#include <atomic>
#include <memory>
#include <thread>
#include <unordered_map>

namespace indigologd::exog {

class ExogSession;

class ExogServer {
public:
    // The handler must outlive the server; it is called on the server's thread.
    ExogServer(ExogServerConfig config, ExogLineHandler& handler);
    ExogServer(const ExogServer&) = delete;
    ExogServer& operator=(const ExogServer&) = delete;
    ~ExogServer();

    // Binds and listens (throws boost::system::system_error when the address
    // cannot be bound), then serves on a thread of its own.
    void start();
    // Closes the port and every connection, and joins the thread. Idempotent.
    void stop();

    // The port actually bound (useful with config port 0). 0 before start().
    unsigned short port() const { return bound_port_.load(); }
    // Connections being served now (refused ones not counted).
    std::size_t connection_count() const { return served_count_.load(); }
    const ExogServerConfig& config() const { return config_; }

private:
    void accept_next();
    void on_accept(const boost::system::error_code& error, boost::asio::ip::tcp::socket socket);
    void close_everything();

    ExogServerConfig config_;
    ExogLineHandler& handler_;
    boost::asio::io_context io_;
    boost::asio::ip::tcp::acceptor acceptor_;
    boost::asio::steady_timer accept_retry_;
    wire::AcceptBackoff backoff_;  // server thread only
    std::thread thread_;
    // Owned by the server's thread. Refused connections are here too (until
    // their error reply is out), so that stop() closes them as well.
    struct Connection {
        std::weak_ptr<ExogSession> session;
        bool served;  // false: refused, only its error reply is being sent
    };
    std::unordered_map<ExogSession*, Connection> connections_;
    std::atomic<unsigned short> bound_port_{0};
    std::atomic<std::size_t> served_count_{0};
    bool started_ = false;
    bool stopped_ = false;
};

}  // namespace indigologd::exog
