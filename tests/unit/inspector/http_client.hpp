#pragma once
// A blocking HTTP/1.1 client for the inspector's tests, over a plain POSIX
// socket, so that tests can send malformed, oversize or odd requests as
// bytes. Every read has a timeout: a test never hangs on a silent server.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <optional>
#include <string>

namespace indigologd::test {

struct HttpReply {
    int status = 0;
    std::map<std::string, std::string> headers;  // lower-case names
    std::string body;
};

class HttpClient {
public:
    explicit HttpClient(unsigned short port, const char* address = "127.0.0.1") {
        fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        timeval timeout{5, 0};
        ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(port);
        ::inet_pton(AF_INET, address, &addr.sin_addr);
        connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    }
    ~HttpClient() {
        if (fd_ >= 0) ::close(fd_);
    }
    HttpClient(const HttpClient&) = delete;
    HttpClient& operator=(const HttpClient&) = delete;

    bool connected() const { return connected_; }

    bool send_raw(const std::string& bytes) {
        std::size_t sent = 0;
        while (sent < bytes.size()) {
            const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
            if (n <= 0) return false;
            sent += static_cast<std::size_t>(n);
        }
        return true;
    }

    // One response (Content-Length bodies; without one, to the end).
    std::optional<HttpReply> read_reply() {
        std::size_t header_end;
        while ((header_end = buffer_.find("\r\n\r\n")) == std::string::npos)
            if (!fill()) return std::nullopt;
        HttpReply reply;
        const std::string head = buffer_.substr(0, header_end);
        buffer_.erase(0, header_end + 4);
        std::size_t line_end = head.find("\r\n");
        const std::string status_line = head.substr(0, line_end);
        if (status_line.size() < 12) return std::nullopt;
        reply.status = std::atoi(status_line.c_str() + 9);
        while (line_end != std::string::npos) {
            const std::size_t start = line_end + 2;
            line_end = head.find("\r\n", start);
            const std::string line = head.substr(start, line_end == std::string::npos ? std::string::npos : line_end - start);
            const std::size_t colon = line.find(':');
            if (colon == std::string::npos) continue;
            std::string name = line.substr(0, colon);
            for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            std::string value = line.substr(colon + 1);
            while (!value.empty() && value.front() == ' ') value.erase(0, 1);
            reply.headers[name] = value;
        }
        const auto length = reply.headers.find("content-length");
        if (length != reply.headers.end()) {
            const std::size_t size = std::strtoul(length->second.c_str(), nullptr, 10);
            while (buffer_.size() < size)
                if (!fill()) return std::nullopt;
            reply.body = buffer_.substr(0, size);
            buffer_.erase(0, size);
        } else if (reply.headers["content-type"] != "text/event-stream") {
            while (fill()) {
            }
            reply.body = std::move(buffer_);
            buffer_.clear();
        }
        return reply;
    }

    // For event streams: reads until `needle` has arrived; what came so far.
    std::string read_until(const std::string& needle) {
        while (buffer_.find(needle) == std::string::npos)
            if (!fill()) break;
        return buffer_;
    }

    // True when the server closed the connection (EOF) before the timeout.
    bool closed_by_server() {
        char byte;
        const ssize_t n = ::recv(fd_, &byte, 1, 0);
        if (n > 0) buffer_ += byte;
        return n == 0;
    }

    std::optional<HttpReply> request(const std::string& method, const std::string& target,
                                     const std::string& body = "", const std::string& extra_headers = "",
                                     const std::string& host = "127.0.0.1") {
        std::string text = method + " " + target + " HTTP/1.1\r\nHost: " + host + "\r\n" + extra_headers;
        if (!body.empty() || method == "POST") text += "Content-Length: " + std::to_string(body.size()) + "\r\n";
        text += "\r\n" + body;
        if (!send_raw(text)) return std::nullopt;
        return read_reply();
    }

private:
    bool fill() {
        char chunk[8192];
        const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
        if (n <= 0) return false;
        buffer_.append(chunk, static_cast<std::size_t>(n));
        return true;
    }

    int fd_ = -1;
    bool connected_ = false;
    std::string buffer_;
};

}  // namespace indigologd::test
