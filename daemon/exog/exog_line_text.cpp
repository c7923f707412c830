#include "exog/exog_line_text.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace indigologd::exog {

namespace {

ExogLineText accepted(std::string text) { return {true, std::move(text), {}}; }
ExogLineText refused(std::string reason) { return {false, {}, std::move(reason)}; }

bool starts_as_json_object(std::string_view line) {
    const auto first = line.find_first_not_of(" \t");
    return first != std::string_view::npos && line[first] == '{';
}

}  // namespace

ExogLineText exog_line_text(std::string_view line) {
    if (!is_valid_utf8(line)) return refused("line is not valid UTF-8");
    if (!starts_as_json_object(line) || !nlohmann::json::accept(line)) {
        return accepted(std::string(line));
    }
    const auto json = nlohmann::json::parse(line);
    const auto exog = json.find("exog");
    if (exog == json.end() || !exog->is_string()) {
        return refused(R"(JSON line must be {"exog":"TERM"})");
    }
    return accepted(exog->get<std::string>());
}

bool is_valid_utf8(std::string_view bytes) {
    std::size_t i = 0;
    const std::size_t n = bytes.size();
    while (i < n) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        std::size_t extra;
        unsigned long code;
        if (c < 0x80) { ++i; continue; }
        if ((c & 0xE0) == 0xC0) { extra = 1; code = c & 0x1F; }
        else if ((c & 0xF0) == 0xE0) { extra = 2; code = c & 0x0F; }
        else if ((c & 0xF8) == 0xF0) { extra = 3; code = c & 0x07; }
        else return false;
        if (i + extra >= n) return false;  // truncated sequence
        for (std::size_t k = 1; k <= extra; ++k) {
            const auto cc = static_cast<unsigned char>(bytes[i + k]);
            if ((cc & 0xC0) != 0x80) return false;
            code = (code << 6) | (cc & 0x3F);
        }
        // Overlong forms, surrogates and code points beyond Unicode.
        static const unsigned long min_code[] = {0, 0x80, 0x800, 0x10000};
        if (code < min_code[extra] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
            return false;
        }
        i += extra + 1;
    }
    return true;
}

std::string line_excerpt(std::string_view line, std::size_t max_chars) {
    std::string out;
    std::size_t i = 0;
    for (; i < line.size() && out.size() < max_chars; ++i) {
        const auto c = static_cast<unsigned char>(line[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        }
    }
    if (i < line.size()) out += "... (" + std::to_string(line.size()) + " bytes)";
    return out;
}

}  // namespace indigologd::exog
