#pragma once

namespace indigologd::prolog {

// Gives the calling (non-cycle) thread a Prolog engine of its own for its
// lifetime: every thread that calls Prolog needs one. Use one per thread.
class ThreadEngine {
public:
    ThreadEngine();  // throws PrologError when no engine can be created
    ThreadEngine(const ThreadEngine&) = delete;
    ThreadEngine& operator=(const ThreadEngine&) = delete;
    ~ThreadEngine();
    int prolog_thread_id() const { return id_; }

private:
    int id_;
    bool attached_here_;
};

}  // namespace indigologd::prolog
