#include "exog/exog_server.hpp"

#include "exog/exog_session.hpp"
#include "log/log.hpp"

namespace indigologd::exog {

namespace asio = boost::asio;
using boost::system::error_code;

namespace {
constexpr std::string_view kLog = "exog";
}  // namespace

ExogServer::ExogServer(ExogServerConfig config, ExogLineHandler& handler)
    : config_(std::move(config)), handler_(handler), acceptor_(io_), accept_retry_(io_) {}

ExogServer::~ExogServer() { stop(); }

void ExogServer::start() {
    if (started_) return;
    const asio::ip::tcp::endpoint endpoint(asio::ip::make_address(config_.address), config_.port);
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen(asio::socket_base::max_listen_connections);
    bound_port_ = acceptor_.local_endpoint().port();
    started_ = true;
    accept_next();
    thread_ = std::thread([this] {
        try {
            io_.run();
        } catch (const std::exception& e) {
            // Nothing in a handler is meant to throw; if it does, the port dies
            // loudly and the rest of the daemon carries on.
            log::error(kLog) << "exogenous port stopped: " << e.what();
        }
    });
    log::info(kLog) << "exogenous port listening on " << config_.address << ":" << port();
}

void ExogServer::stop() {
    if (!started_ || stopped_) return;
    stopped_ = true;
    asio::post(io_, [this] { close_everything(); });
    if (thread_.joinable()) thread_.join();
}

void ExogServer::accept_next() {
    acceptor_.async_accept([this](const error_code& error, asio::ip::tcp::socket socket) {
        on_accept(error, std::move(socket));
    });
}

void ExogServer::on_accept(const error_code& error, asio::ip::tcp::socket socket) {
    if (error == asio::error::operation_aborted || !acceptor_.is_open()) return;
    if (error) {
        // Out of descriptors the same connection fails again at once: wait
        // (50 ms doubling to 1 s) and say so once in a while, not per try.
        const wire::AcceptBackoff::Retry retry = backoff_.failed();
        if (retry.log) {
            auto line = log::warn(kLog);
            line << "accept failed: " << error.message() << "; retrying in " << retry.delay.count() << " ms";
            if (retry.unlogged > 0) line << " (" << retry.unlogged << " more failures since the last line)";
        }
        accept_retry_.expires_after(retry.delay);
        accept_retry_.async_wait([this](const error_code& wait_error) {
            if (!wait_error && acceptor_.is_open()) accept_next();
        });
        return;
    }
    if (const long failures = backoff_.succeeded())
        log::info(kLog) << "accepting again after " << failures << " failed accept(s)";
    const bool serve = served_count_.load() < config_.max_connections;
    auto session = std::make_shared<ExogSession>(
        std::move(socket), handler_, config_, [this](ExogSession& closed) {
            const auto it = connections_.find(&closed);
            if (it == connections_.end()) return;
            if (it->second.served) --served_count_;
            connections_.erase(it);
        });
    connections_.emplace(session.get(), Connection{session, serve});
    if (serve) {
        ++served_count_;
        session->start();
    } else {
        log::warn(kLog) << session->peer() << ": more than " << config_.max_connections
                        << " connections, refused";
        session->refuse("error too many connections (at most " +
                        std::to_string(config_.max_connections) + ")");
    }
    accept_next();
}

void ExogServer::close_everything() {
    error_code ignored;
    acceptor_.close(ignored);
    accept_retry_.cancel();
    // close() calls back into connections_, so work on a copy.
    std::vector<std::shared_ptr<ExogSession>> open;
    for (const auto& entry : connections_) {
        if (auto session = entry.second.session.lock()) open.push_back(std::move(session));
    }
    for (const auto& session : open) session->close();
    connections_.clear();
}

}  // namespace indigologd::exog
