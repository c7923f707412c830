// The write-ahead journal on real files: records written and read back, a
// torn last line ignored, a corrupt or foreign journal refused, group commit
// (every record up to a synced seq is in the file, in seq order), and the
// replay cursor of a resumed journal.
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
        j->before_action(1, order("incr"));
        j->after_action(1, "incr", "ok");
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
        j->before_action(1, order("incr"));
        j->after_action(1, "incr", "ok");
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
        j->before_action(1, order("incr"));
        j->after_action(1, "incr", "ok");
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

}  // namespace
