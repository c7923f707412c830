#include "wire/frame_decoder.hpp"

#include "wire/term_text.hpp"

namespace indigologd::wire {

FrameDecoder::FrameDecoder(FrameLimits limits, Framing framing) : limits_(limits), framing_(framing) {}

void FrameDecoder::feed(std::string_view bytes) {
    if (failed()) return;
    // Drop what was consumed before growing, so the buffer stays one frame big.
    if (start_ > 0 && (start_ == buffer_.size() || start_ > buffer_.size() / 2)) {
        buffer_.erase(0, start_);
        start_ = 0;
    }
    buffer_.append(bytes.data(), bytes.size());
}

void FrameDecoder::fail(std::string why) {
    failure_ = std::move(why);
    buffer_.clear();
    start_ = 0;
}

std::optional<FrameEvent> FrameDecoder::next() {
    while (!failed()) {
        while (start_ < buffer_.size() && is_layout_char(buffer_[start_])) ++start_;
        const std::string_view pending(buffer_.data() + start_, buffer_.size() - start_);
        if (pending.empty()) return std::nullopt;
        if (framing_ == Framing::unknown) {
            bool garbage = false;
            framing_ = detect_framing(pending, &garbage);
            if (garbage) {
                fail("first bytes fit no framing: `" + std::string(pending.substr(0, 16)) + "`");
                return std::nullopt;
            }
        }
        const FrameEnd end = find_frame_end(framing_, pending, limits_, &progress_);
        if (end.status == FrameEnd::Status::too_deep) {
            fail("frame nested deeper than " + std::to_string(limits_.max_depth));
            return std::nullopt;
        }
        if (end.status == FrameEnd::Status::incomplete) {
            if (pending.size() > limits_.max_frame_bytes)
                fail("frame longer than " + std::to_string(limits_.max_frame_bytes) + " bytes");
            return std::nullopt;
        }
        if (end.length > limits_.max_frame_bytes) {
            fail("frame longer than " + std::to_string(limits_.max_frame_bytes) + " bytes");
            return std::nullopt;
        }
        const std::string_view frame = pending.substr(0, end.length);
        start_ += end.length;
        FrameEvent event;
        event.frame = std::string(frame);
        const Decoded decoded = decode_frame(framing_, frame, limits_);
        if (decoded.ok) {
            event.kind = FrameEvent::Kind::message;
            event.message = decoded.message;
        } else {
            event.kind = FrameEvent::Kind::bad_frame;
            event.error = decoded.error;
        }
        return event;
    }
    return std::nullopt;
}

}  // namespace indigologd::wire
