#pragma once
// What the daemon tells the user about an application before running it
// (prolog/check/app_check.pl does the work): `--check`, `--list-controllers`
// and whether a `--controller` is one the application offers.
#include <ostream>
#include <string>
#include <vector>

namespace indigologd::cycle {

struct AppCheckOptions {
    bool check = false;             // --check: report the findings, run nothing
    bool list_controllers = false;  // --list-controllers: print them, run nothing
    std::string controller;         // --controller, to be validated ("" when none)
    std::string program;            // --program: a bare variable is a usage error
};

// Called once the application is loaded. Returns the exit code when the
// daemon must stop here (--check: 0 clean, 1 findings; --list-controllers: 0;
// an unknown controller: 2), or -1 to go on and run. Reports go to `out`;
// usage errors to the log.
int check_before_run(const AppCheckOptions& options, std::ostream& out);

// Loads prolog/check (indigologd:load_checks/0) unless loaded already:
// call before any of its predicates. Throws prolog::PrologError.
void ensure_checks_loaded();

// The controllers the application offers (control(X), mainControl(X));
// `open` is set when its own main/0 may accept others.
std::vector<std::string> offered_controllers(bool* open = nullptr);

}  // namespace indigologd::cycle
