#include "prolog/step_interrupt.hpp"

#include <SWI-Prolog.h>

#include <algorithm>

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
    resender_ = std::thread([this] { resend_while_running(); });
}

StepInterrupt::~StepInterrupt() {
    {
        std::lock_guard<std::mutex> lock(resend_mutex_);
        resend_stop_ = true;
    }
    resend_wanted_.notify_one();
    resender_.join();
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
    if (!PL_thread_raise(thread_id_, signal_)) return false;
    bool wake = false;
    {
        std::lock_guard<std::mutex> lock(resend_mutex_);
        resend_generation_ = current;
        wake = resender_idle_;
    }
    // A re-sender busy with an earlier step's raise finds this one when it
    // next wakes: no wake-up per event for a safety net.
    if (wake) resend_wanted_.notify_one();
    return true;
}

void StepInterrupt::resend_while_running() {
    std::unique_lock<std::mutex> lock(resend_mutex_);
    while (!resend_stop_) {
        if (resend_generation_ == 0) {
            resender_idle_ = true;
            resend_wanted_.wait(lock, [&] { return resend_stop_ || resend_generation_ != 0; });
            resender_idle_ = false;
            continue;
        }
        const std::uint64_t watched = resend_generation_;
        std::chrono::milliseconds delay = kFirstResend;
        for (;;) {
            if (resend_wanted_.wait_for(lock, delay, [&] { return resend_stop_; })) return;
            if (resend_generation_ != watched) break;  // a later step's raise: watched from now on
            if (!active_ || generation_.load() != watched) {  // the step ended: delivered
                resend_generation_ = 0;
                break;
            }
            PL_thread_raise(thread_id_, signal_);
            ++resent_;
            delay = std::min(delay * 2, kLongestResend);
        }
    }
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
