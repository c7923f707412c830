#include "broker/publish_code.hpp"

#include "broker/topic_filter.hpp"
#include "wire/term_text.hpp"

namespace indigologd::broker {

std::optional<std::string> unquote_atom(std::string_view text) {
    if (text.size() < 2 || text.front() != '\'' || text.back() != '\'') {
        if (!text.empty() && text.front() == '\'') return std::nullopt;
        return std::string(text);
    }
    std::string out;
    const std::string_view body = text.substr(1, text.size() - 2);
    for (std::size_t i = 0; i < body.size(); ++i) {
        const char c = body[i];
        if (c == '\'') {
            if (i + 1 < body.size() && body[i + 1] == '\'') {
                out += '\'';
                ++i;
                continue;
            }
            return std::nullopt;  // a lone quote inside: not one atom
        }
        if (c != '\\') {
            out += c;
            continue;
        }
        if (i + 1 >= body.size()) return std::nullopt;
        switch (body[++i]) {
            case '\\': out += '\\'; break;
            case '\'': out += '\''; break;
            case '"': out += '"'; break;
            case 'n': out += '\n'; break;
            case 't': out += '\t'; break;
            default: return std::nullopt;
        }
    }
    return out;
}

std::optional<PublishCode> parse_publish_code(std::string_view code, std::string& why) {
    constexpr std::string_view kName = "mqtt_publish";
    const std::string_view text = wire::trim(code);
    if (wire::leading_functor(text) != kName || text.size() <= kName.size() || text[kName.size()] != '(') {
        why = "not an mqtt_publish(Topic, Payload) code: " + std::string(text.substr(0, 200));
        return std::nullopt;
    }
    const std::vector<std::string> items = wire::split_bracketed(text.substr(kName.size()));
    if (items.size() != 2) {
        why = "mqtt_publish/2 expects a topic and a payload: " + std::string(text.substr(0, 200));
        return std::nullopt;
    }
    std::optional<std::string> topic = unquote_atom(items[0]);
    if (!topic) {
        why = "the topic " + items[0] + " is not a plain atom";
        return std::nullopt;
    }
    if (const std::string problem = topic_problem(*topic); !problem.empty()) {
        why = "cannot publish on the topic `" + *topic + "`: " + problem;
        return std::nullopt;
    }
    if (items[1].empty()) {
        why = "empty payload";
        return std::nullopt;
    }
    if (wire::has_variable(items[1])) {
        why = "the payload " + items[1] + " is not ground";
        return std::nullopt;
    }
    return PublishCode{std::move(*topic), items[1]};
}

}  // namespace indigologd::broker
