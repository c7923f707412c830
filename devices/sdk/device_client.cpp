#include "indigolog_device/device_client.hpp"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>
#include <netinet/in.h>
#include <netinet/tcp.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "wire/frame_decoder.hpp"
#include "wire/term_text.hpp"

namespace indigologd::devices {

namespace {
// Text no reader could take (`Hello World`), or with a variable (`Open`),
// which the EM refuses, goes as a quoted atom.
std::string as_term(const std::string& text) {
    if (wire::check_term_syntax(text, 64).empty() && !wire::has_variable(text)) return text;
    return wire::quote_atom(text);
}
}  // namespace

DeviceClient::DeviceClient(DeviceOptions options, std::string default_name)
    : options_(std::move(options)), name_(options_.name.empty() ? std::move(default_name) : options_.name) {
    // The secret of the EM that started us, for our hello only: taken out of
    // the environment so that nothing this device starts inherits it.
    if (const char* token = std::getenv(kTokenVariable)) {
        token_ = token;
        ::unsetenv(kTokenVariable);
    }
    // With a secret to show, say hello in JSON unless a framing is forced:
    // the EM refuses a JSON device without it, and takes a device speaking a
    // term framing only by the order of connections.
    if (!token_.empty() && options_.framing == wire::Framing::unknown) options_.framing = wire::Framing::json_lines;
}

DeviceClient::~DeviceClient() {
    if (fd_ >= 0) ::close(fd_);
}

void DeviceClient::connect() {
    if (options_.port == 0) throw std::runtime_error("no EM port given (port=P or --port P)");
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    const std::string port = std::to_string(options_.port);
    const int rc = ::getaddrinfo(options_.host.c_str(), port.c_str(), &hints, &found);
    if (rc != 0) throw std::runtime_error("cannot resolve " + options_.host + ": " + ::gai_strerror(rc));
    std::string last_error = "no address";
    for (addrinfo* a = found; a && fd_ < 0; a = a->ai_next) {
        const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
        if (fd < 0) continue;
        if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
            fd_ = fd;
            break;
        }
        last_error = std::strerror(errno);
        ::close(fd);
    }
    ::freeaddrinfo(found);
    if (fd_ < 0) throw std::runtime_error("cannot connect to the EM at " + options_.host + ":" + port + ": " + last_error);
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    if (options_.framing == wire::Framing::json_lines) {
        wire::Message hello;
        hello.type = wire::MessageType::hello;
        hello.device = name_;
        hello.token = token_;
        send(hello);
    }
}

wire::Framing DeviceClient::write_framing() const {
    if (options_.framing != wire::Framing::unknown) return options_.framing;
    return em_framing_ != wire::Framing::unknown ? em_framing_ : wire::Framing::legacy_term;
}

bool DeviceClient::send(const wire::Message& message) {
    std::lock_guard<std::mutex> lock(write_mutex_);
    if (fd_ < 0) return false;
    wire::Message m = message;
    if (m.device.empty()) m.device = name_;
    const std::string frame = wire::encode_message(write_framing(), m);
    std::size_t sent = 0;
    while (sent < frame.size()) {
        const ssize_t n = ::send(fd_, frame.data() + sent, frame.size() - sent, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        sent += static_cast<std::size_t>(n);
    }
    return true;
}

bool DeviceClient::report_exog(const std::string& code) {
    wire::Message m;
    m.type = wire::MessageType::exog;
    m.text = as_term(code);
    return send(m);
}

int DeviceClient::run() {
    wire::FrameDecoder decoder;
    char buffer[16 * 1024];
    for (;;) {
        const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            std::cerr << name_ << ": the EM closed the connection\n";
            return 1;
        }
        decoder.feed(std::string_view(buffer, static_cast<std::size_t>(n)));
        while (auto event = decoder.next()) {
            {
                std::lock_guard<std::mutex> lock(write_mutex_);
                em_framing_ = decoder.framing();
            }
            if (event->kind == wire::FrameEvent::Kind::bad_frame) {
                std::cerr << name_ << ": bad frame from the EM (" << event->error << "): " << event->frame << "\n";
                continue;
            }
            const wire::Message& m = event->message;
            if (m.type == wire::MessageType::terminate) return 0;
            if (m.type != wire::MessageType::execute) continue;
            ActionRequest request{m.number, m.text, m.sensing_action};
            wire::Message reply;
            reply.type = wire::MessageType::sensing;
            reply.number = m.number;
            reply.action = m.text;
            reply.text = handler_ ? handler_(request) : "ok";
            reply.text = as_term(reply.text);
            if (!send(reply)) return 1;
            if (executed_hook_) executed_hook_(request, reply.text);
        }
        if (decoder.failed()) {
            std::cerr << name_ << ": stream from the EM broken: " << decoder.failure() << "\n";
            return 1;
        }
    }
}

}  // namespace indigologd::devices
