#include "prolog/runtime.hpp"

#include <SWI-Prolog.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"

namespace indigologd::prolog {

namespace {
bool g_initialized = false;

void consult_system_file(const std::string& path) {
    Frame frame;
    static const Predicate consult("user", "consult", 1);
    term_t args = PL_new_term_refs(1);
    PL_put_atom_chars(args, path.c_str());
    if (!consult.call(args)) throw PrologError("cannot load " + path);
}

// An installed daemon (PREFIX/bin/indigologd) finds its Prolog sources in
// PREFIX/share/indigologd/prolog, wherever PREFIX is: the tree may be moved
// or unpacked from a package into any root.
std::string installed_prolog_dir() {
    std::error_code error;
    const auto executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) return {};
    const auto dir = executable.parent_path().parent_path() / "share" / "indigologd" / "prolog";
    if (!std::filesystem::exists(dir / "indigologd.pl", error)) return {};
    return dir.string();
}
}  // namespace

std::string Runtime::prolog_dir() {
    if (const char* home = std::getenv("INDIGOLOGD_HOME"); home && *home)
        return std::string(home) + "/prolog";
    static const std::string installed = installed_prolog_dir();
    if (!installed.empty()) return installed;
    return INDIGOLOGD_PROLOG_DIR;
}

bool Runtime::state_is_current(const std::string& state, const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code error;
    if (!fs::is_regular_file(state, error) || fs::file_size(state, error) == 0 || error) return false;
    const fs::file_time_type saved = fs::last_write_time(state, error);
    if (error) return false;
    // A source edited (or checked out) after the state was saved: the
    // sources win, as if there were no state. Rebuilding saves a new one.
    fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, error), end;
    if (error) return false;
    for (; it != end; it.increment(error)) {
        if (error) return false;
        if (it->path().extension() != ".pl" || !it->is_regular_file(error)) continue;
        if (it->last_write_time(error) > saved || error) return false;
    }
    return true;
}

std::string Runtime::state_file() {
#ifdef INDIGOLOGD_STATE_FILE
    if (const char* off = std::getenv("INDIGOLOGD_NO_STATE"); off && *off) return {};
    // The state holds the build's source tree (its paths, its code): only
    // a daemon that reads that tree may use it.
    if (prolog_dir() != INDIGOLOGD_PROLOG_DIR) return {};
    static const std::string current =
        state_is_current(INDIGOLOGD_STATE_FILE, INDIGOLOGD_PROLOG_DIR) ? INDIGOLOGD_STATE_FILE : "";
    return current;
#else
    return {};
#endif
}

void Runtime::initialize(const std::string& argv0) {
    if (g_initialized) return;
    std::string program = argv0.empty() ? "indigologd" : argv0;
    // -q: no banner; --no-packs: a daemon does not pick up the user's packs.
    // -x: the saved state of prolog/indigologd.pl (compiled at build time)
    // instead of SWI's boot file and then compiling the sources.
    const std::string state = state_file();
    std::vector<const char*> args{program.c_str()};
    if (!state.empty()) {
        args.push_back("-x");
        args.push_back(state.c_str());
    }
    args.push_back("-q");
    args.push_back("--no-packs");
    const int argc = static_cast<int>(args.size());
    args.push_back(nullptr);
    if (!PL_initialise(argc, const_cast<char**>(args.data())))
        throw PrologError("cannot initialise the embedded SWI-Prolog");
    g_initialized = true;
    if (state.empty()) consult_system_file(prolog_dir() + "/indigologd.pl");
}

bool Runtime::initialized() { return g_initialized; }

void Runtime::load_user_files(const std::vector<std::string>& files) {
    Frame frame;
    static const Predicate load("indigologd", "load_application", 2);
    term_t args = PL_new_term_refs(2);
    term_t list = PL_new_term_ref();
    PL_put_nil(list);
    for (auto it = files.rbegin(); it != files.rend(); ++it) {
        term_t head = PL_new_term_ref();
        PL_put_atom_chars(head, it->c_str());
        cons(list, head, list);
    }
    put(args, list);
    if (!load.call(args)) throw PrologError("loading failed");
    // args+1 is a list of error texts; empty when all went well.
    term_t tail = PL_copy_term_ref(args + 1);
    term_t head = PL_new_term_ref();
    std::string report;
    while (PL_get_list(tail, head, tail)) {
        if (!report.empty()) report += "\n";
        report += text_of(head, false);
    }
    if (!report.empty()) throw PrologError(report);
}

}  // namespace indigologd::prolog
