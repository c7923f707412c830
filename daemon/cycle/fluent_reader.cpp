#include "cycle/fluent_reader.hpp"

#include "prolog/frame.hpp"
#include "prolog/terms.hpp"

namespace indigologd::cycle {

nlohmann::ordered_json FluentReader::read(term_t history, const Each& each) const {
    prolog::Frame frame;
    nlohmann::ordered_json fluents = nlohmann::ordered_json::object();
    term_t args = PL_new_term_refs(2);
    prolog::put(args, history);
    if (!debug_snapshot_.call(args)) return fluents;
    term_t tail = PL_copy_term_ref(args + 1);
    term_t pair = PL_new_term_ref();
    term_t fluent = PL_new_term_ref();
    term_t value = PL_new_term_ref();
    while (PL_get_list(tail, pair, tail)) {
        if (!PL_get_arg(1, pair, fluent) || !PL_get_arg(2, pair, value)) continue;
        const std::string name = prolog::text_of(fluent);
        const std::string reading = prolog::text_of(value);
        if (each) each(name, reading);
        fluents[name] = reading;
    }
    return fluents;
}

}  // namespace indigologd::cycle
