#include "prolog/plain_term_writer.hpp"

#include "prolog/frame.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"

namespace indigologd::prolog {

std::string PlainTermWriter::text(term_t term) {
    std::string out;
    if (write(term, out)) return out;
    return text_of(term);
}

bool PlainTermWriter::write(term_t term, std::string& out) { return write_term(term, out, 0); }

bool PlainTermWriter::write_term(term_t term, std::string& out, int depth) {
    if (depth > kMaxDepth) return false;
    switch (PL_term_type(term)) {
        case PL_ATOM: {
            atom_t name = 0;
            return PL_get_atom(term, &name) && plain_name(name, out);
        }
        case PL_INTEGER: {
            int64_t value = 0;
            if (!PL_get_int64(term, &value)) return false;  // a big integer
            out += std::to_string(value);
            return true;
        }
        case PL_TERM: {
            atom_t name = 0;
            size_t arity = 0;
            if (!PL_get_name_arity(term, &name, &arity) || !plain_name(name, out)) return false;
            out += '(';
            term_t arg = PL_new_term_ref();
            for (size_t i = 1; i <= arity; ++i) {
                if (i > 1) out += ',';
                if (!PL_get_arg(i, term, arg) || !write_term(arg, out, depth + 1)) return false;
            }
            out += ')';
            return true;
        }
        default:  // variables, floats, strings, lists, dicts, ...
            return false;
    }
}

bool PlainTermWriter::plain_name(atom_t name, std::string& out) {
    size_t length = 0;
    const char* chars = PL_atom_nchars(name, &length);
    if (!chars) return false;  // a wide-character name
    auto known = plain_names_.find(name);
    const bool plain = known != plain_names_.end() ? known->second : decide(name, chars, length);
    if (plain) out.append(chars, length);
    return plain;
}

bool PlainTermWriter::decide(atom_t name, const char* chars, size_t length) {
    bool plain = length > 0 && name_start_char(chars[0]);
    for (size_t i = 1; plain && i < length; ++i) plain = name_char(chars[i]);
    if (plain) {
        // writeq writes an operator functor in operator syntax (`a mod b`).
        Frame frame;
        term_t args = PL_new_term_refs(3);
        try {
            plain = PL_put_atom(args + 2, name) && !current_op_.call(args);
        } catch (const PrologError&) {
            plain = false;
        }
    }
    if (plain_names_.size() < kMaxNames) {
        PL_register_atom(name);
        plain_names_.emplace(name, plain);
    }
    return plain;
}

}  // namespace indigologd::prolog
