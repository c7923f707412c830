// indigologd: runs an IndiGolog application online. CLI11 -> options -> run.
#include <SWI-Prolog.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "broker/broker_client.hpp"
#include "broker/broker_device.hpp"
#include "broker/topic_filter.hpp"
#include "cli/help_extras.hpp"
#include "cycle/app_check.hpp"
#include "cycle/cycle.hpp"
#include "cycle/exog_port_handler.hpp"
#include "cycle/exog_queue.hpp"
#include "cycle/mqtt_message_handler.hpp"
#include "cycle/inspector_bridge.hpp"
#include "cycle/inspector_feed.hpp"
#include "cycle/sensing_script.hpp"
#include "exog/exog_server.hpp"
#include "journal/app_identity.hpp"
#include "journal/cycle_journal.hpp"
#include "journal/journal_reader.hpp"
#include "journal/journal_sink.hpp"
#include "em/environment_manager.hpp"
#include "em/internal_device.hpp"
#include "inspector/inspector.hpp"
#include "log/log.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/runtime.hpp"
#include "prolog/terms.hpp"
#include "trace/trace_writer.hpp"

namespace {

using namespace indigologd;

constexpr int kExitFailed = 1;  // the program failed (or called halt(N), N != 0)
constexpr int kExitUsage = 2;  // bad usage or load error
constexpr int kExitFault = 3;  // runtime fault

struct Options {
    std::vector<std::string> files;
    cycle::CycleOptions cycle;
    std::string projector;
    std::string roll;
    std::string sensing_script;
    int em_port = -1;  // not given: the application's address, else any free port
    std::vector<std::string> devices;  // --device NAME=COMMAND
    std::vector<std::string> routes;   // --route ACTION_PATTERN=NAME
    double action_timeout = 30;        // seconds; 0: no limit
    std::string trace_path;
    bool trace_append = false;  // --trace-append: add to the file instead of emptying it
    std::string journal_path;   // --journal: the write-ahead journal (docs/journal.md)
    bool resume = false;        // --resume: start from the journal
    long journal_compact = 10000;  // --journal-compact: records between snapshots; 0: never
    std::string log_level = "info";
    int exog_port = -1;  // off unless given
    int http_port = -1;  // the inspector (issue 14): off unless given
    exog::ExogServerConfig exog_limits;
    double exog_idle_timeout = 300;  // seconds; 0: never
    cycle::AppCheckOptions checks;  // --check, --list-controllers (issue 12)
    std::string mqtt;        // --mqtt HOST:PORT (issue 16); empty: no broker
    std::string agent_name;  // --agent-name; default: the first file's base name
};

void add_options(CLI::App& app, Options& options) {
    app.add_option("FILE", options.files,
                   "Application files: a legacy main file, or a domain file defining proc(main, P)")
        ->required()
        ->check(CLI::ExistingFile);

    const char* program = "Program";
    CLI::Option* controller = app.add_option("--controller", options.cycle.controller,
                   "Controller to run: asserts controller(X) (legacy main files), "
                   "or runs proc(control(X), P) of the newer generation")
        ->group(program);
    app.add_option("--program", options.cycle.program,
                   "Run this program term instead of the application's main")
        ->group(program)
        ->excludes(controller);  // --program runs its term whatever the controller: refuse both
    app.add_flag("--check", options.checks.check,
                 "Load the application and report what would make it fail (undeclared actions, "
                 "missing poss/2 or initial values, names that are no action, procedure, fluent or "
                 "construct), with file:line; run nothing. Exit 0 clean, 1 findings, 2 load error")
        ->group(program);
    app.add_flag("--list-controllers", options.checks.list_controllers,
                 "Print the controllers the application offers (control(X), mainControl(N)) and exit")
        ->group(program);
    app.add_option("--projector", options.projector, "Projector: bat or know (default: bat)")
        ->check(CLI::IsMember({"bat", "know"}))
        ->group(program);
    app.add_option("--roll", options.roll,
                   "Progression: L,M,N (may roll past L actions, must past M, keep N) or off "
                   "(default: the domain's roll_parameters/3, else indigologd's own policy)")
        ->group(program);

    app.add_option("--sensing", options.sensing_script,
                   "Sensing outcomes for the internal device: `Action Outcome` per line, each a Prolog term; "
                   "checked against the domain's sensing actions (file:line, exit 2); unused lines are reported")
        ->check(CLI::ExistingFile)
        ->group("Devices");
    app.add_option("--em-port", options.em_port,
                   "Port the environment manager listens on for devices, on 127.0.0.1 (0: any free port; "
                   "default: the application's server_port/1 or em_address/2, else any free port)")
        ->check(CLI::Range(0, 65535))
        ->group("Devices");
    app.add_option("--device", options.devices,
                   "Start a device manager, NAME=COMMAND (a shell command; host=H port=P is appended, "
                   "or replaces {host} and {port}); replaces the application's device of that name")
        ->group("Devices");
    app.add_option("--route", options.routes,
                   "Send the actions ACTION_PATTERN subsumes (a Prolog term: look(_)) to device NAME, "
                   "ACTION_PATTERN=NAME, before the application's how_to_execute/3 (repeatable, first "
                   "match wins); without it the only --device of an application with no "
                   "how_to_execute/3 gets every action")
        ->group("Devices");
    app.add_option("--action-timeout", options.action_timeout,
                   "Seconds to wait for a device's sensing outcome before the action fails (0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str()
        ->group("Devices");

    app.add_option("--exog-port", options.exog_port,
                   "Exogenous-event port on 127.0.0.1 for nc and scripts (docs/exog-port.md); "
                   "0 picks a free port, logged at start (default: off)")
        ->check(CLI::Range(0, 65535))
        ->group("Exogenous events");
    app.add_option("--exog-max-line", options.exog_limits.max_line_bytes,
                   "Longest line accepted on the exogenous port, in bytes; longer: error and close")
        ->check(CLI::PositiveNumber)
        ->capture_default_str()
        ->group("Exogenous events");
    app.add_option("--exog-max-connections", options.exog_limits.max_connections,
                   "Connections served at once on the exogenous port; more: error and close")
        ->check(CLI::PositiveNumber)
        ->capture_default_str()
        ->group("Exogenous events");
    app.add_option("--exog-rate", options.exog_limits.lines_per_second,
                   "Lines per second one connection may send (bursts of as many); faster: error "
                   "and close (0: no limit)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str()
        ->group("Exogenous events");
    app.add_option("--exog-idle-timeout", options.exog_idle_timeout,
                   "Seconds a connection to the exogenous port may go without a line before it is "
                   "told `error idle timeout` and closed (0: never)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str()
        ->group("Exogenous events");

    app.add_option("--mqtt", options.mqtt,
                   "Connect to the MQTT broker at HOST:PORT (docs/mqtt.md): mqtt_subscribe/1 topics become "
                   "exogenous events, mqtt_action/3 actions are published; status and trace on "
                   "indigologd/NAME/status (retained) and indigologd/NAME/trace")
        ->group("Team (MQTT)");
    app.add_option("--agent-name", options.agent_name,
                   "The agent's NAME on the broker (default: the first FILE's base name)")
        ->group("Team (MQTT)");

    const char* output = "Output";
    app.add_option("--trace", options.trace_path,
                   "Write the trace (JSON lines, docs/trace.md) to FILE, emptied first; - for stdout")
        ->group(output);
    app.add_flag("--trace-append", options.trace_append,
                 "Add to the --trace file instead of emptying it (each run begins with its start record)")
        ->group(output);
    CLI::Option* journal_option = app.add_option("--journal", options.journal_path,
                   "Write-ahead journal (JSON lines, docs/journal.md): every action before it is sent and "
                   "every port event before its ok, fdatasynced; emptied first unless --resume")
        ->group(output);
    app.add_flag("--resume", options.resume,
                 "Start from the --journal FILE of a run that crashed or stopped: its steps are replayed "
                 "(nothing sent), then the run goes on; no journal yet: a new run")
        ->needs(journal_option)
        ->group(output);
    app.add_option("--journal-compact", options.journal_compact,
                   "Compact the --journal every N records (a snapshot of the run replaces what it "
                   "stands for, so the file stays small and a resume replays at most N records); 0: never")
        ->check(CLI::NonNegativeNumber)
        ->needs(journal_option)
        ->group(output);
    app.add_option("--http-port", options.http_port,
                   "Serve the inspector, a live web page and JSON API of the running agent "
                   "(docs/inspector.md), on http://127.0.0.1:PORT/ (loopback only); 0 picks a free "
                   "port, logged at start (default: off)")
        ->check(CLI::Range(0, 65535))
        ->group(output);
    app.add_option("--log-level", options.log_level, "Logging on stderr: error, warn, info, debug")
        ->check(CLI::IsMember({"error", "warn", "info", "debug"}))
        ->capture_default_str()
        ->group(output);
}

// "L,M,N" -> roll(L,M,N); "off" -> off.
std::string roll_policy_term(const std::string& text) {
    if (text == "off" || text == "default") return text;
    int l = 0, m = 0, n = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%d,%d,%d%c", &l, &m, &n, &tail) != 3 || l < 0 || m < l || n < 0)
        throw CLI::ValidationError("--roll", "expected L,M,N with 0 <= L <= M and N >= 0, or off");
    return "roll(" + std::to_string(l) + "," + std::to_string(m) + "," + std::to_string(n) + ")";
}

// The application's files its loading brought in (indigologd:application_sources/1).
std::vector<std::string> application_sources() {
    prolog::Frame frame;
    prolog::Predicate sources("indigologd", "application_sources", 1);
    term_t args = PL_new_term_refs(1);
    if (!sources.call(args)) throw prolog::PrologError("indigologd:application_sources/1 failed");
    std::vector<std::string> files;
    term_t list = PL_copy_term_ref(args);
    term_t head = PL_new_term_ref();
    while (PL_get_list(list, head, list)) {
        char* chars = nullptr;
        if (PL_get_chars(head, &chars, CVT_ATOM | REP_UTF8)) files.emplace_back(chars);
    }
    return files;
}

void call_projector(const char* predicate, const std::string& argument_text) {
    prolog::Frame frame;
    prolog::Predicate target("projector", predicate, 1);
    term_t args = PL_new_term_refs(1);
    if (!PL_chars_to_term(argument_text.c_str(), args) || !target.call(args))
        throw prolog::PrologError(std::string("projector:") + predicate + "(" + argument_text +
                                  ") failed");
}

// Starts the devices the application asks for (execution_info:requested_devices/3)
// and those of --device, which win over the application's of the same name.
// A 2024-25 device with a standard name runs indigologd's own device
// executable (indigolog-NAME next to the daemon); any other runs the
// application's own load_device/3 clause.
void start_devices(em::EnvironmentManager& environment, const std::vector<std::string>& cli_devices) {
    std::vector<em::DeviceSpec> specs;
    for (const std::string& entry : cli_devices) {
        const std::size_t eq = entry.find('=');
        if (eq == 0 || eq == std::string::npos || eq + 1 == entry.size())
            throw std::runtime_error("--device expects NAME=COMMAND, not `" + entry + "`");
        specs.push_back({entry.substr(0, eq), entry.substr(eq + 1), em::DeviceSpec::AddressArgs::legacy,
                         wire::Framing::legacy_term});
    }
    const std::filesystem::path own_dir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
    prolog::Frame frame;
    const prolog::Predicate requested("execution_info", "requested_devices", 3);
    const prolog::Predicate launch("execution_info", "launch_device", 3);
    term_t args = PL_new_term_refs(3);
    if (!PL_put_atom_chars(args, environment.host().c_str()) || !PL_put_integer(args + 1, environment.port()) ||
        !requested.call(args))
        return;
    term_t list = PL_copy_term_ref(args + 2), item = PL_new_term_ref(), field = PL_new_term_ref();
    auto text = [&](int index) {
        char* chars = nullptr;
        if (!PL_get_arg(index, item, field) || !PL_get_chars(field, &chars, CVT_ATOM | CVT_STRING | REP_UTF8))
            return std::string();
        return std::string(chars);
    };
    std::vector<std::pair<em::DeviceSpec, bool>> app_specs;  // bool: launched by the application's clause
    while (PL_get_list(list, item, list)) {
        const std::string name = text(1), generation = text(2), command = text(3);
        const auto ours = own_dir / ("indigolog-" + name);
        if (generation == "legacy")
            app_specs.push_back({{name, command, em::DeviceSpec::AddressArgs::none, wire::Framing::legacy_term}, false});
        else if (std::filesystem::exists(ours))
            app_specs.push_back(
                {{name, ours.string(), em::DeviceSpec::AddressArgs::modern, wire::Framing::modern_term}, false});
        else
            app_specs.push_back({{name, "", em::DeviceSpec::AddressArgs::modern, wire::Framing::modern_term}, true});
    }
    for (const auto& app_spec : app_specs) {
        const em::DeviceSpec& spec = app_spec.first;
        const bool by_clause = app_spec.second;
        if (std::any_of(specs.begin(), specs.end(), [&](const em::DeviceSpec& s) { return s.name == spec.name; }))
            continue;
        const std::string name = spec.name;
        environment.start_device(spec, [&, name, by_clause] {
            if (!by_clause) return true;
            term_t launch_args = PL_new_term_refs(3);
            return PL_put_atom_chars(launch_args, name.c_str()) &&
                   PL_put_atom_chars(launch_args + 1, environment.host().c_str()) &&
                   PL_put_integer(launch_args + 2, environment.port()) && launch.call(launch_args);
        });
    }
    for (const em::DeviceSpec& spec : specs) environment.start_device(spec);
}

// --route PATTERN=NAME, in order, into execution_info's table. The pattern
// may hold `=` itself (set(x=1)=lamp): the device is after the last one.
// Throws CLI::ValidationError for a bad entry (exit 2).
std::vector<std::string> install_routes(const std::vector<std::string>& routes) {
    std::vector<std::string> names;
    const prolog::Predicate add("execution_info", "add_cli_route", 2);
    for (const std::string& entry : routes) {
        const std::size_t eq = entry.rfind('=');
        if (eq == 0 || eq == std::string::npos || eq + 1 == entry.size())
            throw CLI::ValidationError("--route", "expects ACTION_PATTERN=NAME, not `" + entry + "`");
        const std::string pattern = entry.substr(0, eq), name = entry.substr(eq + 1);
        prolog::Frame frame;
        term_t args = PL_new_term_refs(2);
        try {
            prolog::parse_term(pattern, args);
        } catch (const prolog::PrologError& error) {
            throw CLI::ValidationError("--route", "`" + pattern + "` is not a Prolog term: " + error.what());
        }
        if (!PL_put_atom_chars(args + 1, name.c_str()) || !add.call(args))
            throw CLI::ValidationError("--route", "cannot add the route " + entry);
        names.push_back(name);
    }
    return names;
}

// After the devices started: every --route names one of them (or
// `internal`); the one --device of a run with no other device gets the
// actions nothing else routes (execution_info:set_cli_default_device/1).
// Returns false, logged, for a route to a device that does not run.
bool settle_routes(const Options& options, const std::vector<std::string>& route_names,
                   const em::EnvironmentManager& environment) {
    const std::vector<std::string> running = environment.device_names();
    for (const std::string& name : route_names) {
        if (name == "internal" || std::find(running.begin(), running.end(), name) != running.end()) continue;
        std::string known = "internal";
        for (const std::string& device : running) known += ", " + device;
        log::error("usage") << "--route names the device `" << name << "`, which does not run (devices: " << known
                            << ")";
        return false;
    }
    if (options.devices.size() == 1 && running.size() == 1) {
        const std::string name = running.front();
        prolog::Frame frame;
        const prolog::Predicate set_default("execution_info", "set_cli_default_device", 1);
        term_t args = PL_new_term_refs(1);
        if (PL_put_atom_chars(args, name.c_str()) && set_default.call(args))
            log::info("em") << "actions no rule routes go to " << name << ", the only device";
    }
    return true;
}

// The port a legacy main file asks the environment manager to listen on
// (server_port/1, em_address/2); 0 when it names none.
int application_em_port() {
    prolog::Frame frame;
    const prolog::Predicate em_address("legacy_devices", "em_address", 2);
    term_t args = PL_new_term_refs(2);
    int port = 0;
    try {
        if (em_address.call(args) && PL_get_integer(args + 1, &port) && port > 0 && port <= 65535) return port;
    } catch (const prolog::PrologError& error) {
        log::warn("em") << "the application's EM address: " << error.what();
    }
    return 0;
}

// A legacy main file may choose its controller in Prolog (main/0 reading
// it from the terminal, an entry predicate such as CLIMA's golog1): that
// logic runs with the --controller text as its answer, after loading and
// before the devices start, since it may decide which devices run.
void run_controller_entry(const std::string& controller) {
    prolog::Frame frame;
    const prolog::Predicate choose("legacy_entry", "choose_controller", 1);
    term_t args = PL_new_term_refs(1);
    try {
        if (PL_put_atom_chars(args, controller.c_str())) choose.call(args);
    } catch (const prolog::PrologError& error) {
        log::warn("load") << "the application's entry for --controller " << controller << ": " << error.what();
    }
}

// Signals are taken by one thread with sigwait (blocked everywhere else,
// before any thread starts; device processes get the defaults back):
//   SIGINT, SIGTERM  end the run cleanly (status `halted`, exit 0);
//   SIGHUP           reopens the trace file (logrotate), the run goes on;
//   SIGUSR1          writes a status snapshot to the log and the trace;
//   SIGPIPE          ignored: a closed stdout is a trace write error (exit 3).
// What they act on is published here, under a lock, for as long as it lives.
// The lock is recursive: a trace record written under it may fail and call
// the trace's failure hook, which takes it again.
struct SignalTargets {
    std::recursive_mutex mutex;
    cycle::Cycle* cycle = nullptr;
    trace::TraceWriter* trace = nullptr;
    bool stop_before_run = false;  // a stop signal came while loading
    bool run_ended = false;
};
SignalTargets g_targets;
// The EM, while it lives: a stop releases an action a device holds.
std::atomic<em::EnvironmentManager*> g_environment{nullptr};

// halt/0 or halt/1 called by the application during the run (daemon_halt/1).
struct HaltRequest {
    bool requested = false;
    long status = 0;
};
HaltRequest g_halt;  // under g_targets.mutex

sigset_t handled_signals() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGUSR1}) sigaddset(&set, sig);
    return set;
}

const char* signal_name(int sig) {
    switch (sig) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        case SIGHUP: return "SIGHUP";
        case SIGUSR1: return "SIGUSR1";
    }
    return "a signal";
}

