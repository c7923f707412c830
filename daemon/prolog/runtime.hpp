#pragma once
#include <string>
#include <vector>

namespace indigologd::prolog {

// The embedded SWI-Prolog system: initialised once per process, on the thread
// that will run the cycle (its engine is the main engine), with SWI's default
// signal handling kept (blocking builtins stay interruptible).
class Runtime {
public:
    // Initialises libswipl and loads indigologd's own Prolog (prolog/indigologd.pl).
    // Idempotent. Throws PrologError when the system cannot start.
    static void initialize(const std::string& argv0);
    static bool initialized();

    // The folder of indigologd's Prolog sources: $INDIGOLOGD_HOME/prolog when
    // set; else, for an installed daemon, share/indigologd/prolog beside its
    // bin/ folder; else the source tree the daemon was built from.
    static std::string prolog_dir();

    // The saved state initialize() starts from (built with the daemon from
    // prolog_dir(): its compiled code), or "" when the sources are loaded:
    // no state, a source newer than it, another prolog_dir(), or
    // INDIGOLOGD_NO_STATE set.
    static std::string state_file();
    // Whether `state` exists and no .pl file under `dir` is newer.
    static bool state_is_current(const std::string& state, const std::string& dir);

    // Consults the user's files into module `user`. Every error Prolog reports
    // while loading (syntax errors, failed directives, ...) is collected; when
    // there is any, throws PrologError whose text lists them (file:line: message).
    static void load_user_files(const std::vector<std::string>& files);
};

}  // namespace indigologd::prolog
