#include "prolog/thread_engine.hpp"

#include <SWI-Prolog.h>

#include "prolog/prolog_error.hpp"

namespace indigologd::prolog {

ThreadEngine::ThreadEngine() {
    int existing = PL_thread_self();
    attached_here_ = existing <= 0;
    id_ = attached_here_ ? PL_thread_attach_engine(nullptr) : existing;
    if (id_ < 0) throw PrologError("cannot attach a Prolog engine to this thread");
}

ThreadEngine::~ThreadEngine() {
    if (attached_here_) PL_thread_destroy_engine();
}

}  // namespace indigologd::prolog