// Ends the run as soon as the cycle can (any thread; takes the lock).
void stop_run(const std::string& reason) {
    std::lock_guard<std::recursive_mutex> lock(g_targets.mutex);
    if (g_targets.trace) g_targets.trace->set_end_reason(reason);
    if (g_targets.cycle) g_targets.cycle->request_stop();
    else g_targets.stop_before_run = true;
}

// SIGUSR1: what the cycle is doing, to the log and (a `status` record) the trace.
void write_status_snapshot() {
    std::lock_guard<std::recursive_mutex> lock(g_targets.mutex);
    if (!g_targets.cycle) {
        log::info("status") << (g_targets.run_ended ? "the run has ended" : "loading the application: no run yet");
        return;
    }
    const cycle::CycleStatus status = g_targets.cycle->status();
    const char* doing = status.paused ? "paused" : status.waiting ? "waiting for an exogenous action"
                        : status.computing_step ? "computing a step" : "acting";
    std::string last;
    for (const std::string& action : status.last_actions) last += (last.empty() ? "" : ", ") + action;
    log::info("status") << status.history_length << " actions in the history, " << status.pending_events
                        << " events pending, " << doing << "; last: " << (last.empty() ? "none" : last);
    if (g_targets.trace)
        g_targets.trace->record("status", {{"term", "status"},
                                           {"history_length", status.history_length},
                                           {"pending_events", status.pending_events},
                                           {"computing_step", status.computing_step},
                                           {"paused", status.paused},
                                           {"waiting", status.waiting},
                                           {"last_actions", status.last_actions}});
}

