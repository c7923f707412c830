#include "cycle/app_check.hpp"

#include <SWI-Prolog.h>

#include "log/log.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"

namespace indigologd::cycle {

namespace {

constexpr int kGoOn = -1;
constexpr int kClean = 0;
constexpr int kFindings = 1;
constexpr int kUsage = 2;

std::vector<std::string> texts(term_t list) {
    std::vector<std::string> out;
    term_t tail = PL_copy_term_ref(list), head = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) {
        char* chars = nullptr;
        if (PL_get_chars(head, &chars, CVT_ATOM | CVT_STRING | REP_UTF8)) out.emplace_back(chars);
        else out.push_back(prolog::text_of(head));
    }
    return out;
}

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
    return out;
}

int run_check(std::ostream& out) {
    ensure_checks_loaded();
    prolog::Frame frame;
    static const prolog::Predicate check("app_check", "check_application", 1);
    static const prolog::Predicate lines("app_check", "finding_lines", 2);
    term_t args = PL_new_term_refs(2);
    if (!check.call(args)) throw prolog::PrologError("app_check:check_application/1 failed");
    if (!lines.call(args)) throw prolog::PrologError("app_check:finding_lines/2 failed");
    const std::vector<std::string> findings = texts(args + 1);
    for (const std::string& line : findings) out << line << "\n";
    bool open = false;
    const std::vector<std::string> controllers = offered_controllers(&open);
    out << "controllers offered: " << (controllers.empty() ? "none" : joined(controllers))
        << (open ? " (and what the application's main/0 accepts)" : "") << "\n";
    if (findings.empty()) out << "no findings\n";
    else out << findings.size() << (findings.size() == 1 ? " finding\n" : " findings\n");
    out.flush();
    return findings.empty() ? kClean : kFindings;
}

bool controller_offered(const std::string& text) {
    ensure_checks_loaded();
    prolog::Frame frame;
    static const prolog::Predicate offered("app_check", "controller_offered", 1);
    term_t args = PL_new_term_refs(1);
    if (!PL_put_string_chars(args, text.c_str())) return true;
    return offered.call(args);
}

// A text that does not read is left to the cycle, which reports it.
bool program_is_variable(const std::string& text) {
    prolog::Frame frame;
    term_t term = PL_new_term_ref();
    try {
        prolog::parse_term(text, term);
    } catch (const prolog::PrologError&) {
        return false;
    }
    return PL_is_variable(term);
}

}  // namespace

void ensure_checks_loaded() {
    static const prolog::Predicate load("indigologd", "load_checks", 0);
    static bool loaded = false;  // the cycle's and the main thread's calls do not overlap
    if (loaded) return;
    prolog::Frame frame;
    if (!load.call(0)) throw prolog::PrologError("cannot load prolog/check");
    loaded = true;
}

std::vector<std::string> offered_controllers(bool* open) {
    ensure_checks_loaded();
    prolog::Frame frame;
    static const prolog::Predicate controllers("app_check", "controllers", 2);
    term_t args = PL_new_term_refs(2);
    if (!controllers.call(args)) return {};
    if (open) {
        char* flag = nullptr;
        *open = PL_get_atom_chars(args + 1, &flag) && std::string(flag) == "true";
    }
    std::vector<std::string> out;
    term_t tail = PL_copy_term_ref(args), head = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) out.push_back(prolog::text_of(head));
    return out;
}

int check_before_run(const AppCheckOptions& options, std::ostream& out) {
    try {
        if (options.check) return run_check(out);
        if (options.list_controllers) {
            bool open = false;
            for (const std::string& name : offered_controllers(&open)) out << name << "\n";
            out.flush();
            if (open) log::info("controllers") << "the application's main/0 may accept other controllers";
            return kClean;
        }
        if (!options.program.empty() && program_is_variable(options.program)) {
            log::error("usage") << "--program " << options.program
                                << ": a variable is no program (write the program term itself)";
            return kUsage;
        }
        if (!options.controller.empty() && !controller_offered(options.controller)) {
            const std::vector<std::string> names = offered_controllers();
            log::error("usage") << "--controller " << options.controller
                                << ": the application has no such controller; "
                                << (names.empty() ? "it offers none" : "it offers: " + joined(names));
            return kUsage;
        }
    } catch (const prolog::PrologError& error) {
        log::error("check") << error.what();
        return kUsage;
    }
    return kGoOn;
}

}  // namespace indigologd::cycle
