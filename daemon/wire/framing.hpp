#pragma once
// The device wire protocol (docs/devices.md) as pure functions: one message
// vocabulary, three framings. Bytes in, messages out, and back. No sockets,
// no Prolog: codes and outcomes stay term text, which the daemon later reads
// with SWI-Prolog's reader as data. Devices link this too.
#include <cstddef>
#include <string>
#include <string_view>

#include "wire/term_text.hpp"

namespace indigologd::wire {

enum class Framing {
    unknown,      // not decided yet (no significant byte seen)
    legacy_term,  // 2002-2015: `[Sender, [execute, N, T, C]].` + newline
    modern_term,  // 2024-25:   `execute(N, C). ` (full stop and a space)
    json_lines,   // one JSON object per line
};
const char* framing_name(Framing framing);

enum class MessageType { execute, sensing, exog, terminate, hello };
const char* message_type_name(MessageType type);

struct Message {
    MessageType type = MessageType::terminate;
    long number = 0;              // execute, sensing: the EM's action number
    bool sensing_action = false;  // execute: action type `sensing` (always, in the 2024-25 framing)
    std::string text;             // execute: code; sensing: outcome; exog: code (term text)
    std::string action;           // sensing in the 2024-25 framing: the action's code, if given
    std::string device;           // hello: device name; term frames: the sender, if any
    std::string token;            // hello: the secret the EM gave the device it started
};

struct FrameLimits {
    std::size_t max_frame_bytes = 64 * 1024;  // longer frames close the connection
    std::size_t max_depth = 100;              // bracket nesting inside one frame
};

// The framing the peer speaks, from its first significant byte: `[` legacy,
// `{` JSON, a lowercase letter or a quote 2024-25. `unknown` when only layout
// has been seen so far, or (with `*garbage` set) when the first significant
// byte fits no framing.
Framing detect_framing(std::string_view bytes, bool* garbage);

struct FrameEnd {
    enum class Status { complete, incomplete, too_deep };
    Status status = Status::incomplete;
    std::size_t length = 0;  // bytes of the first frame, terminator included
};

// Where the first frame of `bytes` ends (leading layout included in it).
// `progress` (optional) resumes the search over calls on a growing buffer.
FrameEnd find_frame_end(Framing framing, std::string_view bytes, const FrameLimits& limits,
                        TermScanProgress* progress = nullptr);

struct Decoded {
    bool ok = false;
    Message message;
    std::string error;  // why the frame was refused, when !ok
};

// One complete frame (as delimited by find_frame_end) to a message.
Decoded decode_frame(Framing framing, std::string_view frame, const FrameLimits& limits);

// A message to the bytes of one frame. The hello message exists only in the
// JSON framing: the term framings give an empty string for it.
std::string encode_message(Framing framing, const Message& message);

}  // namespace indigologd::wire
