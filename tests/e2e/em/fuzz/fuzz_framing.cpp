// libFuzzer target for the device framing (daemon/wire/framing, frame_decoder,
// term_text). Built and run for a bounded time by ../fuzz_framing.sh.
// Properties checked besides "no crash, no sanitizer report":
//  - the decoder never holds more than one frame's worth of bytes;
//  - the same bytes give the same frames however they are split;
//  - a decoded message, encoded again in its framing, decodes to itself.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "wire/frame_decoder.hpp"
#include "wire/framing.hpp"

using namespace indigologd::wire;

namespace {

struct Seen {
    std::vector<std::string> frames;
    bool failed = false;
};

Seen decode(const std::string& bytes, std::size_t chunk, const FrameLimits& limits) {
    FrameDecoder decoder(limits);
    Seen seen;
    for (std::size_t at = 0; at < bytes.size(); at += chunk) {
        decoder.feed(std::string_view(bytes).substr(at, chunk));
        while (auto e = decoder.next()) {
            seen.frames.push_back(e->frame);
            if (e->kind == FrameEvent::Kind::message && e->message.type != MessageType::hello) {
                const std::string again = encode_message(decoder.framing(), e->message);
                const Decoded d = decode_frame(decoder.framing(), again, limits);
                if (!d.ok || d.message.type != e->message.type || d.message.text != e->message.text ||
                    d.message.number != e->message.number)
                    std::abort();
            }
        }
        if (decoder.buffered() > limits.max_frame_bytes + chunk) std::abort();
    }
    seen.failed = decoder.failed();
    return seen;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    FrameLimits limits;
    limits.max_frame_bytes = 512;
    limits.max_depth = 20;
    const std::size_t chunk = 1 + data[0] % 7;
    const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    const Seen whole = decode(bytes, bytes.size() + 1, limits);
    const Seen split = decode(bytes, chunk, limits);
    // Splitting may only change where a failing stream stops.
    if (!whole.failed && !split.failed && whole.frames != split.frames) std::abort();
    for (Framing f : {Framing::legacy_term, Framing::modern_term, Framing::json_lines}) decode_frame(f, bytes, limits);
    return 0;
}
