#include "inspector/http_server.hpp"

#include <stdexcept>

#include "inspector/http_session.hpp"
#include "log/log.hpp"

namespace indigologd::inspector {

namespace asio = boost::asio;
using boost::system::error_code;

namespace {
constexpr std::string_view kLog = "inspector";
}  // namespace

HttpServer::HttpServer(HttpServerConfig config, ApiRouter& router, RecordRing& ring)
    : config_(std::move(config)),
      router_(router),
      ring_(ring),
      acceptor_(io_),
      accept_retry_(io_),
      stream_tick_(io_) {}

HttpServer::~HttpServer() { stop(); }

void HttpServer::start() {
    if (started_) return;
    const asio::ip::address address = asio::ip::make_address(config_.address);
    // The inspector can pause, halt and feed the agent: never off this machine.
    if (!address.is_loopback())
        throw std::runtime_error("the inspector listens on a loopback address only, not " + config_.address);
    const asio::ip::tcp::endpoint endpoint(address, config_.port);
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen(asio::socket_base::max_listen_connections);
    bound_port_ = acceptor_.local_endpoint().port();
    started_ = true;
    // From the writer's thread, under the ring's lock: a post, never a wait;
    // none while no stream would read it (re-armed at once then).
    ring_.on_append([this] {
        if (stream_count_.load() == 0) {
            ring_.rearm();
            return;
        }
        asio::post(io_, [this] { wake_streams(); });
    });
    accept_next();
    thread_ = std::thread([this] {
        try {
            io_.run();
        } catch (const std::exception& e) {
            log::error(kLog) << "inspector stopped: " << e.what();
        }
    });
    log::info(kLog) << "inspector listening on http://" << config_.address << ":" << port() << "/";
}

void HttpServer::stop() {
    if (!started_ || stopped_) return;
    stopped_ = true;
    ring_.on_append({});
    asio::post(io_, [this] { close_everything(); });
    if (thread_.joinable()) thread_.join();
}

bool HttpServer::admit_stream() {
    if (stream_count_ >= config_.max_streams) return false;
    ++stream_count_;
    return true;
}

void HttpServer::accept_next() {
    acceptor_.async_accept([this](const error_code& error, asio::ip::tcp::socket socket) {
        on_accept(error, std::move(socket));
    });
}

void HttpServer::on_accept(const error_code& error, asio::ip::tcp::socket socket) {
    if (error == asio::error::operation_aborted || !acceptor_.is_open()) return;
    if (error) {
        // Out of descriptors, say: try again a little later, not in a spin.
        log::warn(kLog) << "accept failed: " << error.message();
        accept_retry_.expires_after(std::chrono::milliseconds(200));
        accept_retry_.async_wait([this](const error_code& wait_error) {
            if (!wait_error && acceptor_.is_open()) accept_next();
        });
        return;
    }
    error_code peer_error;
    const asio::ip::tcp::endpoint peer = socket.remote_endpoint(peer_error);
    if (peer_error || !peer.address().is_loopback()) {
        log::warn(kLog) << "refused a connection from "
                        << (peer_error ? peer_error.message() : peer.address().to_string())
                        << ": loopback only";
        error_code ignored;
        socket.close(ignored);
        accept_next();
        return;
    }
    const bool serve = connection_count_.load() < config_.max_connections;
    auto session = std::make_shared<HttpSession>(std::move(socket), *this, router_, ring_, [this](HttpSession* gone) {
        sessions_.erase(gone);
        --connection_count_;
    });
    ++connection_count_;
    sessions_.emplace(session.get(), session);
    if (serve) {
        session->start();
    } else {
        log::warn(kLog) << "more than " << config_.max_connections << " connections: refused one";
        session->refuse("too many connections (at most " + std::to_string(config_.max_connections) + ")");
    }
    accept_next();
}

void HttpServer::wake_streams() {
    pump_streams();
    // Records that come within the tick are sent at its end, in one go; the
    // next record after it posts again.
    stream_tick_.expires_after(kStreamTick);
    stream_tick_.async_wait([this](const error_code& error) {
        if (error) return;
        ring_.rearm();
        pump_streams();
    });
}

void HttpServer::pump_streams() {
    std::vector<std::shared_ptr<HttpSession>> open;
    for (const auto& entry : sessions_)
        if (auto session = entry.second.lock()) open.push_back(std::move(session));
    for (const auto& session : open) session->wake();
}

void HttpServer::close_everything() {
    error_code ignored;
    acceptor_.close(ignored);
    accept_retry_.cancel();
    stream_tick_.cancel();
    std::vector<std::shared_ptr<HttpSession>> open;
    for (const auto& entry : sessions_)
        if (auto session = entry.second.lock()) open.push_back(std::move(session));
    for (const auto& session : open) session->close();
}

}  // namespace indigologd::inspector
