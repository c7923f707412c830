#pragma once
#include <mutex>

#include "cycle/exog_queue.hpp"
#include "em/exog_sink.hpp"
#include "journal/cycle_journal.hpp"

namespace indigologd::journal {

// The exogenous port's sink with a journal: an event is journaled and
// fdatasynced before offer() returns true (the port's `ok`). Requests
// (halt, abort, debug) are not journaled.
class JournalSink : public em::ExogSink {
public:
    JournalSink(CycleJournal& journal, cycle::ExogQueue& queue) : journal_(journal), queue_(queue) {}
    void push(em::ExogEvent event) override { offer(std::move(event)); }
    bool offer(em::ExogEvent event) override;
    bool closed() const override { return queue_.closed(); }

private:
    CycleJournal& journal_;
    cycle::ExogQueue& queue_;
    std::mutex order_;  // journal order = queue order
};

}  // namespace indigologd::journal
