// The write-ahead journal on real files: records written and read back, a
// torn last line ignored, a corrupt or foreign journal refused, group commit
// (every record up to a synced seq is in the file, in seq order), and the
// replay cursor of a resumed journal; compaction (a snapshot replaces the
// records it stands for, the accepted events still to serve are kept).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cycle/exog_queue.hpp"
#include "journal/app_identity.hpp"
#include "journal/cycle_journal.hpp"
#include "journal/journal_reader.hpp"
#include "journal/journal_sink.hpp"
#include "journal/journal_writer.hpp"

namespace {

using namespace indigologd;
using journal::CycleJournal;
using journal::JournalError;
using journal::JournalWriter;

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

class JournalTest : public ::testing::Test {
protected:
    void SetUp() override {
        // On the build's disk, not tmpfs: fdatasync does real work there.
        dir_ = std::string(TEST_BINARY_DIR) + "/journal_test." + std::to_string(getpid()) + "." +
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
        std::filesystem::create_directories(dir_);
        app_ = dir_ + "/app.pl";
        std::ofstream(app_) << "proc(main, []).\n";
        path_ = dir_ + "/run.journal";
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    nlohmann::ordered_json identity(const std::string& program = "") {
        return journal::application_identity({app_}, program, "");
    }
    // An action to the device "dev" at `step`, and its outcome.
    void act(CycleJournal& j, long step, const std::string& action, const std::string& outcome = "ok") {
        j.before_action(step, order(action));
        j.after_action(step, action, outcome);
    }
    em::ActionOrder order(const std::string& action) {
        em::ActionOrder o;
        o.action = action;
        o.code = action;
        o.device = "dev";
        return o;
    }
    std::string dir_, app_, path_;
};

TEST_F(JournalTest, RecordsAreWrittenAndReadBack) {
    cycle::ExogQueue queue;
    {
        auto j = CycleJournal::start(path_, identity(), queue);
        act(*j, 1, "incr");
        j->system(2, "stop_interrupts");
        j->end("final");
    }
    const journal::JournalContents read = journal::read_journal(path_);
    EXPECT_EQ(read.header["kind"], "header");
    EXPECT_EQ(read.header["files_hash"], identity()["files_hash"]);
    ASSERT_EQ(read.records.size(), 4u);
    EXPECT_EQ(read.records[0]["kind"], "action");
    EXPECT_EQ(read.records[0]["term"], "incr");
    EXPECT_EQ(read.records[0]["seq"], 2);
    EXPECT_EQ(read.records[1]["kind"], "outcome");
    EXPECT_EQ(read.records[3]["kind"], "end");
    EXPECT_FALSE(read.torn);
}

TEST_F(JournalTest, ActionIntentIsOnDiskWhenBeforeActionReturns) {
    cycle::ExogQueue queue;
    auto j = CycleJournal::start(path_, identity(), queue);
    j->before_action(1, order("incr"));
    // Read while the writer is still open: the intent must already be there.
    EXPECT_NE(slurp(path_).find("\"term\":\"incr\""), std::string::npos);
}

TEST_F(JournalTest, TornLastLineIsIgnored) {
    cycle::ExogQueue queue;
    {
        auto j = CycleJournal::start(path_, identity(), queue);
        act(*j, 1, "incr");
    }
    std::ofstream(path_, std::ios::app) << "{\"seq\":4,\"kind\":\"action\",\"ste";  // crash mid-write
    const journal::JournalContents read = journal::read_journal(path_);
    EXPECT_TRUE(read.torn);
    EXPECT_EQ(read.records.size(), 2u);
    // Resuming rewrites the file without the torn tail.
    auto resumed = CycleJournal::resume(path_, identity(), queue);
    resumed->system(2, "wait");
    resumed.reset();
    const journal::JournalContents again = journal::read_journal(path_);
    EXPECT_FALSE(again.torn);
    ASSERT_EQ(again.records.size(), 3u);
    EXPECT_EQ(again.records[2]["kind"], "system");
}

TEST_F(JournalTest, CorruptLineInTheMiddleIsRefused) {
    cycle::ExogQueue queue;
    { auto j = CycleJournal::start(path_, identity(), queue); }
    std::ofstream(path_, std::ios::app) << "garbage\n{\"seq\":3,\"kind\":\"end\"}\n";
    EXPECT_THROW(journal::read_journal(path_), JournalError);
}

TEST_F(JournalTest, NotAJournalIsRefused) {
    std::ofstream(path_) << "{\"seq\":1,\"kind\":\"start\"}\n";
    EXPECT_THROW(journal::read_journal(path_), JournalError);
}

TEST_F(JournalTest, ForeignJournalIsRefused) {
    cycle::ExogQueue queue;
    { auto j = CycleJournal::start(path_, identity(), queue); }
    // Another program.
    try {
        CycleJournal::resume(path_, identity("[incr]"), queue);
        FAIL() << "resumed with another program";
    } catch (const JournalError& error) {
        EXPECT_NE(std::string(error.what()).find("another application"), std::string::npos) << error.what();
    }
    // The same file, changed.
    std::ofstream(app_, std::ios::app) << "% edited\n";
    EXPECT_THROW(CycleJournal::resume(path_, identity(), queue), JournalError);
}

TEST_F(JournalTest, GroupCommitKeepsSeqOrderAndDurability) {
    JournalWriter writer(path_, {JournalWriter::line_of(1, "header", {{"format", 1}})}, 2);
    constexpr int kThreads = 6, kEach = 100;
    std::atomic<bool> bad{false};
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([&, t] {
            for (int i = 0; i < kEach; ++i) {
                const long seq = writer.append_durable("exog", {{"term", "e(" + std::to_string(t) + "," +
                                                                            std::to_string(i) + ")"}});
                // Once sync returns, the record is in the file.
                if (slurp(path_).find("\"seq\":" + std::to_string(seq) + ",") == std::string::npos) bad = true;
            }
        });
    }
    for (std::thread& thread : threads) thread.join();
    EXPECT_FALSE(bad.load()) << "a synced record was not in the file";
    const journal::JournalContents read = journal::read_journal(path_);
    ASSERT_EQ(read.records.size(), static_cast<std::size_t>(kThreads * kEach));
    long previous = 1;
    for (const auto& record : read.records) {
        EXPECT_EQ(record["seq"].get<long>(), previous + 1) << "records out of seq order";
        previous = record["seq"].get<long>();
    }
    EXPECT_LE(writer.syncs(), kThreads * kEach);
    std::printf("group commit: %d records, %ld fdatasyncs\n", kThreads * kEach, writer.syncs());
}

TEST_F(JournalTest, ResumeReplaysStepsAndServesAcceptedEvents) {
    {
        cycle::ExogQueue queue;
        auto j = CycleJournal::start(path_, identity(), queue);
        journal::JournalSink sink(*j, queue);
        em::ExogEvent a;
        a.text = "arrive(1)";
        a.source = "port";
        ASSERT_TRUE(sink.offer(a));
        em::ExogEvent b = a;
        b.text = "arrive(2)";
        ASSERT_TRUE(sink.offer(b));
        std::vector<em::ExogEvent> taken = queue.take_all();
        ASSERT_EQ(taken.size(), 2u);
        EXPECT_GT(taken[0].journal_id, 0);
        taken.pop_back();  // only arrive(1) entered the history before the crash
        j->absorbed(0, taken);
        act(*j, 1, "incr");
        j->before_action(2, order("look"));  // sent, then the crash
    }
    cycle::ExogQueue queue;
    auto j = CycleJournal::resume(path_, identity(), queue);
    ASSERT_TRUE(j->replaying());
    std::vector<em::ExogEvent> events = j->replay_events(0);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].text, "arrive(1)");
    EXPECT_THROW(j->replay_action(1, "decr"), std::runtime_error);
    journal::ReplayedAction first = j->replay_action(1, "incr");
    EXPECT_TRUE(first.has_outcome);
    EXPECT_EQ(first.outcome, "ok");
    EXPECT_EQ(queue.size(), 0u) << "accepted events wait for the replay's end";
    journal::ReplayedAction last = j->replay_action(2, "look");
    EXPECT_FALSE(last.has_outcome) << "its outcome was never journaled: uncertain";
    EXPECT_FALSE(j->replaying());
    std::vector<em::ExogEvent> pending = queue.take_all();
    ASSERT_EQ(pending.size(), 1u);
    EXPECT_EQ(pending[0].text, "arrive(2)");
}

