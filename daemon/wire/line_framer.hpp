#pragma once
// Bytes from a socket in, complete lines out, without ever holding more than
// one line's worth of bytes: a peer that sends 10 MB without a newline costs
// max_line_bytes of memory and an error, not 10 MB.
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace indigologd::wire {

class LineFramer {
public:
    enum class Status {
        ok,             // every complete line was handed over
        stopped,        // the callback asked to stop; the rest is dropped
        line_too_long,  // a line exceeds max_line_bytes; the rest is dropped
    };
    // Returns false to stop framing (e.g. the connection is being closed).
    using LineCallback = std::function<bool(std::string_view line)>;

    explicit LineFramer(std::size_t max_line_bytes) : max_line_bytes_(max_line_bytes) {}

    // Frames `bytes` (any chunk of the stream). Lines are handed over without
    // their "\n" and without a "\r" before it (nc -C, telnet). After a status
    // other than ok the framer is spent and drops everything.
    Status feed(std::string_view bytes, const LineCallback& on_line);

    // End of stream: hands over a last line that had no newline, if any.
    Status finish(const LineCallback& on_line);

    // Bytes of the incomplete line held so far.
    std::size_t pending_bytes() const { return partial_.size(); }
    std::size_t max_line_bytes() const { return max_line_bytes_; }

private:
    Status deliver(std::string_view line, const LineCallback& on_line);

    std::size_t max_line_bytes_;
    std::string partial_;
    bool spent_ = false;
};

}  // namespace indigologd::wire
