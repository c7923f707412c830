#include "cycle/exog_queue.hpp"

namespace indigologd::cycle {

void ExogQueue::push(em::ExogEvent event) {
    event.queued = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(std::move(event));
    if (running_step_) running_step_->raise();
    changed_.notify_all();
}

std::vector<em::ExogEvent> ExogQueue::take_all() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<em::ExogEvent> taken(std::make_move_iterator(events_.begin()),
                                     std::make_move_iterator(events_.end()));
    events_.clear();
    return taken;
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

void ExogQueue::announce() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++announced_;
    if (running_step_) running_step_->raise();
}

void ExogQueue::settle() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (announced_ > 0) --announced_;
    changed_.notify_all();
}

bool ExogQueue::begin_step(prolog::StepInterrupt& interrupt) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (announced_ > 0 && events_.empty())
        changed_.wait_for(lock, std::chrono::milliseconds(1),
                          [&] { return announced_ == 0 || !events_.empty(); });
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

void ExogQueue::wait_for_event(const std::function<bool()>& stop) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !events_.empty() || stop(); });
}

void ExogQueue::wait_while(const std::function<bool()>& hold) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !hold(); });
}

void ExogQueue::notify(bool abort_step) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (abort_step && running_step_) running_step_->raise();
    changed_.notify_all();
}

}  // namespace indigologd::cycle