TEST_F(JournalTest, CompactionKeepsTheHeaderTheSnapshotAndTheRetainedRecords) {
    JournalWriter writer(path_, {JournalWriter::line_of(1, "header", {{"format", 1}})}, 2);
    for (int i = 0; i < 50; ++i) writer.append("action", {{"step", i}, {"term", "a"}});
    const long kept = writer.append("exog", {{"term", "kept"}}, true);
    const long served = writer.append("exog", {{"term", "served"}}, true);
    writer.release(served);
    writer.sync(served);
    EXPECT_EQ(writer.appended_since_compaction(), 52);
    const long before = writer.size_bytes();
    const long snapshot = writer.compact("snapshot", {{"step", 50}, {"state", "s"}});
    EXPECT_GT(snapshot, served);
    EXPECT_EQ(writer.appended_since_compaction(), 0);
    EXPECT_LT(writer.size_bytes(), before / 5);
    writer.append_durable("action", {{"step", 51}, {"term", "b"}});
    const journal::JournalContents read = journal::read_journal(path_);
    EXPECT_EQ(read.header.value("format", 0), 1);
    ASSERT_EQ(read.records.size(), 3u) << slurp(path_);
    EXPECT_EQ(read.records[0]["kind"], "snapshot");
    EXPECT_EQ(read.records[0]["seq"].get<long>(), snapshot);
    EXPECT_EQ(read.records[1]["term"], "kept");
    EXPECT_EQ(read.records[1]["seq"].get<long>(), kept) << "a retained record keeps its seq (its id)";
    EXPECT_EQ(read.records[2]["term"], "b");
    EXPECT_EQ(read.last_seq, snapshot + 1);
    EXPECT_FALSE(std::filesystem::exists(path_ + ".tmp"));
}