void watch_signals() {
    // A write to a closed pipe or socket returns EPIPE instead of killing the
    // daemon: the trace writer and the ports report it.
    std::signal(SIGPIPE, SIG_IGN);
    sigset_t set = handled_signals();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
        for (;;) {
            int sig = 0;
            if (sigwait(&set, &sig) != 0) continue;
            if (sig == SIGHUP) {
                std::lock_guard<std::recursive_mutex> lock(g_targets.mutex);
                log::info("indigologd") << "received SIGHUP: "
                                        << (g_targets.trace ? g_targets.trace->reopen() : "no trace open yet");
            } else if (sig == SIGUSR1) {
                log::info("indigologd") << "received SIGUSR1: status snapshot";
                write_status_snapshot();
            } else {
                log::info("indigologd") << "received " << signal_name(sig) << ": ending the run";
                stop_run(signal_name(sig));
                if (em::EnvironmentManager* environment = g_environment.load()) environment->cancel_pending();
            }
        }
    }).detach();
}

// indigologd:daemon_halt(+Status): the application called halt/0 or
// halt(Status) (prolog/daemon/halt.pl). During the run: ends it cleanly, as
// `halted`, and is true; otherwise (loading, after the run) it fails and the
// Prolog side decides.
foreign_t pl_daemon_halt(term_t status_term) {
    std::lock_guard<std::recursive_mutex> lock(g_targets.mutex);
    if (!g_targets.cycle) return FALSE;
    long status = 0;
    const bool known = PL_get_long(status_term, &status);
    if (!g_halt.requested) {
        g_halt.requested = true;
        g_halt.status = known ? status : 0;
        const std::string call = known ? "halt(" + std::to_string(status) + ")" : "halt";
        log::warn("indigologd") << "the application called " << call << ": ending the run";
        if (g_targets.trace) g_targets.trace->set_end_reason(call + " called by the application");
    }
    g_targets.cycle->request_stop();
    return TRUE;
}

