#pragma once
// What CLI11 does not say by itself (issue 12 item 8): an unknown option is
// named (CLI11 would take `--contrller x` for extra arguments and complain
// about the file `x`), and --help ends with the exit codes and the requests
// of the exogenous port. Header-only: only the executable links CLI11.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

namespace indigologd::cli {

inline std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// The message for the first `--name` of argv that is no option of app
// ("" when all are known), with the closest known option when near.
inline std::string unknown_option(const CLI::App& app, int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) continue;
        const std::string name = arg.substr(2, arg.find('=') == std::string::npos ? std::string::npos
                                                                                    : arg.find('=') - 2);
        std::string closest;
        std::size_t best = 3;  // suggest within two edits
        bool known = false;
        for (const CLI::Option* option : app.get_options()) {
            for (const std::string& long_name : option->get_lnames()) {
                if (long_name == name) known = true;
                const std::size_t d = edit_distance(name, long_name);
                if (d < best) best = d, closest = long_name;
            }
        }
        if (known) continue;
        return "unknown option --" + name + (closest.empty() ? "" : " (did you mean --" + closest + "?)");
    }
    return "";
}

inline std::string help_footer() {
    return "Exit codes: 0 the program finished or was stopped (a signal, halt on the port, halt/0 "
           "called by the application), 1 the program failed (no step possible: the reason is logged "
           "and in the trace's end record; or halt(N), N not 0), 2 bad usage or load error, 3 runtime "
           "fault (also a trace that cannot be written: full disk, closed stdout); --check: 0 nothing "
           "found, 1 findings, 2 load error.\n"
           "Signals: SIGINT, SIGTERM end the run cleanly (devices terminated, the trace's end record "
           "with status halted and the signal as reason); SIGHUP reopens the trace file (after "
           "logrotate moved it; the run goes on); SIGUSR1 writes a status snapshot to the log and a "
           "`status` record to the trace; SIGPIPE is ignored.\n"
           "Exogenous port (--exog-port): one line per exogenous action (a Prolog term), or a "
           "request: halt, abort, pause, resume, debug, status (docs/exog-port.md).";
}

}  // namespace indigologd::cli
