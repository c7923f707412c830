#include "journal/cycle_journal.hpp"

#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "em/internal_device.hpp"
#include "journal/app_identity.hpp"
#include "journal/journal_reader.hpp"
#include "wire/json_text.hpp"
#include "log/log.hpp"
#include "trace/trace_writer.hpp"

namespace indigologd::journal {

namespace {

constexpr int kFormat = 1;

nlohmann::ordered_json header_fields(const nlohmann::ordered_json& identity, long seed) {
    nlohmann::ordered_json fields = {{"format", kFormat},
                                     {"time", trace::TraceWriter::iso8601(std::chrono::system_clock::now())},
                                     {"seed", seed}};
    for (const auto& [key, value] : identity.items()) fields[key] = value;
    return fields;
}

em::ExogEvent event_of(const nlohmann::ordered_json& record) {
    em::ExogEvent event;
    event.kind = em::ExogEvent::Kind::action;
    event.text = record.value("term", std::string());
    event.source = record.value("source", std::string("port"));
    event.journal_id = record.value("id", 0L);
    return event;
}

}  // namespace

std::unique_ptr<CycleJournal> CycleJournal::start(const std::string& path, nlohmann::ordered_json identity,
                                                  cycle::ExogQueue& queue) {
    // Positive and well inside a Prolog small integer, also after + step.
    const long seed = static_cast<long>(std::random_device{}() & 0x3fffffff) + 1;
    std::unique_ptr<CycleJournal> journal(new CycleJournal(queue, seed));
    journal->writer_ = std::make_unique<JournalWriter>(
        path, std::vector<std::string>{JournalWriter::line_of(1, "header", header_fields(identity, seed))}, 2);
    return journal;
}

std::unique_ptr<CycleJournal> CycleJournal::resume(const std::string& path, const nlohmann::ordered_json& identity,
                                                   cycle::ExogQueue& queue) {
    JournalContents contents = read_journal(path);
    if (contents.header.value("format", 0) != kFormat)
        throw JournalError("the journal " + path + " has format " + contents.header.value("format", nlohmann::ordered_json()).dump() +
                           ", this daemon writes format " + std::to_string(kFormat));
    const std::string mismatch = identity_mismatch(contents.header, identity);
    if (!mismatch.empty()) throw JournalError("the journal " + path + " belongs to another application: " + mismatch);
    if (contents.torn)
        log::warn("journal") << "the last line of " << path << " was cut short by the crash and is ignored: "
                             << contents.torn_excerpt;

    std::unique_ptr<CycleJournal> journal(new CycleJournal(queue, contents.header.value("seed", 1L)));
    std::set<long> absorbed_ids;
    std::map<long, em::ExogEvent> accepted;  // by id, in order
    std::vector<std::string> kept{contents.header.dump()};
    std::map<long, std::string> retained;  // the accepted events still to serve
    std::map<long, std::size_t> open_action;  // step -> entry of its action, awaiting an outcome
    for (std::size_t i = 0; i < contents.records.size(); ++i) {
        const nlohmann::ordered_json& record = contents.records[i];
        const std::string kind = record.value("kind", std::string());
        const long step = record.value("step", 0L);
        if (kind == "snapshot") {
            // Everything before it is in it (a compaction writes it right
            // after the header).
            journal->has_snapshot_ = true;
            journal->snapshot_.step = step;
            journal->snapshot_.state = record.value("state", std::string());
            journal->snapshot_.counters = record.value("counters", nlohmann::ordered_json::object());
            journal->entries_.clear();
            open_action.clear();
            kept.resize(1);
        } else if (kind == "control") {
            // Only the last one matters; kept as a retained record (below).
            const std::string term = record.value("term", std::string());
            journal->paused_at_crash_ = term == "pause" || term == "step";
            if (journal->control_seq_ > 0) retained.erase(journal->control_seq_);
            journal->control_seq_ = record.value("seq", 0L);
            retained.emplace(journal->control_seq_, contents.lines[i]);
            continue;
        } else if (kind == "exog") {
            accepted.emplace(record.value("seq", 0L), event_of(record));
            accepted.rbegin()->second.journal_id = record.value("seq", 0L);
        } else if (kind == "absorb") {
            Entry entry{Entry::Kind::absorb, step, {}, {}, {}};
            for (const nlohmann::ordered_json& event : record.value("events", nlohmann::ordered_json::array())) {
                entry.events.push_back(event_of(event));
                if (event.value("id", 0L) > 0) absorbed_ids.insert(event.value("id", 0L));
            }
            journal->entries_.push_back(std::move(entry));
        } else if (kind == "action") {
            Entry entry{Entry::Kind::action, step, {}, record.value("term", std::string()), {}};
            entry.action.device = record.value("device", std::string());
            open_action[step] = journal->entries_.size();
            journal->entries_.push_back(std::move(entry));
        } else if (kind == "outcome") {
            const auto open = open_action.find(step);
            if (open == open_action.end()) continue;  // no intent: nothing was promised on it
            ReplayedAction& action = journal->entries_[open->second].action;
            action.has_outcome = true;
            action.outcome = record.value("outcome", std::string("failed"));
            action.dropped = record.value("dropped", false);
            open_action.erase(open);
        }
        // Everything but the port events already in the history is kept:
        // those are in their absorb record.
        if (kind != "exog") kept.push_back(std::move(contents.lines[i]));
    }
    for (auto& [id, event] : accepted) {
        if (absorbed_ids.count(id)) continue;
        journal->pending_.push_back(event);
        retained.emplace(id, JournalWriter::line_of(id, "exog", {{"term", event.text}, {"source", event.source}}));
    }
    journal->carried_records_ = static_cast<long>(kept.size() + retained.size()) - (journal->has_snapshot_ ? 2 : 1);
    // An action left without outcome before another step was journaled
    // cannot happen (the next intent is written after the outcome); only the
    // last one may be uncertain.
    if (journal->has_snapshot_ && kept.size() >= 2) journal->compacted_bytes_ = static_cast<long>(kept[0].size() + kept[1].size() + 2);
    journal->writer_ = std::make_unique<JournalWriter>(path, kept, contents.last_seq + 1, retained);
    journal->replay_finished_ = false;
    log::info("journal") << "resuming from " << path << ": "
                         << (journal->has_snapshot_ ? "a snapshot at step " + std::to_string(journal->snapshot_.step) + ", "
                                                    : std::string())
                         << journal->entries_.size() << " recorded steps to replay, " << journal->pending_.size()
                         << " accepted events still to serve";
    return journal;
}

bool CycleJournal::replaying() {
    if (replay_finished_) return false;
    if (cursor_ < entries_.size()) return true;
    finish_replay();
    return false;
}

void CycleJournal::finish_replay() {
    replay_finished_ = true;
    entries_.clear();
    entries_.shrink_to_fit();
    log::info("journal") << "replay done (" << replayed_actions_ << " actions): the run goes on live";
    if (pending_.empty()) return;
    // Before whatever arrived during the replay: they were accepted first.
    std::vector<em::ExogEvent> arrived = queue_.take_all();
    for (em::ExogEvent& event : pending_) {
        log::info("journal") << "serving " << event.text << ", accepted before the crash";
        queue_.push(std::move(event));
    }
    for (em::ExogEvent& event : arrived) queue_.push(std::move(event));
    pending_.clear();
}

std::vector<em::ExogEvent> CycleJournal::replay_events(long step) {
    std::vector<em::ExogEvent> events;
    while (cursor_ < entries_.size() && entries_[cursor_].kind == Entry::Kind::absorb &&
           entries_[cursor_].step == step) {
        for (em::ExogEvent& event : entries_[cursor_].events) events.push_back(std::move(event));
        ++cursor_;
    }
    return events;
}

ReplayedAction CycleJournal::replay_action(long step, const std::string& term) {
    if (cursor_ >= entries_.size() || entries_[cursor_].kind != Entry::Kind::action ||
        entries_[cursor_].step != step || entries_[cursor_].term != term) {
        std::string recorded = "nothing more";
        if (cursor_ < entries_.size()) {
            const Entry& entry = entries_[cursor_];
            recorded = entry.kind == Entry::Kind::action
                           ? "action " + entry.term + " at step " + std::to_string(entry.step)
                           : "exogenous events at step " + std::to_string(entry.step);
        }
        throw std::runtime_error("the journal does not match the program: at step " + std::to_string(step) +
                                 " it does " + term + ", the journal has " + recorded);
    }
    ++replayed_actions_;
    return entries_[cursor_++].action;
}

void CycleJournal::absorbed(long step, const std::vector<em::ExogEvent>& entered) {
    if (entered.empty()) return;
    // In the history now: a compaction no longer needs their own records.
    for (const em::ExogEvent& event : entered)
        if (event.journal_id > 0) writer_->release(event.journal_id);
    nlohmann::ordered_json events = nlohmann::ordered_json::array();
    for (const em::ExogEvent& event : entered) {
        nlohmann::ordered_json item = {{"term", event.text}, {"source", event.source}};
        if (event.journal_id > 0) item["id"] = event.journal_id;
        events.push_back(std::move(item));
    }
    // Not synced here: the next promise (an action's intent) syncs it; lost
    // with a crash before that, the port's events are served again.
    writer_->append("absorb", {{"step", step}, {"events", std::move(events)}});
}

// The records of every step are written by hand (no JSON DOM per step):
// `,"step":N,"term":T` into fields_; false for text beyond ASCII, which
// then goes through nlohmann-json.
bool CycleJournal::step_fields(long step, const std::string& term) {
    fields_.assign(",\"step\":").append(std::to_string(step)).append(",\"term\":");
    return wire::append_json_string(fields_, term);
}

void CycleJournal::before_action(long step, const em::ActionOrder& order) {
    bool plain = step_fields(step, order.action);
    fields_.append(",\"device\":");
    plain = plain && wire::append_json_string(fields_, order.device);
    fields_.append(",\"sensing\":").append(order.sensing ? "true" : "false");
    const long seq = plain ? writer_->append_fields_text("action", fields_)
                           : writer_->append("action", {{"step", step}, {"term", order.action}, {"device", order.device},
                                                        {"sensing", order.sensing}});
    // An action of the internal device leaves nothing outside the daemon:
    // lost in a crash, it is simply done again, so it is not synced; it is
    // made durable by the next sync (a device's action, an `ok`, the end).
    // Every kInternalBatch records what gathered is written to the file
    // (no fdatasync: it outlives a crash of the process, not a power cut),
    // which bounds what a crash makes the resume redo, and the memory.
    if (order.device == em::InternalDevice::kName) {
        if (++unsynced_internal_ < kInternalBatch) return;
        unsynced_internal_ = 0;
        writer_->write_out();
        return;
    }
    unsynced_internal_ = 0;
    writer_->sync(seq);
}

void CycleJournal::after_action(long step, const std::string& term, const std::string& outcome, bool dropped) {
    bool plain = step_fields(step, term);
    fields_.append(",\"outcome\":");
    plain = plain && wire::append_json_string(fields_, outcome);
    if (plain && !dropped) {
        writer_->append_fields_text("outcome", fields_);
        return;
    }
    nlohmann::ordered_json fields = {{"step", step}, {"term", term}, {"outcome", outcome}};
    if (dropped) fields["dropped"] = true;
    writer_->append("outcome", fields);
}

void CycleJournal::system(long step, const std::string& term) {
    writer_->append("system", {{"step", step}, {"term", term}});
}

void CycleJournal::control(const std::string& term) {
    std::lock_guard<std::mutex> lock(control_mutex_);
    const long seq = writer_->append("control", {{"term", term}}, true);
    if (control_seq_ > 0) writer_->release(control_seq_);
    control_seq_ = seq;
    writer_->sync(seq);
}

void CycleJournal::end(const std::string& status) { writer_->append_durable("end", {{"status", status}}); }

long CycleJournal::accept(const em::ExogEvent& event) {
    return writer_->append("exog", {{"term", event.text}, {"source", event.source}}, true);
}

bool CycleJournal::compaction_due() const {
    if (compact_every_ <= 0 || snapshots_refused_ || !replay_finished_) return false;
    const long records = writer_->appended_since_compaction() + carried_records_;
    // After a failure, wait for as many records again before trying.
    if (failed_compaction_at_ >= 0 && records < failed_compaction_at_ + compact_every_) return false;
    if (records < compact_every_) return false;
    // And not before the file has doubled since the last compaction: a
    // large state (a database of many facts) is not written again every N
    // records, so what compaction costs stays proportional to what is
    // journaled, and the file stays within about twice the snapshot.
    return writer_->size_bytes() >= 2 * compacted_bytes_;
}

void CycleJournal::compact(const RunSnapshot& snapshot) {
    const long before = writer_->size_bytes();
    const long records = writer_->appended_since_compaction() + carried_records_;
    try {
        writer_->compact("snapshot", {{"step", snapshot.step}, {"counters", snapshot.counters}, {"state", snapshot.state}});
    } catch (const std::runtime_error& error) {
        failed_compaction_at_ = records;
        log::warn("journal") << "compaction failed, the journal is kept as it was: " << error.what();
        return;
    }
    failed_compaction_at_ = -1;
    carried_records_ = 0;
    compacted_bytes_ = writer_->size_bytes();
    unsynced_internal_ = 0;  // the snapshot is durable, and everything it stands for
    ++compactions_;
    log::debug("journal") << "compacted at step " << snapshot.step << ": " << records << " records, " << before
                          << " bytes -> " << writer_->size_bytes() << " bytes";
}

void CycleJournal::refuse_snapshots(const std::string& reason) {
    if (snapshots_refused_) return;
    snapshots_refused_ = true;
    log::warn("journal") << "no compaction for this run, the journal keeps every step: " << reason;
}

}  // namespace indigologd::journal