// The trace's `start` record: version, files, controller (or program),
// projector, pid and the ports (docs/trace.md).
void write_start_record(trace::TraceWriter& trace, const Options& options, const em::EnvironmentManager& environment,
                        const exog::ExogServer* exog_server, unsigned short http_port) {
    if (!trace.enabled()) return;
    std::string projector = options.projector;
    try {
        prolog::Frame frame;
        const prolog::Predicate current("projector", "current_projector", 1);
        term_t args = PL_new_term_refs(1);
        char* name = nullptr;
        if (current.call(args) && PL_get_atom_chars(args, &name)) projector = name;
    } catch (const prolog::PrologError& error) {
        log::debug("trace") << "no projector name for the start record: " << error.what();
    }
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const std::string& file : options.files) files.push_back(std::filesystem::absolute(file).string());
    nlohmann::ordered_json ports = {{"em", environment.port()}};
    if (exog_server) ports["exog"] = exog_server->port();
    if (http_port) ports["http"] = http_port;
    nlohmann::ordered_json fields = {{"term", "start"}, {"version", INDIGOLOGD_VERSION}, {"files", files}};
    if (!options.cycle.controller.empty()) fields["controller"] = options.cycle.controller;
    if (!options.cycle.program.empty()) fields["program"] = options.cycle.program;
    fields["projector"] = projector.empty() ? "bat" : projector;
    fields["pid"] = static_cast<long>(getpid());
    fields["ports"] = ports;
    trace.record("start", std::move(fields));
}

