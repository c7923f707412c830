#include "cycle/plain_term_line.hpp"

#include "prolog/plain_term_writer.hpp"

namespace indigologd::cycle {

namespace {

using prolog::name_char;
bool digit(char c) { return c >= '0' && c <= '9'; }

// Longer integers are left to the reader (big integers, the int64 edge).
constexpr std::size_t kMaxDigits = 18;

}  // namespace

std::optional<PlainTermLine> PlainTermLine::read(std::string_view line, std::size_t max_depth) {
    if (!line.empty() && line.back() == '.') line.remove_suffix(1);
    PlainTermLine plain;
    plain.text_ = line;
    if (!plain.term(0, max_depth) || plain.at_ != line.size()) return std::nullopt;
    return plain;
}

bool PlainTermLine::term(std::size_t depth, std::size_t max_depth) {
    std::string_view functor;
    if (!name(functor)) return false;
    const std::size_t index = nodes_.size();
    nodes_.push_back({Node::Kind::atom, functor, 0, 0});
    if (at_ == text_.size() || text_[at_] != '(') return true;
    // The reader's own bound (exog_port.pl): brackets deeper than max_depth.
    if (depth + 1 > max_depth) return false;
    ++at_;
    std::size_t arity = 0;
    for (;;) {
        if (at_ < text_.size() && (digit(text_[at_]) || text_[at_] == '-')) {
            std::int64_t value = 0;
            if (!integer(value)) return false;
            nodes_.push_back({Node::Kind::integer, {}, value, 0});
        } else if (!term(depth + 1, max_depth)) {
            return false;
        }
        ++arity;
        if (at_ == text_.size()) return false;
        if (text_[at_] == ')') break;
        if (text_[at_] != ',') return false;
        ++at_;
    }
    ++at_;
    nodes_[index].kind = Node::Kind::compound;
    nodes_[index].arity = arity;
    return true;
}

bool PlainTermLine::name(std::string_view& out) {
    const std::size_t start = at_;
    if (at_ == text_.size() || !prolog::name_start_char(text_[at_])) return false;
    while (at_ < text_.size() && name_char(text_[at_])) ++at_;
    out = text_.substr(start, at_ - start);
    return true;
}

bool PlainTermLine::integer(std::int64_t& out) {
    const bool negative = text_[at_] == '-';
    if (negative) ++at_;
    const std::size_t start = at_;
    while (at_ < text_.size() && digit(text_[at_])) ++at_;
    const std::size_t digits = at_ - start;
    // writeq/1 writes neither leading zeros nor -0: such a line's text is
    // not canonical, and 0'c, 0x1F, 1.5, 1e3 are the reader's to read.
    if (digits == 0 || digits > kMaxDigits) return false;
    if (text_[start] == '0' && (digits > 1 || negative)) return false;
    if (at_ < text_.size() && name_char(text_[at_])) return false;  // 1e3, 0x1, 12ab
    std::int64_t value = 0;
    for (std::size_t i = start; i < at_; ++i) value = value * 10 + (text_[i] - '0');
    out = negative ? -value : value;
    return true;
}

}  // namespace indigologd::cycle
