#include "prolog/step_interrupt.hpp"

#include <SWI-Prolog.h>

#include "prolog/prolog_error.hpp"

namespace indigologd::prolog {

namespace {
// The handler is a plain C function: it finds its interrupt here.
std::atomic<StepInterrupt*> g_instance{nullptr};
}  // namespace

StepInterrupt::StepInterrupt() : thread_id_(PL_thread_self()) {
    pl_sigaction_t action{};
    action.sa_cfunction = &StepInterrupt::on_signal;
    action.sa_flags = PLSIG_SYNC;
    signal_ = PL_sigaction(0, &action, nullptr);  // 0: allocate a free Prolog signal
    if (signal_ <= 0) throw PrologError("cannot install the step interrupt handler");
    g_instance = this;
}

StepInterrupt::~StepInterrupt() {
    g_instance = nullptr;
    pl_sigaction_t ignore{};
    ignore.sa_flags = PLSIG_IGNORE;
    PL_sigaction(signal_, &ignore, nullptr);
}

void StepInterrupt::begin_step() {
    generation_.fetch_add(1);
    active_ = true;
}

void StepInterrupt::end_step() { active_ = false; }

bool StepInterrupt::raise() {
    if (!active_) return false;
    std::uint64_t current = generation_.load();
    // One signal per step is enough: the first one aborts it.
    if (raised_generation_.exchange(current) == current) return false;
    return PL_thread_raise(thread_id_, signal_) != 0;
}

void StepInterrupt::on_signal(int) {
    StepInterrupt* self = g_instance.load();
    if (!self || !self->active_) return;
    std::uint64_t current = self->generation_.load();
    if (self->raised_generation_.load() != current) return;  // raised for an earlier step
    self->thrown_at_ = std::chrono::steady_clock::now().time_since_epoch().count();
    term_t exception = PL_new_term_ref();
    if (PL_unify_term(exception, PL_FUNCTOR_CHARS, "indigologd_interrupt", 1,
                      PL_INT64, static_cast<int64_t>(current)))
        PL_raise_exception(exception);
}

}  // namespace indigologd::prolog
