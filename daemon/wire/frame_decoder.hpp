#pragma once
// Incremental decoding of one connection's byte stream: bytes arrive in
// arbitrary pieces (partial frames, several frames per read); complete
// frames come out one at a time as messages or as refused frames. The
// framing is taken from the first significant bytes unless given. A frame
// over the size or depth limit, or bytes that fit no framing, make the
// decoder fail for good: the stream cannot be resynchronised, and the owner
// closes the connection with failure() as the logged reason.
#include <optional>
#include <string>
#include <string_view>

#include "wire/framing.hpp"

namespace indigologd::wire {

struct FrameEvent {
    enum class Kind { message, bad_frame };
    Kind kind = Kind::message;
    Message message;    // when kind == message
    std::string error;  // when kind == bad_frame
    std::string frame;  // the frame's bytes (for logs)
};

class FrameDecoder {
public:
    explicit FrameDecoder(FrameLimits limits = {}, Framing framing = Framing::unknown);

    void feed(std::string_view bytes);
    // The next complete frame, or nothing when more bytes are needed (or
    // the decoder has failed).
    std::optional<FrameEvent> next();

    Framing framing() const { return framing_; }
    bool failed() const { return !failure_.empty(); }
    const std::string& failure() const { return failure_; }
    std::size_t buffered() const { return buffer_.size() - start_; }

private:
    void fail(std::string why);

    FrameLimits limits_;
    Framing framing_;
    std::string buffer_;
    std::size_t start_ = 0;  // consumed prefix of buffer_, dropped lazily
    TermScanProgress progress_;  // how far the pending frame has been scanned
    std::string failure_;
};

}  // namespace indigologd::wire