TEST_F(JournalTest, CompactionWhileEventsArriveLosesNoAcceptedEvent) {
    JournalWriter writer(path_, {JournalWriter::line_of(1, "header", {{"format", 1}})}, 2);
    std::atomic<bool> done{false};
    std::vector<long> accepted;
    std::thread port([&] {
        for (int i = 0; i < 300; ++i) {
            // As the port does: appended retained, synced before its `ok`.
            const long seq = writer.append("exog", {{"term", "e(" + std::to_string(i) + ")"}}, true);
            writer.sync(seq);
            accepted.push_back(seq);
        }
        done = true;
    });
    int compactions = 0;
    while (!done.load()) {
        writer.append("action", {{"term", "a"}});
        writer.compact("snapshot", {{"state", std::to_string(compactions)}});
        ++compactions;
    }
    port.join();
    const journal::JournalContents read = journal::read_journal(path_);
    std::set<long> in_file;
    for (const auto& record : read.records)
        if (record["kind"] == "exog") in_file.insert(record["seq"].get<long>());
    for (long seq : accepted) EXPECT_TRUE(in_file.count(seq)) << "accepted event " << seq << " lost";
    EXPECT_EQ(in_file.size(), accepted.size());
    std::printf("%d compactions while 300 events arrived\n", compactions);
}

