#include "cycle/plain_term.hpp"

#include <vector>

namespace indigologd::cycle {

bool put_plain_term(const PlainTermLine& plain, term_t out) {
    // Preorder nodes into a term: `open` holds the compounds whose
    // arguments are still being filled, with the next argument's index.
    struct Open {
        term_t term;
        std::size_t next;
        std::size_t arity;
    };
    std::vector<Open> open;
    for (const PlainTermLine::Node& node : plain.nodes()) {
        term_t target = out;
        if (!open.empty()) {
            target = PL_new_term_ref();
            if (!PL_get_arg(open.back().next, open.back().term, target)) return false;
        }
        bool put = false;
        switch (node.kind) {
            case PlainTermLine::Node::Kind::atom:
                put = PL_unify_atom_nchars(target, node.name.size(), node.name.data());
                break;
            case PlainTermLine::Node::Kind::integer:
                put = PL_unify_int64(target, node.integer);
                break;
            case PlainTermLine::Node::Kind::compound: {
                atom_t name = PL_new_atom_nchars(node.name.size(), node.name.data());
                put = PL_unify_functor(target, PL_new_functor(name, node.arity));
                PL_unregister_atom(name);
                break;
            }
        }
        if (!put) return false;
        if (!open.empty() && ++open.back().next > open.back().arity) open.pop_back();  // filled
        if (node.kind == PlainTermLine::Node::Kind::compound) open.push_back({target, 1, node.arity});
    }
    return true;
}

}  // namespace indigologd::cycle
