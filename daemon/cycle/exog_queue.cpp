#include "cycle/exog_queue.hpp"

#include <algorithm>

#include "log/log.hpp"

namespace indigologd::cycle {

void ExogQueue::push(em::ExogEvent event) {
    const std::string text = event.text;
    const std::string source = event.source;
    if (!offer(std::move(event)))
        log::warn("cycle") << "exogenous " << text << " from " << source
                           << " arrived after the end of the run: dropped";
}

bool ExogQueue::offer(em::ExogEvent event) {
    event.queued = std::chrono::steady_clock::now();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (closed_) return false;
        if (event.kind == em::ExogEvent::Kind::request) {
            const bool pending = std::any_of(events_.begin(), events_.end(), [&](const em::ExogEvent& e) {
                return e.kind == em::ExogEvent::Kind::request && e.text == event.text;
            });
            if (pending) return true;  // it will be obeyed once: nothing to interrupt again
            ++requests_;
        }
        events_.push_back(std::move(event));
        if (running_step_) running_step_->raise();
    }
    // After the unlock: a waiting cycle woken while the lock is still held
    // would wake only to sleep again on the mutex (two more context
    // switches on the idle reaction's path). Waiters re-check under the lock.
    changed_.notify_all();
    return true;
}

bool ExogQueue::closed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return closed_;
}

std::vector<em::ExogEvent> ExogQueue::take_all() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<em::ExogEvent> taken(std::make_move_iterator(events_.begin()),
                                     std::make_move_iterator(events_.end()));
    events_.clear();
    requests_ = 0;
    return taken;
}

std::vector<em::ExogEvent> ExogQueue::close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    std::vector<em::ExogEvent> rest(std::make_move_iterator(events_.begin()),
                                    std::make_move_iterator(events_.end()));
    events_.clear();
    requests_ = 0;
    changed_.notify_all();
    return rest;
}

std::size_t ExogQueue::size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return events_.size();
}

std::optional<em::ExogEvent> ExogQueue::oldest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (events_.empty()) return std::nullopt;
    return events_.front();
}

bool ExogQueue::begin_step(prolog::StepInterrupt& interrupt) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!events_.empty()) return false;
    interrupt.begin_step();
    running_step_ = &interrupt;
    return true;
}

void ExogQueue::end_step(prolog::StepInterrupt& interrupt) {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupt.end_step();
    running_step_ = nullptr;
}

void ExogQueue::begin_stoppable(prolog::StepInterrupt& interrupt) {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupt.begin_step();
    stoppable_ = &interrupt;
}

void ExogQueue::end_stoppable(prolog::StepInterrupt& interrupt) {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupt.end_step();
    stoppable_ = nullptr;
}

void ExogQueue::wait_for_event(const std::function<bool()>& stop) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !events_.empty() || stop(); });
}

void ExogQueue::wait_while(const std::function<bool()>& hold) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return requests_ > 0 || !hold(); });
}

void ExogQueue::notify(bool abort_step) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (abort_step && running_step_) running_step_->raise();
    if (abort_step && stoppable_) stoppable_->raise();
    changed_.notify_all();
}

}  // namespace indigologd::cycle