TEST_F(JournalTest, ResumeStartsFromTheSnapshotAndKeepsEventsToServe) {
    {
        cycle::ExogQueue queue;
        auto j = CycleJournal::start(path_, identity(), queue);
        j->set_compaction(4);
        journal::JournalSink sink(*j, queue);
        act(*j, 1, "incr");
        em::ExogEvent a;
        a.text = "arrive(1)";
        a.source = "port";
        ASSERT_TRUE(sink.offer(a));  // accepted, not in the history at the snapshot
        EXPECT_FALSE(j->compaction_due());
        act(*j, 2, "incr");
        ASSERT_TRUE(j->compaction_due());
        journal::RunSnapshot snapshot;
        snapshot.step = 2;
        snapshot.state = "state-at-2";
        snapshot.counters = {{"domain_actions", 2}};
        j->compact(snapshot);
        EXPECT_EQ(j->compactions(), 1);
        EXPECT_FALSE(j->compaction_due());
        act(*j, 3, "look", "7");
        std::vector<em::ExogEvent> taken = queue.take_all();
        ASSERT_EQ(taken.size(), 1u);
        j->absorbed(3, taken);
        j->before_action(4, order("incr"));  // sent, then the crash
    }
    cycle::ExogQueue queue;
    auto j = CycleJournal::resume(path_, identity(), queue);
    const journal::RunSnapshot* snapshot = j->resumed_snapshot();
    ASSERT_NE(snapshot, nullptr);
    EXPECT_EQ(snapshot->step, 2);
    EXPECT_EQ(snapshot->state, "state-at-2");
    EXPECT_EQ(snapshot->counters.value("domain_actions", 0), 2);
    ASSERT_TRUE(j->replaying());
    journal::ReplayedAction look = j->replay_action(3, "look");
    EXPECT_EQ(look.outcome, "7");
    std::vector<em::ExogEvent> events = j->replay_events(3);
    ASSERT_EQ(events.size(), 1u) << "the event kept by the compaction entered the history after it";
    EXPECT_EQ(events[0].text, "arrive(1)");
    EXPECT_FALSE(j->replay_action(4, "incr").has_outcome);
    EXPECT_FALSE(j->replaying());
    EXPECT_EQ(queue.size(), 0u) << "arrive(1) is served once, by the replay";
}

TEST_F(JournalTest, RefusedSnapshotsMeanNoCompaction) {
    cycle::ExogQueue queue;
    auto j = CycleJournal::start(path_, identity(), queue);
    j->set_compaction(1);
    j->before_action(1, order("incr"));
    ASSERT_TRUE(j->compaction_due());
    j->refuse_snapshots("a Prolog agent");
    EXPECT_FALSE(j->compaction_due());
}

TEST_F(JournalTest, TheLastPauseSurvivesCompactionAndResume) {
    {
        cycle::ExogQueue queue;
        auto j = CycleJournal::start(path_, identity(), queue);
        j->set_compaction(2);
        j->control("pause");
        j->control("resume");
        act(*j, 1, "incr");
        j->control("pause");
        ASSERT_TRUE(j->compaction_due());
        journal::RunSnapshot snapshot;
        snapshot.step = 1;
        snapshot.state = "s";
        j->compact(snapshot);
    }
    const journal::JournalContents read = journal::read_journal(path_);
    long controls = 0;
    for (const auto& record : read.records) controls += record["kind"] == "control";
    EXPECT_EQ(controls, 1) << "only the last pause or resume is kept";
    {
        cycle::ExogQueue queue;
        auto j = CycleJournal::resume(path_, identity(), queue);
        EXPECT_TRUE(j->paused_at_crash());
        j->control("resume");
    }
    cycle::ExogQueue queue;
    auto j = CycleJournal::resume(path_, identity(), queue);
    EXPECT_FALSE(j->paused_at_crash());
}

TEST_F(JournalTest, ALargeSnapshotIsNotWrittenAgainBeforeTheFileDoubles) {
    cycle::ExogQueue queue;
    auto j = CycleJournal::start(path_, identity(), queue);
    j->set_compaction(2);
    act(*j, 1, "incr");
    ASSERT_TRUE(j->compaction_due());
    journal::RunSnapshot snapshot;
    snapshot.step = 1;
    snapshot.state = std::string(50000, 'x');
    j->compact(snapshot);
    long step = 1;
    for (; step < 20; ++step) {
        act(*j, step + 1, "incr");
    }
    EXPECT_FALSE(j->compaction_due()) << "40 records on a 50 kB snapshot: not yet";
    while (!j->compaction_due() && step < 5000) {
        ++step;
        act(*j, step, "incr");
    }
    EXPECT_TRUE(j->compaction_due());
    EXPECT_GT(step, 300) << "due only once the records weigh as much as the snapshot";
}

