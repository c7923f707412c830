#include "simulator_script.hpp"

#include <fstream>
#include <stdexcept>

#include "wire/term_text.hpp"

namespace indigologd::devices {

namespace {

// Splits `look(3) on` into the action term and the outcome term: at the
// first top-level space where both sides read as terms.
bool split_pair(const std::string& line, std::string* action, std::string* outcome) {
    for (std::size_t at = line.find(' '); at != std::string::npos; at = line.find(' ', at + 1)) {
        const std::string left(wire::trim(std::string_view(line).substr(0, at)));
        const std::string right(wire::trim(std::string_view(line).substr(at + 1)));
        if (left.empty() || right.empty()) continue;
        if ((left == "*" || wire::check_term_syntax(left, 64).empty()) && wire::check_term_syntax(right, 64).empty()) {
            *action = left;
            *outcome = right;
            return true;
        }
    }
    return false;
}

}  // namespace

std::string SimulatorScript::normalize(const std::string& term) {
    std::string out;
    char quote = 0;
    for (std::size_t i = 0; i < term.size(); ++i) {
        const char c = term[i];
        if (quote) {
            out.push_back(c);
            if (c == '\\' && i + 1 < term.size()) out.push_back(term[++i]);
            else if (c == quote) quote = 0;
        } else if (c == '\'' || c == '"') {
            quote = c;
            out.push_back(c);
        } else if (c != ' ' && c != '\t') {
            out.push_back(c);
        }
    }
    return out;
}

void SimulatorScript::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open script");
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) add_line(line, path + ":" + std::to_string(number));
}

void SimulatorScript::add_line(const std::string& raw, const std::string& where) {
    std::string line(wire::trim(raw));
    if (line.empty() || line[0] == '%' || line[0] == '#') return;
    if (!line.empty() && line.back() == '.') line.pop_back();
    if (line[0] == '@') {
        const std::size_t space = line.find(' ');
        Exogenous e;
        try {
            e.after = std::stol(line.substr(1, space - 1));
        } catch (const std::exception&) {
            throw std::runtime_error(where + ": expected `@N code`");
        }
        e.code = space == std::string::npos ? "" : std::string(wire::trim(line.substr(space + 1)));
        if (e.code.empty() || !wire::check_term_syntax(e.code, 64).empty())
            throw std::runtime_error(where + ": expected `@N code` with a term as code");
        exogenous_.push_back(e);
        return;
    }
    Outcome o;
    if (!split_pair(line, &o.action, &o.outcome)) throw std::runtime_error(where + ": expected `action outcome`");
    o.action = o.action == "*" ? "*" : normalize(o.action);
    outcomes_.push_back(o);
}

std::optional<std::string> SimulatorScript::take_outcome(const std::string& code, bool any_allowed) {
    const std::string key = normalize(code);
    for (Outcome& o : outcomes_)
        if (!o.used && o.action == key) {
            o.used = true;
            return o.outcome;
        }
    if (!any_allowed) return std::nullopt;
    for (Outcome& o : outcomes_)
        if (!o.used && o.action == "*") {
            o.used = true;
            return o.outcome;
        }
    return std::nullopt;
}

std::vector<std::string> SimulatorScript::exogenous_after(long executed) const {
    std::vector<std::string> codes;
    for (const Exogenous& e : exogenous_)
        if (e.after == executed) codes.push_back(e.code);
    return codes;
}

}  // namespace indigologd::devices
