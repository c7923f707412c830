#include "wire/framing.hpp"

#include "wire/json_text.hpp"

#include <cerrno>
#include <algorithm>
#include <cstdlib>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "wire/term_text.hpp"

namespace indigologd::wire {

namespace {


bool parse_number(std::string_view text, long* out) {
    const std::string s(trim(text));
    if (s.empty()) return false;
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(s.c_str(), &end, 10);
    if (errno != 0 || end != s.c_str() + s.size()) return false;
    *out = value;
    return true;
}

Decoded refuse(std::string why) {
    Decoded d;
    d.error = std::move(why);
    return d;
}

Decoded accept(Message m) {
    Decoded d;
    d.ok = true;
    d.message = std::move(m);
    return d;
}

// The term text of a frame: without leading layout and the closing full stop.
std::string_view frame_term(std::string_view frame) {
    std::string_view t = trim(frame);
    if (!t.empty() && t.back() == '.') t.remove_suffix(1);
    return trim(t);
}

// The message of a legacy list `[Type, Args...]` or of a 2024-25 compound
// `type(Args...)`, once split; `wrapped` tells which (they differ in arity).
Decoded decode_parts(const std::string& type, const std::vector<std::string>& args, bool legacy) {
    Message m;
    auto arity_error = [&] { return refuse("wrong number of arguments for `" + type + "`"); };
    if (type == "execute") {
        m.type = MessageType::execute;
        // legacy: execute, N, T, C;  2024-25: execute(N, C)
        if (args.size() != (legacy ? 3u : 2u)) return arity_error();
        if (!parse_number(args[0], &m.number)) return refuse("action number is not an integer: " + args[0]);
        // The 2024-25 order carries no action type: every action may be a
        // sensing one there, so the device answers with its best outcome
        // (the EM ignores the outcome of an action that senses nothing).
        m.sensing_action = legacy ? leading_functor(args[1]) == "sensing" : true;
        m.text = args.back();
        return accept(std::move(m));
    }
    if (type == "sensing") {
        m.type = MessageType::sensing;
        // legacy: sensing, N, S;  2024-25: sensing(A, N, S) (or sensing(N, S))
        if (legacy ? args.size() != 2 : (args.size() != 3 && args.size() != 2)) return arity_error();
        const std::string& n = args.size() == 3 ? args[1] : args[0];
        if (!parse_number(n, &m.number)) return refuse("action number is not an integer: " + n);
        if (args.size() == 3) m.action = args[0];
        m.text = args.back();
        return accept(std::move(m));
    }
    if (type == "exog_action" || type == "exog") {
        m.type = MessageType::exog;
        if (args.size() != 1) return arity_error();
        m.text = args[0];
        return accept(std::move(m));
    }
    if (type == "terminate") {
        m.type = MessageType::terminate;
        if (!args.empty()) return arity_error();
        return accept(std::move(m));
    }
    return refuse("unknown message `" + type + "`");
}

// Codes and outcomes are data about the world: a variable in one (often an
// atom a legacy device wrote unquoted, `Open`) would be bound by whatever
// reads it next.
Decoded ground_only(Decoded d) {
    if (has_variable(d.message.text) || has_variable(d.message.action))
        return refuse("variable in a code or outcome (an unquoted capitalised atom?): " + d.message.text);
    return d;
}

Decoded decode_legacy(std::string_view term) {
    const std::vector<std::string> outer = split_bracketed(term);
    if (outer.size() != 2) return refuse("expected [Sender, Message]");
    const std::vector<std::string> inner = split_bracketed(outer[1]);
    if (inner.empty()) return refuse("expected the message as a list [Type, ...]");
    const std::string type = leading_functor(inner[0]);
    if (type.empty() || type != trim(inner[0])) return refuse("message type is not an atom: " + inner[0]);
    Decoded d = decode_parts(type, std::vector<std::string>(inner.begin() + 1, inner.end()), true);
    if (d.ok) {
        const std::string sender = leading_functor(outer[0]);
        d.message.device = sender.empty() ? outer[0] : sender;
    }
    return d;
}

Decoded decode_modern(std::string_view term) {
    const std::string type = leading_functor(term);
    if (type.empty()) return refuse("expected a message term such as execute(N, C)");
    if (type == term) return decode_parts(type, {}, false);
    if (term.front() == '\'') return refuse("quoted message name");
    const std::vector<std::string> args = split_bracketed(term.substr(type.size()));
    if (args.empty()) return refuse("expected arguments after `" + type + "`");
    return decode_parts(type, args, false);
}

std::size_t json_depth(std::string_view line) {
    std::size_t depth = 0, deepest = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

// The top-level members of a JSON object, as the decoder needs them: each
// value is a string, an integer, another number (kept as its JSON text) or
// something else. Device messages are flat objects of strings and integers;
// reading those by hand (flat_json) costs a fraction of building a DOM, and
// anything else goes through nlohmann-json (members_of) with the same result.
struct JsonValue {
    enum class Kind { string, integer, number, other };
    Kind kind = Kind::other;
    std::string text;  // string: its value; numbers: their JSON text
    long integer = 0;
};
using JsonMembers = std::vector<std::pair<std::string, JsonValue>>;

// The last member named `key`, as nlohmann-json keeps the last of duplicates.
const JsonValue* member(const JsonMembers& members, std::string_view key) {
    for (auto it = members.rbegin(); it != members.rend(); ++it)
        if (it->first == key) return &it->second;
    return nullptr;
}

// A string at `at` (just after its opening quote) without \u escapes,
// control characters or bytes beyond ASCII (those are nlohmann's to check).
bool flat_string(std::string_view line, std::size_t& at, std::string* out) {
    out->clear();
    while (at < line.size()) {
        const char c = line[at++];
        if (c == '"') return true;
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x80) return false;
        if (c != '\\') {
            out->push_back(c);
            continue;
        }
        if (at >= line.size()) return false;
        switch (line[at++]) {
            case '"': out->push_back('"'); break;
            case '\\': out->push_back('\\'); break;
            case '/': out->push_back('/'); break;
            case 'b': out->push_back('\b'); break;
            case 'f': out->push_back('\f'); break;
            case 'n': out->push_back('\n'); break;
            case 'r': out->push_back('\r'); break;
            case 't': out->push_back('\t'); break;
            default: return false;  // \u and anything else
        }
    }
    return false;
}

bool json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// `{"k": "v", "n": 12}`: true with its members when `line` is exactly one
// flat object of strings and integers (at most 18 digits); false for
// anything else, which may still be valid JSON.
bool flat_json(std::string_view line, JsonMembers* members) {
    std::size_t at = 0;
    const auto skip = [&] {
        while (at < line.size() && json_space(line[at])) ++at;
    };
    skip();
    if (at >= line.size() || line[at++] != '{') return false;
    skip();
    if (at < line.size() && line[at] == '}') {
        ++at;
    } else {
        for (;;) {
            skip();
            if (at >= line.size() || line[at++] != '"') return false;
            std::pair<std::string, JsonValue> entry;
            if (!flat_string(line, at, &entry.first)) return false;
            skip();
            if (at >= line.size() || line[at++] != ':') return false;
            skip();
            if (at >= line.size()) return false;
            JsonValue& value = entry.second;
            if (line[at] == '"') {
                ++at;
                value.kind = JsonValue::Kind::string;
                if (!flat_string(line, at, &value.text)) return false;
            } else {
                const std::size_t from = at;
                if (line[at] == '-') ++at;
                const std::size_t digits = at;
                while (at < line.size() && line[at] >= '0' && line[at] <= '9') ++at;
                const std::size_t count = at - digits;
                if (count == 0 || count > 18 || (count > 1 && line[digits] == '0')) return false;
                if (at < line.size() && (line[at] == '.' || line[at] == 'e' || line[at] == 'E')) return false;
                value.kind = JsonValue::Kind::integer;
                value.text.assign(line.substr(from, at - from));
                value.integer = std::strtol(value.text.c_str(), nullptr, 10);
                if (value.text == "-0") value.text = "0";  // as nlohmann prints it
            }
            members->push_back(std::move(entry));
            skip();
            if (at >= line.size()) return false;
            const char c = line[at++];
            if (c == '}') break;
            if (c != ',') return false;
        }
    }
    skip();
    return at == line.size();
}

// The members of any JSON text through nlohmann-json; false when it is not
// valid JSON, `*object` false when it is not an object.
bool members_of(std::string_view line, JsonMembers* members, bool* object) {
    const nlohmann::json j = nlohmann::json::parse(line.begin(), line.end(), nullptr, false);
    if (j.is_discarded()) return false;
    *object = j.is_object();
    if (!*object) return true;
    for (const auto& [key, v] : j.items()) {
        JsonValue value;
        if (v.is_string()) {
            value.kind = JsonValue::Kind::string;
            value.text = v.get<std::string>();
        } else if (v.is_number_integer()) {
            value.kind = JsonValue::Kind::integer;
            value.text = v.dump();
            value.integer = v.get<long>();
        } else if (v.is_number()) {
            value.kind = JsonValue::Kind::number;
            value.text = v.dump();
        }
        members->emplace_back(key, std::move(value));
    }
    return true;
}

// A term-text field of a JSON message; numbers are taken as their text.
bool json_term_field(const JsonMembers& j, const char* key, std::string* out) {
    const JsonValue* v = member(j, key);
    if (!v || v->kind == JsonValue::Kind::other) return false;
    *out = v->text;
    return true;
}

Decoded decode_json(std::string_view line, const FrameLimits& limits) {
    line = trim(line);
    JsonMembers j;
    if (limits.max_depth < 1 || !flat_json(line, &j)) {
        j.clear();
        if (json_depth(line) > limits.max_depth) return refuse("JSON nested too deeply");
        bool object = false;
        if (!members_of(line, &j, &object)) return refuse("not valid JSON");
        if (!object) return refuse("JSON message is not an object");
    }
    const JsonValue* type_it = member(j, "type");
    if (!type_it || type_it->kind != JsonValue::Kind::string) return refuse("JSON message without a string \"type\"");
    const std::string& type = type_it->text;
    Message m;
    auto number = [&]() -> bool {
        const JsonValue* it = member(j, "n");
        if (!it || it->kind != JsonValue::Kind::integer) return false;
        m.number = it->integer;
        return true;
    };
    if (type == "execute") {
        m.type = MessageType::execute;
        if (!number()) return refuse("execute without an integer \"n\"");
        if (!json_term_field(j, "code", &m.text)) return refuse("execute without a \"code\"");
        const JsonValue* t = member(j, "action_type");
        m.sensing_action = t && t->kind == JsonValue::Kind::string && t->text == "sensing";
    } else if (type == "sensing") {
        m.type = MessageType::sensing;
        if (!number()) return refuse("sensing without an integer \"n\"");
        if (!json_term_field(j, "outcome", &m.text)) return refuse("sensing without an \"outcome\"");
    } else if (type == "exog") {
        m.type = MessageType::exog;
        if (!json_term_field(j, "code", &m.text)) return refuse("exog without a \"code\"");
    } else if (type == "terminate") {
        m.type = MessageType::terminate;
    } else if (type == "hello") {
        m.type = MessageType::hello;
        const JsonValue* d = member(j, "device");
        if (!d || d->kind != JsonValue::Kind::string || d->text.empty())
            return refuse("hello without a \"device\" name");
        m.device = d->text;
        // The one-time secret the EM handed the device it started
        // (INDIGOLOGD_DEVICE_TOKEN); missing means empty, which the EM refuses.
        const JsonValue* t = member(j, "token");
        if (t) {
            if (t->kind != JsonValue::Kind::string) return refuse("hello with a \"token\" that is not a string");
            m.token = t->text;
        }
        return accept(std::move(m));
    } else {
        return refuse("unknown message type \"" + type + "\"");
    }
    if (m.type != MessageType::terminate) {
        const std::string why = check_term_syntax(m.text, limits.max_depth);
        if (!why.empty()) return refuse("bad term in JSON message: " + why);
    }
    return ground_only(accept(std::move(m)));
}

std::string sender_atom(const Message& m) { return quote_atom(m.device.empty() ? "unknown" : m.device); }

std::string encode_legacy(const Message& m) {
    const std::string head = "[" + sender_atom(m) + ",[";
    switch (m.type) {
        case MessageType::execute:
            return head + "execute," + std::to_string(m.number) + "," +
                   (m.sensing_action ? "sensing," : "nonsensing,") + m.text + "]].\n";
        case MessageType::sensing:
            return head + "sensing," + std::to_string(m.number) + "," + m.text + "]].\n";
        case MessageType::exog:
            return head + "exog_action," + m.text + "]].\n";
        case MessageType::terminate:
            return head + "terminate]].\n";
        case MessageType::hello:
            return {};
    }
    return {};
}

std::string encode_modern(const Message& m) {
    switch (m.type) {
        case MessageType::execute:
            return "execute(" + std::to_string(m.number) + ", " + m.text + "). ";
        case MessageType::sensing:
            return "sensing(" + (m.action.empty() ? std::string("unknown") : m.action) + ", " +
                   std::to_string(m.number) + ", " + m.text + "). ";
        case MessageType::exog:
            return "exog_action(" + m.text + "). ";
        case MessageType::terminate:
            return "terminate. ";
        case MessageType::hello:
            return {};
    }
    return {};
}

// The members in nlohmann-json's order (std::map: sorted by key), written
// by hand: the same bytes as encode_json_dom, for ASCII text.
bool encode_json_flat(const Message& m, std::string& out) {
    out.reserve(64 + m.text.size());
    switch (m.type) {
        case MessageType::execute:
            out += "{\"action_type\":";
            out += m.sensing_action ? "\"sensing\"" : "\"nonsensing\"";
            out += ",\"code\":";
            if (!append_json_string(out, m.text)) return false;
            out += ",\"n\":" + std::to_string(m.number) + ",\"type\":\"execute\"}\n";
            return true;
        case MessageType::sensing:
            out += "{\"n\":" + std::to_string(m.number) + ",\"outcome\":";
            if (!append_json_string(out, m.text)) return false;
            out += ",\"type\":\"sensing\"}\n";
            return true;
        case MessageType::exog:
            out += "{\"code\":";
            if (!append_json_string(out, m.text)) return false;
            out += ",\"type\":\"exog\"}\n";
            return true;
        case MessageType::terminate:
            out += "{\"type\":\"terminate\"}\n";
            return true;
        case MessageType::hello:
            return false;  // once per connection
    }
    return false;
}

std::string encode_json_dom(const Message& m) {
    nlohmann::json j;
    switch (m.type) {
        case MessageType::execute:
            j = {{"type", "execute"}, {"n", m.number},
                 {"action_type", m.sensing_action ? "sensing" : "nonsensing"}, {"code", m.text}};
            break;
        case MessageType::sensing:
            j = {{"type", "sensing"}, {"n", m.number}, {"outcome", m.text}};
            break;
        case MessageType::exog:
            j = {{"type", "exog"}, {"code", m.text}};
            break;
        case MessageType::terminate:
            j = {{"type", "terminate"}};
            break;
        case MessageType::hello:
            j = {{"type", "hello"}, {"device", m.device}};
            if (!m.token.empty()) j["token"] = m.token;
            break;
    }
    // Replacement keeps invalid UTF-8 from a device from throwing here.
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string encode_json(const Message& m) {
    std::string out;
    if (encode_json_flat(m, out)) return out;
    return encode_json_dom(m);
}

}  // namespace

const char* framing_name(Framing framing) {
    switch (framing) {
        case Framing::unknown: return "unknown";
        case Framing::legacy_term: return "legacy-term";
        case Framing::modern_term: return "term";
        case Framing::json_lines: return "json";
    }
    return "unknown";
}

const char* message_type_name(MessageType type) {
    switch (type) {
        case MessageType::execute: return "execute";
        case MessageType::sensing: return "sensing";
        case MessageType::exog: return "exog";
        case MessageType::terminate: return "terminate";
        case MessageType::hello: return "hello";
    }
    return "unknown";
}

Framing detect_framing(std::string_view bytes, bool* garbage) {
    if (garbage) *garbage = false;
    for (const char c : bytes) {
        if (is_layout_char(c)) continue;
        if (c == '[') return Framing::legacy_term;
        if (c == '{') return Framing::json_lines;
        if ((c >= 'a' && c <= 'z') || c == '\'') return Framing::modern_term;
        if (garbage) *garbage = true;
        return Framing::unknown;
    }
    return Framing::unknown;
}

FrameEnd find_frame_end(Framing framing, std::string_view bytes, const FrameLimits& limits,
                        TermScanProgress* progress) {
    FrameEnd end;
    if (framing == Framing::json_lines) {
        const std::size_t from = progress ? std::min(progress->offset, bytes.size()) : 0;
        const std::size_t nl = bytes.find('\n', from);
        if (nl != std::string_view::npos) {
            end.status = FrameEnd::Status::complete;
            end.length = nl + 1;
            if (progress) *progress = TermScanProgress{};
        } else if (progress) {
            progress->offset = bytes.size();
        }
        return end;
    }
    if (framing == Framing::unknown) return end;
    const TermScan scan = find_term_end(bytes, limits.max_depth, progress);
    switch (scan.status) {
        case TermScan::Status::complete:
            end.status = FrameEnd::Status::complete;
            end.length = scan.length;
            break;
        case TermScan::Status::incomplete: end.status = FrameEnd::Status::incomplete; break;
        case TermScan::Status::too_deep: end.status = FrameEnd::Status::too_deep; break;
    }
    return end;
}

Decoded decode_frame(Framing framing, std::string_view frame, const FrameLimits& limits) {
    if (frame.size() > limits.max_frame_bytes) return refuse("frame longer than the limit");
    if (framing == Framing::json_lines) return decode_json(frame, limits);
    if (framing == Framing::unknown) return refuse("framing not known");
    const std::string_view term = frame_term(frame);
    const std::string why = check_term_syntax(term, limits.max_depth);
    if (!why.empty()) return refuse(why);
    Decoded d = framing == Framing::legacy_term ? decode_legacy(term) : decode_modern(term);
    if (d.ok && (d.message.type == MessageType::execute || d.message.type == MessageType::exog ||
                 d.message.type == MessageType::sensing) && trim(d.message.text).empty())
        return refuse("empty code");
    return d.ok ? ground_only(std::move(d)) : d;
}

std::string encode_message(Framing framing, const Message& message) {
    switch (framing) {
        case Framing::legacy_term: return encode_legacy(message);
        case Framing::modern_term: return encode_modern(message);
        case Framing::json_lines: return encode_json(message);
        case Framing::unknown: return {};
    }
    return {};
}

}  // namespace indigologd::wire