TEST_F(JournalTest, HandWrittenStepRecordsAreTheSameJsonAsTheGeneralOnes) {
    cycle::ExogQueue queue;
    {
        auto j = CycleJournal::start(path_, identity(), queue);
        em::ActionOrder o = order("say(\"hi\\there\", 'A b')");
        o.sensing = true;
        j->before_action(7, o);
        j->after_action(7, o.action, "yes\n");
        j->before_action(8, order("caf\u00e9"));  // beyond ASCII: through nlohmann-json
        j->after_action(8, "caf\u00e9", "ok");
        j->end("final");
    }
    const journal::JournalContents read = journal::read_journal(path_);
    ASSERT_EQ(read.records.size(), 5u);
    EXPECT_EQ(read.lines[0], JournalWriter::line_of(2, "action", {{"step", 7}, {"term", "say(\"hi\\there\", 'A b')"},
                                                                  {"device", "dev"}, {"sensing", true}}));
    EXPECT_EQ(read.lines[1], JournalWriter::line_of(3, "outcome", {{"step", 7}, {"term", "say(\"hi\\there\", 'A b')"},
                                                                   {"outcome", "yes\n"}}));
    EXPECT_EQ(read.records[2]["term"], "caf\u00e9");
    EXPECT_EQ(read.records[3]["outcome"], "ok");
}

TEST_F(JournalTest, InternalActionsReachTheFileInBatchesWithoutFdatasync) {
    cycle::ExogQueue queue;
    auto j = CycleJournal::start(path_, identity(), queue);
    const long syncs = j->writer().syncs();
    em::ActionOrder internal = order("tick");
    internal.device = "internal";
    for (int step = 1; step <= 200; ++step) {
        j->before_action(step, internal);
        j->after_action(step, "tick", "ok");
    }
    EXPECT_EQ(j->writer().syncs(), syncs) << "an internal action is never synced on its own";
    const journal::JournalContents read = journal::read_journal(path_);
    // The first batch of 128 intents (with the outcomes before the 128th) is in the file.
    EXPECT_GE(read.records.size(), 255u);
    EXPECT_LT(read.records.size(), 400u) << "what follows the last batch waits in memory";
    j->before_action(201, order("look"));  // a device's action: synced, with all before it
    EXPECT_EQ(journal::read_journal(path_).records.size(), 401u);
}

TEST_F(JournalTest, ACompactionThatCannotWriteKeepsTheJournalAsItWas) {
    cycle::ExogQueue queue;
    auto j = CycleJournal::start(path_, identity(), queue);
    j->set_compaction(2);
    act(*j, 1, "incr");
    j->before_action(2, order("incr"));
    // The new file cannot be made (its temporary name is taken by a directory).
    std::filesystem::create_directory(path_ + ".tmp");
    ASSERT_TRUE(j->compaction_due());
    journal::RunSnapshot snapshot;
    snapshot.step = 2;
    snapshot.state = "s";
    j->compact(snapshot);
    EXPECT_EQ(j->compactions(), 0);
    EXPECT_FALSE(j->compaction_due()) << "not tried again at once";
    j->after_action(2, "incr", "ok");
    j->before_action(3, order("look"));  // the journal goes on: synced, readable
    journal::JournalContents read = journal::read_journal(path_);
    ASSERT_EQ(read.records.size(), 5u);
    EXPECT_EQ(read.records[4]["term"], "look");
    // Once it can, it compacts.
    std::filesystem::remove(path_ + ".tmp");
    for (int step = 4; step < 8; ++step) {
        j->after_action(step - 1, "x", "ok");
        j->before_action(step, order("incr"));
    }
    ASSERT_TRUE(j->compaction_due());
    snapshot.step = 7;
    j->compact(snapshot);
    EXPECT_EQ(j->compactions(), 1);
    read = journal::read_journal(path_);
    ASSERT_FALSE(read.records.empty());
    EXPECT_EQ(read.records[0]["kind"], "snapshot");
}

}  // namespace
