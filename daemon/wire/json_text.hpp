#pragma once
// JSON string text written by hand, byte for byte as nlohmann-json's dump()
// writes it: the device framing and the trace write one per message or
// record, where building a DOM to dump one string costs more than the rest.
#include <string>
#include <string_view>

namespace indigologd::wire {

// Appends `text` as a JSON string to `out`. Only for ASCII text: returns
// false, writing nothing, for text with bytes beyond ASCII, whose UTF-8 the
// caller leaves to nlohmann-json (which checks it).
bool append_json_string(std::string& out, std::string_view text);

}  // namespace indigologd::wire
