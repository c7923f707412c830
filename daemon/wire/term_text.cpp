#include "wire/term_text.hpp"

#include <algorithm>
#include <cstring>

namespace indigologd::wire {

namespace {

constexpr std::size_t npos = std::string_view::npos;

bool is_layout(unsigned char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_symbol_char(unsigned char c) {
    return c != 0 && std::strchr("+-*/\\^<>=~:.?@#&$", c) != nullptr;
}
// Bytes of a UTF-8 sequence count as letters: SWI accepts Unicode names.
bool is_alnum(unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c >= 0x80;
}
bool is_lower_start(unsigned char c) { return (c >= 'a' && c <= 'z') || c >= 0x80; }
bool is_digit(unsigned char c) { return c >= '0' && c <= '9'; }
bool is_open(char c) { return c == '(' || c == '[' || c == '{'; }
bool is_close(char c) { return c == ')' || c == ']' || c == '}'; }
char closer_of(char open) { return open == '(' ? ')' : open == '[' ? ']' : '}'; }

// The end (one past) of the quoted item opening at s[i], or npos when the
// bytes run out first. A quote at the very end of unfinished input might be
// the first half of a doubled quote, so it only counts as closing when the
// input is known to be complete. `inner`, when given, is where to go on
// reading inside the item (0: from its start), and is set to that point
// when the bytes run out.
std::size_t quoted_end(std::string_view s, std::size_t i, bool input_complete, std::size_t* inner = nullptr) {
    const char q = s[i];
    std::size_t j = inner && *inner > i ? *inner : i + 1;
    while (j < s.size()) {
        const char c = s[j];
        if (c == '\\') {
            if (j + 1 >= s.size()) break;
            j += 2;
            continue;
        }
        if (c == q) {
            if (j + 1 < s.size()) {
                if (s[j + 1] == q) {
                    j += 2;
                    continue;
                }
                return j + 1;
            }
            if (input_complete) return j + 1;
            break;
        }
        ++j;
    }
    if (inner) *inner = j;
    return npos;
}

// True when s[i] starts a 0'c character code (a number token's first digit).
bool starts_char_code(std::string_view s, std::size_t i) {
    return s[i] == '0' && i + 1 < s.size() && s[i + 1] == '\'' && (i == 0 || !is_alnum(s[i - 1]));
}

// The end of the 0'c code starting at s[i], or npos when more bytes are needed.
std::size_t char_code_end(std::string_view s, std::size_t i) {
    std::size_t j = i + 2;
    if (j >= s.size()) return npos;
    const unsigned char c = s[j];
    if (c == '\\') {
        if (j + 1 >= s.size()) return npos;
        const char e = s[j + 1];
        if (e == 'x' || (e >= '0' && e <= '7')) {  // \x41\ or \101\ style
            const std::size_t close = s.find('\\', j + 2);
            return close == npos ? npos : close + 1;
        }
        return j + 2;
    }
    if (c == '\'') {
        if (j + 1 >= s.size()) return npos;
        return s[j + 1] == '\'' ? j + 2 : j + 1;
    }
    std::size_t k = j + 1;
    if (c >= 0x80)
        while (k < s.size() && (static_cast<unsigned char>(s[k]) & 0xC0) == 0x80) ++k;
    return k;
}

bool is_alpha_operator(std::string_view name) {
    static const char* const names[] = {
        "is", "rem", "mod", "xor", "rdiv", "div", "as", "dynamic", "discontiguous",
        "initialization", "meta_predicate", "module_transparent", "multifile", "public",
        "thread_local", "thread_initialization", "volatile", "table"};
    for (const char* n : names)
        if (name == n) return true;
    return false;
}

std::string show_near(std::string_view text, std::size_t at) {
    std::string_view rest = text.substr(at, 24);
    return "near `" + std::string(rest) + "`";
}

}  // namespace

bool is_layout_char(char c) { return is_layout(static_cast<unsigned char>(c)); }

std::string_view trim(std::string_view text) {
    std::size_t b = 0, e = text.size();
    while (b < e && is_layout(text[b])) ++b;
    while (e > b && is_layout(text[e - 1])) --e;
    return text.substr(b, e - b);
}

TermScan find_term_end(std::string_view s, std::size_t max_depth, TermScanProgress* progress) {
    TermScanProgress local;
    TermScanProgress& at = progress ? *progress : local;
    std::size_t depth = at.depth;
    std::size_t i = std::min(at.offset, s.size());
    // Out of bytes: remember the scanner's state where the unfinished piece
    // begins, so that the next call reads only what is new.
    const auto incomplete = [&](std::size_t resume) {
        at.offset = resume;
        at.depth = depth;
        at.inner = 0;
        return TermScan{TermScan::Status::incomplete, 0};
    };
    const auto finished = [&](TermScan scan) {
        at = TermScanProgress{};
        return scan;
    };
    while (i < s.size()) {
        const unsigned char c = s[i];
        if (c == '\'' || c == '"' || c == '`') {
            std::size_t inner = i == at.offset ? at.inner : 0;
            const std::size_t end = quoted_end(s, i, false, &inner);
            if (end == npos) {
                TermScan scan = incomplete(i);
                at.inner = inner;
                return scan;
            }
            i = end;
            continue;
        }
        if (starts_char_code(s, i)) {
            const std::size_t end = char_code_end(s, i);
            if (end == npos) return incomplete(i);
            i = end;
            continue;
        }
        if (c == '0' && i + 1 >= s.size() && (i == 0 || !is_alnum(s[i - 1])))
            return incomplete(i);  // the next byte may make it a 0'c code
        if (is_open(c)) {
            if (++depth > max_depth) return finished({TermScan::Status::too_deep, 0});
        } else if (is_close(c)) {
            if (depth > 0) --depth;
        } else if (c == '.' && (i == 0 || !is_symbol_char(s[i - 1]))) {
            if (i + 1 >= s.size()) return incomplete(i);
            if (is_layout(s[i + 1])) return finished({TermScan::Status::complete, i + 2});
        } else if (is_symbol_char(c)) {
            // A run of symbol characters is one atom (`=..`): its dots never end a term.
            const std::size_t run = i;
            while (i + 1 < s.size() && is_symbol_char(s[i + 1])) ++i;
            if (i + 1 >= s.size()) return incomplete(run);
        }
        ++i;
    }
    return incomplete(s.size());
}

std::string check_term_syntax(std::string_view text, std::size_t max_depth) {
    enum class Prev { start, operand, operator_, open, comma };
    Prev prev = Prev::start;
    std::string stack;  // open brackets, innermost last
    std::size_t i = 0;
    const std::size_t n = text.size();
    // An opening bracket; false when it nests too deeply.
    auto open_group = [&](char bracket) {
        stack.push_back(bracket);
        prev = Prev::open;
        return stack.size() <= max_depth;
    };
    auto operand = [&](std::size_t at) -> std::string {
        if (prev == Prev::operand) return "two terms side by side (unquoted atom with a space?) " + show_near(text, at);
        prev = Prev::operand;
        return {};
    };
    while (i < n) {
        const unsigned char c = text[i];
        if (is_layout(c)) {
            ++i;
            continue;
        }
        std::string err;
        if (c == '\'' || c == '"' || c == '`') {
            const std::size_t end = quoted_end(text, i, true);
            if (end == npos) return "unclosed quote " + show_near(text, i);
            if (!(err = operand(i)).empty()) return err;
            i = end;
            if (c == '\'' && i < n && text[i] == '(') {  // 'quoted'(args)
                if (!open_group('(')) return "term nested too deeply";
                ++i;
            }
            continue;
        }
        if (is_digit(c)) {
            if (!(err = operand(i)).empty()) return err;
            if (starts_char_code(text, i)) {
                const std::size_t end = char_code_end(text, i);
                if (end == npos) return "unfinished character code " + show_near(text, i);
                i = end;
                continue;
            }
            while (i < n && is_alnum(text[i])) ++i;
            if (i + 1 < n && text[i] == '.' && is_digit(text[i + 1])) {
                ++i;
                while (i < n && is_alnum(text[i])) ++i;
                if (i < n && (text[i] == '+' || text[i] == '-') && (text[i - 1] == 'e' || text[i - 1] == 'E')) {
                    ++i;
                    while (i < n && is_digit(text[i])) ++i;
                }
            }
            continue;
        }
        if (is_alnum(c)) {  // name or variable
            const std::size_t start = i;
            while (i < n && is_alnum(text[i])) ++i;
            const std::string_view word = text.substr(start, i - start);
            if (i < n && text[i] == '(' && is_lower_start(c)) {  // functional notation
                if (!(err = operand(start)).empty()) return err;
                if (!open_group('(')) return "term nested too deeply";
                ++i;
                continue;
            }
            if (is_lower_start(c) && is_alpha_operator(word)) {
                prev = Prev::operator_;
                continue;
            }
            if (!(err = operand(start)).empty()) return err;
            continue;
        }
        if (is_open(c)) {
            if (prev == Prev::operand) return "unexpected bracket after a term " + show_near(text, i);
            if (!open_group(static_cast<char>(c))) return "term nested too deeply";
            ++i;
            continue;
        }
        if (is_close(c)) {
            if (stack.empty() || closer_of(stack.back()) != static_cast<char>(c))
                return std::string("unbalanced `") + static_cast<char>(c) + "` " + show_near(text, i);
            if (prev == Prev::comma) return "missing argument " + show_near(text, i);
            if (prev == Prev::open && c == ')') return "empty argument list " + show_near(text, i);
            stack.pop_back();
            prev = Prev::operand;
            ++i;
            continue;
        }
        if (c == ',') {
            if (prev == Prev::open || prev == Prev::comma || prev == Prev::start)
                return "missing argument " + show_near(text, i);
            prev = Prev::comma;
            ++i;
            continue;
        }
        if (c == '|' || c == ';' || is_symbol_char(c)) {
            if (is_symbol_char(c))
                while (i < n && is_symbol_char(text[i])) ++i;
            else
                ++i;
            if (i < n && text[i] == '(') {  // -(1), ;(a,b)
                if (!open_group('(')) return "term nested too deeply";
                ++i;
                continue;
            }
            prev = Prev::operator_;
            continue;
        }
        if (c == '!') {
            if (!(err = operand(i)).empty()) return err;
            ++i;
            continue;
        }
        return "unexpected character " + show_near(text, i);
    }
    if (!stack.empty()) return std::string("unclosed `") + stack.back() + "`";
    if (prev == Prev::start) return "empty term";
    if (prev == Prev::comma) return "term ends with a comma";
    return {};
}

bool has_variable(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size()) {
        const unsigned char c = text[i];
        if (c == '\'' || c == '"' || c == '`') {
            const std::size_t end = quoted_end(text, i, true);
            if (end == npos) return false;
            i = end;
        } else if (starts_char_code(text, i)) {
            const std::size_t end = char_code_end(text, i);
            if (end == npos) return false;
            i = end;
        } else if (is_alnum(c)) {
            if ((c >= 'A' && c <= 'Z') || c == '_') return true;
            while (i < text.size() && is_alnum(text[i])) ++i;  // a name or a number (0xFF)
        } else {
            ++i;
        }
    }
    return false;
}

std::vector<std::string> split_bracketed(std::string_view text) {
    text = trim(text);
    std::vector<std::string> items;
    if (text.size() < 2 || !is_open(text.front()) || text.back() != closer_of(text.front())) return items;
    std::size_t depth = 0;
    std::size_t item_start = 1;
    std::size_t i = 0;
    while (i < text.size()) {
        const unsigned char c = text[i];
        if (c == '\'' || c == '"' || c == '`') {
            const std::size_t end = quoted_end(text, i, true);
            if (end == npos) return {};
            i = end;
            continue;
        }
        if (starts_char_code(text, i)) {
            const std::size_t end = char_code_end(text, i);
            if (end == npos) return {};
            i = end;
            continue;
        }
        if (is_open(c)) {
            ++depth;
        } else if (is_close(c)) {
            if (depth == 0) return {};
            if (--depth == 0) {
                if (i != text.size() - 1) return {};  // the group closed before the end
                const std::string_view last = trim(text.substr(item_start, i - item_start));
                if (!last.empty() || !items.empty()) items.emplace_back(last);
            }
        } else if (c == ',' && depth == 1) {
            items.emplace_back(trim(text.substr(item_start, i - item_start)));
            item_start = i + 1;
        }
        ++i;
    }
    return items;
}

std::string leading_functor(std::string_view text) {
    text = trim(text);
    if (text.empty()) return {};
    if (text[0] == '\'') {
        const std::size_t end = quoted_end(text, 0, true);
        if (end == npos || (end < text.size() && text[end] != '(')) return {};
        std::string name;
        for (std::size_t i = 1; i + 1 < end; ++i) {
            if (text[i] == '\'' && text[i + 1] == '\'') ++i;
            name.push_back(text[i]);
        }
        return name;
    }
    if (!is_lower_start(text[0])) return {};
    std::size_t i = 0;
    while (i < text.size() && is_alnum(text[i])) ++i;
    if (i < text.size() && text[i] != '(') return {};
    return std::string(text.substr(0, i));
}

std::string quote_atom(std::string_view text) {
    bool plain = !text.empty() && text[0] >= 'a' && text[0] <= 'z';
    for (const char c : text)
        if (!is_alnum(c) || static_cast<unsigned char>(c) >= 0x80) plain = false;
    if (plain) return std::string(text);
    std::string quoted = "'";
    for (const char c : text) {
        if (c == '\'' || c == '\\') quoted.push_back('\\');
        if (c == '\n') {
            quoted += "\\n";
            continue;
        }
        quoted.push_back(c);
    }
    quoted.push_back('\'');
    return quoted;
}

}  // namespace indigologd::wire