// --mqtt: the broker's address, the agent's name and the application's
// topic filters (prolog/em/mqtt.pl). Throws CLI::ValidationError (exit 2).
broker::BrokerConfig broker_config(const Options& options) {
    broker::BrokerConfig config;
    std::string why;
    if (!broker::parse_broker_address(options.mqtt, config, why)) throw CLI::ValidationError("--mqtt", why);
    config.agent = options.agent_name.empty() ? std::filesystem::path(options.files.front()).stem().string()
                                              : options.agent_name;
    if (const std::string problem = broker::agent_name_problem(config.agent); !problem.empty())
        throw CLI::ValidationError("--agent-name", "`" + config.agent + "` cannot be an agent's name: " + problem);
    prolog::Frame frame;
    const prolog::Predicate subscriptions("mqtt", "mqtt_subscriptions", 1);
    term_t args = PL_new_term_refs(1);
    if (!subscriptions.call(args)) throw prolog::PrologError("mqtt:mqtt_subscriptions/1 failed");
    term_t list = PL_copy_term_ref(args), item = PL_new_term_ref();
    while (PL_get_list(list, item, list)) {
        const std::string filter = prolog::atomic_text(item);
        if (const std::string problem = broker::filter_problem(filter); !problem.empty())
            throw CLI::ValidationError("mqtt_subscribe/1", "`" + filter + "` is no topic filter: " + problem);
        config.subscriptions.push_back(filter);
    }
    return config;
}

