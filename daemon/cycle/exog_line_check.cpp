#include "cycle/exog_line_check.hpp"

#include "cycle/plain_term.hpp"
#include "cycle/plain_term_line.hpp"

#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"
#include "prolog/thread_engine.hpp"

#include <SWI-Prolog.h>

namespace indigologd::cycle {

namespace {

// One engine per thread that calls the handler, for that thread's lifetime
// (PL_thread_destroy_engine must run on the thread that attached).
void ensure_engine() {
    thread_local prolog::ThreadEngine engine;
    (void)engine;
}

void put_string(term_t term, std::string_view text) {
    if (!PL_put_chars(term, PL_STRING | REP_UTF8, text.size(), text.data())) {
        throw prolog::PrologError("Prolog is out of stack");
    }
}

// exog_line/4 options: [max_length(L), max_depth(D)].
void put_options(term_t list, std::size_t max_length, std::size_t max_depth) {
    static const functor_t length_f = PL_new_functor(PL_new_atom("max_length"), 1);
    static const functor_t depth_f = PL_new_functor(PL_new_atom("max_depth"), 1);
    term_t length = PL_new_term_ref();
    term_t depth = PL_new_term_ref();
    term_t tail = PL_new_term_ref();
    PL_put_nil(tail);
    if (!PL_unify_term(length, PL_FUNCTOR, length_f, PL_INT64, static_cast<int64_t>(max_length)) ||
        !PL_unify_term(depth, PL_FUNCTOR, depth_f, PL_INT64, static_cast<int64_t>(max_depth))) {
        throw prolog::PrologError("Prolog is out of stack");
    }
    prolog::cons(tail, depth, tail);
    prolog::cons(tail, length, tail);
    prolog::put(list, tail);
}

}  // namespace

struct ExogLineCheck::Prolog {
    prolog::Predicate use_module{"user", "use_module", 1};
    prolog::Predicate exog_line{"exog_port", "exog_line", 4};
    prolog::Predicate plain_line_kind{"exog_port", "plain_line_kind", 2};
    prolog::Predicate current_functor{"system", "current_functor", 2};
};

ExogLineCheck::ExogLineCheck(std::string prolog_dir, std::size_t max_term_chars, std::size_t max_term_depth)
    : prolog_dir_(std::move(prolog_dir)), max_term_chars_(max_term_chars), max_term_depth_(max_term_depth) {}

ExogLineCheck::~ExogLineCheck() = default;

void ExogLineCheck::prepare() {
    ensure_engine();
    if (prolog_) return;
    auto lookups = std::make_unique<Prolog>();
    prolog::Frame frame;
    term_t file = PL_new_term_ref();
    const std::string path = prolog_dir_ + "/em/exog_port.pl";
    PL_put_atom_chars(file, path.c_str());
    if (!lookups->use_module.call(file)) throw prolog::PrologError("cannot load " + path);
    prolog_ = std::move(lookups);
}

ExogLineCheck::Decision ExogLineCheck::decide(std::string_view line) {
    prepare();
    // Most lines are plain (`ping(12)`): read here they cost a few
    // microseconds against the reader's tens (positions, the functor scan),
    // on the path of every event to a waiting or thinking agent.
    if (line.size() <= max_term_chars_) {
        if (std::optional<Decision> plain = decide_plain(line)) return *plain;
    }
    return decide_in_prolog(line);
}

std::optional<ExogLineCheck::Decision> ExogLineCheck::decide_plain(std::string_view line) {
    const std::optional<PlainTermLine> plain = PlainTermLine::read(line, max_term_depth_);
    if (!plain) return std::nullopt;
    const std::vector<PlainTermLine::Node>& nodes = plain->nodes();
    for (const PlainTermLine::Node& node : nodes) {
        if (node.kind == PlainTermLine::Node::Kind::compound && !functor_exists(node.name, node.arity))
            return std::nullopt;
    }
    prolog::Frame frame;
    term_t args = PL_new_term_refs(2);
    if (!put_plain_term(*plain, args)) return std::nullopt;  // out of stack: the full check reports it
    try {
        if (!prolog_->plain_line_kind.call(args)) return std::nullopt;
    } catch (const prolog::PrologError&) {
        return std::nullopt;  // the full check says why, as it always did
    }
    const std::string kind = prolog::atomic_text(args + 1);
    ++plain_decisions_;
    return Decision{kind, std::string(plain->text())};
}

bool ExogLineCheck::functor_exists(std::string_view name, std::size_t arity) {
    std::string key(name);
    key += '/';
    key += std::to_string(arity);
    if (made_functors_.count(key)) return true;
    prolog::Frame frame;
    term_t args = PL_new_term_refs(2);
    if (!PL_put_atom_nchars(args, name.size(), name.data()) ||
        !PL_put_int64(args + 1, static_cast<int64_t>(arity)))
        return false;
    bool exists = false;
    try {
        exists = prolog_->current_functor.call(args);
    } catch (const prolog::PrologError&) {
        return false;
    }
    if (exists) made_functors_.insert(std::move(key));
    return exists;
}

ExogLineCheck::Decision ExogLineCheck::decide_in_prolog(std::string_view line) {
    prepare();
    prolog::Frame frame;
    term_t args = PL_new_term_refs(4);
    put_string(args, line);
    put_options(args + 3, max_term_chars_, max_term_depth_);
    if (!prolog_->exog_line.call(args)) {
        // exog_line/4 is det by contract; failing is a bug on our side.
        throw prolog::PrologError("exog_port:exog_line/4 failed");
    }
    return {prolog::atomic_text(args + 1), prolog::atomic_text(args + 2)};
}

}  // namespace indigologd::cycle
