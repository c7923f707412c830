#include "cycle/sensing_script.hpp"

#include "cycle/app_check.hpp"

#include <SWI-Prolog.h>

#include <map>
#include <stdexcept>

#include "log/log.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"

namespace indigologd::cycle {

namespace {

std::string chars_of(term_t term) {
    char* chars = nullptr;
    if (PL_get_chars(term, &chars, CVT_ATOM | CVT_STRING | REP_UTF8)) return chars;
    return prolog::text_of(term, false);
}

}  // namespace

void SensingScript::load(const std::string& path, em::InternalDevice& device) {
    path_ = path;
    try {
        ensure_checks_loaded();
    } catch (const prolog::PrologError& error) {
        throw std::runtime_error(error.what());
    }
    prolog::Frame frame;
    static const prolog::Predicate read("sensing_script", "read_sensing_script", 2);
    term_t args = PL_new_term_refs(2);
    if (!PL_put_atom_chars(args, path.c_str())) throw std::runtime_error("out of memory");
    try {
        if (!read.call(args)) throw std::runtime_error("cannot read sensing script " + path);
    } catch (const prolog::PrologError& error) {
        throw std::runtime_error(error.what());
    }
    term_t tail = PL_copy_term_ref(args + 1), pair = PL_new_term_ref(), field = PL_new_term_ref();
    std::vector<std::pair<std::string, std::string>> pairs;
    while (PL_get_list(tail, pair, tail)) {
        long line = 0;
        if (!PL_get_arg(1, pair, field) || !PL_get_long(field, &line)) continue;
        PL_get_arg(2, pair, field);
        const std::string action = chars_of(field);
        PL_get_arg(3, pair, field);
        const std::string outcome = chars_of(field);
        entries_.push_back({line, em::InternalDevice::normalize(action), action + " " + outcome});
        pairs.emplace_back(action, outcome);
    }
    for (const auto& [action, outcome] : pairs) device.add_outcome(action, outcome);
    log::debug("sensing") << entries_.size() << " outcomes from " << path;
}

void SensingScript::report_unconsumed(em::InternalDevice& device) const {
    std::map<std::string, std::size_t> left = device.remaining();
    if (left.empty()) return;
    // The outcomes of an action are taken in order: those left are its last lines.
    std::map<std::string, std::size_t> seen;
    std::map<std::string, std::size_t> total;
    for (const Entry& entry : entries_) ++total[entry.action];
    for (const Entry& entry : entries_) {
        const std::size_t index = seen[entry.action]++;
        auto it = left.find(entry.action);
        if (it != left.end() && index >= total[entry.action] - it->second)
            log::warn("sensing") << path_ << ":" << entry.line << ": never used: " << entry.text;
    }
}

}  // namespace indigologd::cycle