// The application declares mqtt_subscribe/1 or mqtt_action/3.
bool application_uses_mqtt() {
    prolog::Frame frame;
    const prolog::Predicate declared("mqtt", "mqtt_declared", 0);
    return declared.call(0);
}

broker::StatusReport broker_status(const cycle::CycleStatus& status) {
    broker::StatusReport report;
    report.state = status.paused ? "paused" : status.waiting ? "waiting" : "running";
    report.history_length = status.history_length;
    report.pending_events = status.pending_events;
    if (!status.last_actions.empty()) report.last_action = status.last_actions.front();
    return report;
}

int run(const Options& options, const char* argv0) {
    log::Level level = log::Level::info;
    log::parse_level(options.log_level, level);
    log::set_level(level);

    std::vector<std::string> route_names;  // the devices --route names
    std::optional<broker::BrokerConfig> mqtt_config;  // --mqtt
    try {
        prolog::Runtime::initialize(argv0);
        log::debug("indigologd") << "Prolog sources in " << prolog::Runtime::prolog_dir();
        if (const std::string state = prolog::Runtime::state_file(); !state.empty())
            log::debug("indigologd") << "started from the saved state " << state;
        PL_register_foreign_in_module("indigologd", "daemon_halt", 1, reinterpret_cast<pl_function_t>(pl_daemon_halt), 0);
        if (!options.projector.empty()) call_projector("set_projector", options.projector);
        prolog::Runtime::load_user_files(options.files);
        if (!options.cycle.controller.empty()) run_controller_entry(options.cycle.controller);
        if (!options.roll.empty()) call_projector("set_roll_policy", roll_policy_term(options.roll));
        route_names = install_routes(options.routes);
        if (!options.mqtt.empty()) mqtt_config = broker_config(options);
        else if (!options.agent_name.empty()) log::warn("usage") << "--agent-name without --mqtt: no broker to be named on";
        else if (!options.checks.check && !options.checks.list_controllers && application_uses_mqtt())
            log::warn("mqtt") << "the application declares mqtt_subscribe/1 or mqtt_action/3, but no --mqtt "
                                 "broker is given: its messages never come and its mqtt actions fail";
    } catch (const prolog::PrologError& error) {
        log::error("load") << error.what();
        return kExitUsage;
    } catch (const CLI::ValidationError& error) {
        log::error("usage") << error.what();
        return kExitUsage;
    }
    cycle::AppCheckOptions checks = options.checks;  // issue 12: --check, controllers
    checks.controller = options.cycle.controller;
    checks.program = options.cycle.program;
    if (int code = cycle::check_before_run(checks, std::cout); code >= 0) return code;

    std::unique_ptr<trace::TraceWriter> trace;
    em::InternalDevice internal;
    cycle::SensingScript sensing;  // read with the Prolog reader (issue 12)
    try {
        trace = std::make_unique<trace::TraceWriter>(options.trace_path, options.trace_append);
        if (!options.sensing_script.empty()) sensing.load(options.sensing_script, internal);
    } catch (const std::exception& error) {
        log::error("usage") << error.what();
        return kExitUsage;
    }

    cycle::ExogQueue queue;
    // Issue 15: the write-ahead journal, and --resume from it.
    std::unique_ptr<journal::CycleJournal> run_journal;
    std::unique_ptr<journal::JournalSink> journal_sink;
    if (!options.journal_path.empty()) {
        try {
            const nlohmann::ordered_json identity = journal::application_identity(
                options.files, options.cycle.program, options.cycle.controller, application_sources());
            std::error_code ignored;
            const bool exists = std::filesystem::file_size(options.journal_path, ignored) > 0 && !ignored;
            if (options.resume && !exists)
                log::info("journal") << "no journal at " << options.journal_path << " yet: a new run";
            run_journal = options.resume && exists
                              ? journal::CycleJournal::resume(options.journal_path, identity, queue)
                              : journal::CycleJournal::start(options.journal_path, identity, queue);
            run_journal->set_compaction(options.journal_compact);
            journal_sink = std::make_unique<journal::JournalSink>(*run_journal, queue);
        } catch (const std::exception& error) {
            log::error("journal") << "cannot " << (options.resume ? "resume: " : "start the journal: ") << error.what();
            return kExitUsage;
        }
    }
    std::unique_ptr<em::EnvironmentManager> environment;
    struct ForgetEnvironment {  // before the EM goes, on every return
        ~ForgetEnvironment() { g_environment = nullptr; }
    } forget_environment;
    try {
        em::EnvironmentManagerConfig em_config;
        const int asked_port = options.em_port >= 0 ? -1 : application_em_port();
        em_config.port = static_cast<unsigned short>(options.em_port >= 0 ? options.em_port
                                                     : asked_port > 0 ? asked_port : 0);
        em_config.action_timeout = std::chrono::milliseconds(static_cast<long>(options.action_timeout * 1000));
        auto device_event = [&trace](const em::DeviceEvent& e) {
            trace->device(e.device, em::device_event_name(e.kind));
        };
        try {
            environment = std::make_unique<em::EnvironmentManager>(em_config, &internal, &queue, device_event);
        } catch (const std::exception& error) {
            if (asked_port <= 0) throw;
            // The old systems needed a fixed port; devices here are told the
            // real one, so a taken port need not stop the application.
            log::warn("em") << "the application's port " << asked_port << " is not free (" << error.what()
                            << "): listening on any free port";
            em_config.port = 0;
            environment = std::make_unique<em::EnvironmentManager>(em_config, &internal, &queue, device_event);
        }
        g_environment = environment.get();  // a signal now also cuts a device's start short
    } catch (const std::exception& error) {
        log::error("em") << error.what();
        return kExitFault;
    }
    cycle::Cycle cycle(*environment, *trace, queue);
    cycle.set_journal(run_journal.get());
    cycle.on_finished([&environment] { environment->shutdown(); });
    // A trace that cannot be written ends the run (exit 3, below).
    trace->on_failure([] { stop_run("the trace cannot be written"); });
    // The port's handler reads lines with Prolog on the port's own thread; both
    // go before the cycle's run returns, so that Prolog is never used after it.
    std::unique_ptr<cycle::ExogPortHandler> exog_handler;
    std::unique_ptr<exog::ExogServer> exog_server;
    // What is answered `ok` (the port, the inspector's POST /api/exog) is
    // journaled first when there is a journal.
    em::ExogSink& port_sink = journal_sink ? static_cast<em::ExogSink&>(*journal_sink) : queue;
    if (options.exog_port >= 0) {
        exog::ExogServerConfig config = options.exog_limits;
        config.line_burst = config.lines_per_second;
        config.port = static_cast<unsigned short>(options.exog_port);
        config.idle_timeout = std::chrono::milliseconds(static_cast<long>(options.exog_idle_timeout * 1000));
        exog_handler = std::make_unique<cycle::ExogPortHandler>(port_sink, cycle, prolog::Runtime::prolog_dir());
        exog_server = std::make_unique<exog::ExogServer>(config, *exog_handler);
        try {
            exog_server->start();
        } catch (const std::exception& error) {
            log::error("exog") << "cannot listen on port " << options.exog_port << ": " << error.what();
            return kExitUsage;
        }
    }
    // --mqtt: the broker's own thread checks messages with Prolog, publishes
    // actions routed to `mqtt`, the status and every trace record; it goes
    // before the cycle does (declared after it).
    std::unique_ptr<cycle::MqttMessageHandler> mqtt_handler;
    std::unique_ptr<broker::BrokerClient> mqtt_client;
    std::unique_ptr<broker::BrokerDevice> mqtt_device;
    if (mqtt_config) {
        mqtt_handler = std::make_unique<cycle::MqttMessageHandler>(queue, prolog::Runtime::prolog_dir());
        cycle::MqttMessageHandler& handler = *mqtt_handler;
        mqtt_client = std::make_unique<broker::BrokerClient>(
            *mqtt_config, [&handler](const std::string& topic, const std::string& payload,
                                     std::chrono::steady_clock::time_point received) {
                handler.handle(topic, payload, received);
            });
        mqtt_client->set_status_source([&cycle] { return broker_status(cycle.status()); });
        mqtt_client->set_thread_start([&handler] { handler.prepare(); });
        mqtt_device = std::make_unique<broker::BrokerDevice>(*mqtt_client);
        environment->attach_executor(broker::BrokerDevice::kName, mqtt_device.get());
        broker::BrokerClient& client = *mqtt_client;
        trace->set_observer([&client](const std::string& line) { client.publish_trace(line); });
        mqtt_client->start();
    }
    struct ForgetObserver {  // before the client goes, on every return
        trace::TraceWriter& trace;
        bool set;
        ~ForgetObserver() {
            if (set) trace.set_observer({});
        }
    } forget_observer{*trace, mqtt_client != nullptr};
    // The inspector: its own handler (and so its own Prolog engine, on its
    // HTTP thread) answers events as the port does; it sees every trace
    // record from the start record on. Unhooked before it goes.
    std::unique_ptr<cycle::ExogPortHandler> inspector_handler;
    std::unique_ptr<cycle::InspectorBridge> inspector_bridge;
    std::unique_ptr<inspector::Inspector> inspector;
    std::unique_ptr<cycle::InspectorFeed> inspector_feed;
    struct Unhook {
        trace::TraceWriter& trace;
        ~Unhook() { trace.set_listener({}); }
    } unhook{*trace};
    if (options.http_port >= 0) {
        inspector::HttpServerConfig config;
        config.port = static_cast<unsigned short>(options.http_port);
        inspector_handler = std::make_unique<cycle::ExogPortHandler>(port_sink, cycle, prolog::Runtime::prolog_dir());
        inspector_bridge = std::make_unique<cycle::InspectorBridge>(*inspector_handler, cycle, queue);
        inspector = std::make_unique<inspector::Inspector>(config, *inspector_bridge);
        inspector->devices().update("internal", "ready");
        try {
            inspector->start();
        } catch (const std::exception& error) {
            log::error("inspector") << "cannot listen on port " << options.http_port << ": " << error.what();
            return kExitUsage;
        }
        trace->set_listener([target = inspector.get()](long seq, const std::string& kind, const std::string& line) {
            target->on_trace_record(seq, kind, line);
        });
        inspector_feed = std::make_unique<cycle::InspectorFeed>(*inspector);
        cycle.set_inspector_feed(inspector_feed.get());
    }
    // The first record says what runs, so that a trace read alone (or
    // appended to, --trace-append) tells which run its records belong to;
    // the devices start after it, so that their records follow it.
    write_start_record(*trace, options, *environment, exog_server.get(), inspector ? inspector->port() : 0);
    try {
        start_devices(*environment, options.devices);
    } catch (const std::exception& error) {
        log::error("em") << error.what();
        return kExitFault;
    }
    if (!settle_routes(options, route_names, *environment)) return kExitUsage;
    // The internal device reports nothing: only the ports (exogenous, inspector),
    // the broker and device processes wake a wait.
    cycle.set_can_be_woken(exog_server != nullptr || inspector != nullptr || mqtt_client != nullptr ||
                           !environment->device_names().empty());
    {
        std::lock_guard<std::recursive_mutex> lock(g_targets.mutex);
        g_targets.cycle = &cycle;
        g_targets.trace = trace.get();
        if (g_targets.stop_before_run) cycle.request_stop();
    }
    int code;
    cycle::RunStatus run_status = cycle::RunStatus::error;
    try {
        run_status = cycle.run(options.cycle);
        code = cycle::exit_code(run_status);
    } catch (const prolog::PrologError& error) {
        log::error("program") << error.what();
        code = kExitUsage;
    } catch (const std::exception& error) {
        log::error("indigologd") << error.what();
        code = kExitFault;
    }
    {
        std::lock_guard<std::recursive_mutex> lock(g_targets.mutex);
        g_targets.cycle = nullptr;
        g_targets.trace = nullptr;
        g_targets.run_ended = true;
        // halt(N), N other than 0: the program ended itself saying it failed.
        if (code == 0 && g_halt.requested && g_halt.status != 0) code = kExitFailed;
    }
    if (exog_server) exog_server->stop();
    if (mqtt_client) {
        // The last status says how the run ended; then what is queued gets
        // its chance to reach the broker.
        broker::StatusReport report = broker_status(cycle.status());
        report.state = "ended";
        report.end_status = cycle::to_string(run_status);
        mqtt_client->publish_final_status(report);
        mqtt_client->stop();
    }
    if (inspector) {
        trace->set_listener({});
        inspector->stop();
    }
    sensing.report_unconsumed(internal);
    if (trace->failed()) {
        log::error("indigologd") << "the run ended because " << trace->failure();
        code = kExitFault;
    }
    return code;
}

// PLVERSION is major*10000 + minor*100 + patch.
std::string version_text() {
    return std::string("indigologd ") + INDIGOLOGD_VERSION + " (commit " + INDIGOLOGD_COMMIT +
           ", SWI-Prolog " + std::to_string(PLVERSION / 10000) + "." +
           std::to_string(PLVERSION / 100 % 100) + "." + std::to_string(PLVERSION % 100) + ")";
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"indigologd: runs IndiGolog agent programs online against devices"};
    app.set_version_flag("--version", version_text());
    Options options;
    add_options(app, options);
    app.footer(cli::help_footer());
    if (const std::string unknown = cli::unknown_option(app, argc, argv); !unknown.empty()) {
        std::cerr << unknown << "\nRun with --help for more information.\n";
        return kExitUsage;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        int code = app.exit(error);
        return code == 0 ? 0 : kExitUsage;
    }
    watch_signals();
    int code = run(options, argv[0]);
    std::fflush(stdout);
    if (prolog::Runtime::initialized()) PL_cleanup(code);
    return code;
}
