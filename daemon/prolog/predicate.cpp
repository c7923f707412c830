#include "prolog/predicate.hpp"

#include "prolog/frame.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"

namespace indigologd::prolog {

namespace {

bool is_step_interrupt(term_t exception) {
    static const functor_t interrupt = PL_new_functor(PL_new_atom("indigologd_interrupt"), 1);
    return PL_is_functor(exception, interrupt);
}

}  // namespace

Predicate::Predicate(const char* module, const char* name, int arity)
    : handle_(PL_predicate(name, arity, module)),
      arity_(arity),
      label_(std::string(module) + ":" + name + "/" + std::to_string(arity)) {}

bool Predicate::call(term_t args) const {
    qid_t qid = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG, handle_, args);
    if (!qid) throw PrologError("cannot open a query for " + label_);
    if (PL_next_solution(qid)) {
        PL_cut_query(qid);  // keeps the bindings of the first solution
        return true;
    }
    term_t exception = PL_exception(qid);
    if (!exception) {
        PL_cut_query(qid);
        return false;
    }
    // The step interrupt needs no copy: it is the commonest exception here
    // and every microsecond of leaving the step counts.
    if (is_step_interrupt(exception)) {
        PL_cut_query(qid);
        PL_clear_exception();
        throw PrologError("step interrupted", PrologError::Kind::interrupted);
    }
    // Copy the exception out before the query's frame goes, then clear it.
    record_t copy = PL_record(exception);
    PL_cut_query(qid);
    PL_clear_exception();
    Frame frame;
    term_t ex = PL_new_term_ref();
    PL_recorded(copy, ex);
    PL_erase(copy);
    throw PrologError(exception_message(ex));
}

std::string exception_message(term_t exception) {
    Frame frame;
    term_t args = PL_new_term_refs(2);
    put(args, exception);
    static const predicate_t message_text = PL_predicate("message_text", 2, "indigologd");
    qid_t qid = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG, message_text, args);
    std::string text;
    if (qid && PL_next_solution(qid)) text = text_of(args + 1, false);
    if (qid) PL_cut_query(qid);
    PL_clear_exception();
    if (text.empty()) text = text_of(exception);
    return text;
}

}  // namespace indigologd::prolog
