#include "journal/journal_sink.hpp"

#include "log/log.hpp"

namespace indigologd::journal {

bool JournalSink::offer(em::ExogEvent event) {
    if (event.kind != em::ExogEvent::Kind::action) return queue_.offer(std::move(event));
    const std::string text = event.text;
    long seq = 0;
    bool taken = false;
    {
        // The record goes first, then the queue: an absorb record never
        // names an event whose own record is not before it.
        std::lock_guard<std::mutex> lock(order_);
        if (queue_.closed()) return false;
        seq = journal_.accept(event);
        event.journal_id = seq;
        taken = queue_.offer(std::move(event));
    }
    try {
        journal_.writer().sync(seq);  // the `ok` waits for this
    } catch (const std::exception& error) {
        log::error("journal") << error.what() << ": " << text << " is not answered ok";
        return false;
    }
    return taken;
}

}  // namespace indigologd::journal
