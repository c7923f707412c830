#pragma once
// The cycle's write-ahead journal (--journal, docs/journal.md), and its
// replay after a crash (--resume).
//
// Live, the cycle tells it what happens, by step (the number of transitions
// made since the run's start): an action about to be sent (durable before it
// is sent), its outcome, the events that entered the history. The
// exogenous port's events are journaled (durable) before their `ok`
// (JournalSink).
//
// Resumed, the journal is read back and the cycle replays the run: it
// computes every step again, and where the run executed an action or took
// events into its history the journal supplies the action's outcome and the
// events instead of the devices and the queue. Nothing is sent. When the
// replay reaches the journal's end the run goes on live; the events that
// were answered `ok` but had not entered the history are queued again then.
//
// Compaction: every so many records the cycle hands over a snapshot of
// the run (its program, history and database, as text), and the file is
// replaced by its header, the snapshot and the accepted events still to
// serve. A resume restores the snapshot and replays only what followed.
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cycle/exog_queue.hpp"
#include "em/action_executor.hpp"
#include "em/exog_sink.hpp"
#include "journal/journal_writer.hpp"

namespace indigologd::journal {

// A snapshot of the run (run_snapshot.pl's text) and the cycle's counters at `step`.
struct RunSnapshot {
    long step = 0;
    std::string state;
    nlohmann::ordered_json counters = nlohmann::ordered_json::object();
};

struct ReplayedAction {
    bool has_outcome = false;  // false: sent before the crash, outcome never journaled
    std::string outcome;       // the device's outcome text, or "failed"
    bool dropped = false;      // found not executed after a crash: the step did not happen
    std::string device;
};

class CycleJournal {
public:
    // A new journal at `path` (emptied) for the application `identity`,
    // with a fresh seed. Throws std::runtime_error.
    static std::unique_ptr<CycleJournal> start(const std::string& path, nlohmann::ordered_json identity,
                                               cycle::ExogQueue& queue);
    // Reads `path` back to resume it. Throws JournalError (torn lines are
    // ignored; a foreign or corrupt journal is refused) or std::runtime_error.
    // The file is rewritten first (without a torn tail and the port events
    // that already entered the history).
    static std::unique_ptr<CycleJournal> resume(const std::string& path, const nlohmann::ordered_json& identity,
                                                cycle::ExogQueue& queue);

    // The random seed of the run: the cycle seeds Prolog's random generator
    // with seed + step before each step, so rndet/rpi choose the same again.
    long seed() const { return seed_; }

    // Cycle thread. True while recorded steps remain to be replayed; the
    // first call that finds none left queues the accepted events again.
    bool replaying();
    // Replay: the events that entered the history at `step` (none: empty).
    std::vector<em::ExogEvent> replay_events(long step);
    // Replay: what became of the action `term` at `step`. Throws
    // std::runtime_error when the journal recorded another action there
    // (the program does not do what it did: not the same run).
    ReplayedAction replay_action(long step, const std::string& term);

    // Live hooks.
    void absorbed(long step, const std::vector<em::ExogEvent>& entered);  // texts as they entered
    // Durable on return for a device's action; see docs/journal.md for the internal device's.
    void before_action(long step, const em::ActionOrder& order);
    void after_action(long step, const std::string& term, const std::string& outcome, bool dropped = false);
    void system(long step, const std::string& term);
    // A pause or its end (`pause`, `resume`, `step`: paused again after one
    // step), by the port, the inspector or the program's pause_exec; durable
    // on return. Any thread. A resumed run starts paused when the last one
    // was a pause.
    void control(const std::string& term);
    bool paused_at_crash() const { return paused_at_crash_; }
    void end(const std::string& status);

    // The exogenous port (JournalSink): appends the accepted event; the
    // caller syncs the returned seq before answering `ok`.
    long accept(const em::ExogEvent& event);
    JournalWriter& writer() { return *writer_; }

    // For the log: what the resume found.
    long replayed_actions() const { return replayed_actions_; }

    // Compaction. `records`: compact once this many records were appended
    // since the last snapshot (0: never).
    void set_compaction(long records) { compact_every_ = records; }
    // Cycle thread: a snapshot is due (live, not refused).
    bool compaction_due() const;
    // Cycle thread, between steps: replaces the file by the snapshot and
    // what it still needs. A failure to write it is logged, the old file
    // kept, and tried again later.
    void compact(const RunSnapshot& snapshot);
    // The run's state cannot be saved (`reason`, logged once): the journal
    // keeps the whole run.
    void refuse_snapshots(const std::string& reason);
    long compactions() const { return compactions_; }
    // Resumed: the snapshot to restore before the replay (none: nullptr).
    const RunSnapshot* resumed_snapshot() const { return has_snapshot_ ? &snapshot_ : nullptr; }

private:
    struct Entry {
        enum class Kind { absorb, action } kind;
        long step = 0;
        std::vector<em::ExogEvent> events;  // absorb
        std::string term;                   // action
        ReplayedAction action;
    };
    CycleJournal(cycle::ExogQueue& queue, long seed) : queue_(queue), seed_(seed) {}
    void finish_replay();
    bool step_fields(long step, const std::string& term);

    cycle::ExogQueue& queue_;
    long seed_;
    std::unique_ptr<JournalWriter> writer_;
    std::vector<Entry> entries_;
    std::size_t cursor_ = 0;
    bool replay_finished_ = true;
    std::vector<em::ExogEvent> pending_;  // answered `ok`, not in the history yet
    long replayed_actions_ = 0;
    static constexpr int kInternalBatch = 128;
    int unsynced_internal_ = 0;
    long compact_every_ = 0;
    long carried_records_ = 0;  // kept after the snapshot by the resume's rewrite
    bool snapshots_refused_ = false;
    long compactions_ = 0;
    long compacted_bytes_ = 0;  // the file's size right after the last compaction
    long failed_compaction_at_ = -1;  // records appended when it last failed
    bool has_snapshot_ = false;
    std::string fields_;  // the cycle thread's record being formatted
    bool paused_at_crash_ = false;
    std::mutex control_mutex_;
    long control_seq_ = 0;  // the last control record, retained: a compaction keeps it
    RunSnapshot snapshot_;
};

}  // namespace indigologd::journal
