// What the cycle publishes and the trace feeds: the snapshot board keeps the
// latest snapshot and a bounded set of fluent values by history length;
// the ring keeps the last records and wakes its reader once per burst.
#include "inspector/record_ring.hpp"
#include "inspector/snapshot_board.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace indigologd::inspector {
namespace {

std::shared_ptr<const Snapshot> at(long length, long seq, const char* value) {
    auto s = std::make_shared<Snapshot>();
    s->history_length = length;
    s->trace_seq = seq;
    s->fluents = std::make_shared<const nlohmann::ordered_json>(nlohmann::ordered_json{{"f", value}});
    return s;
}

TEST(SnapshotBoard, LatestAndBoundedFluentHistory) {
    SnapshotBoard board(2);
    EXPECT_EQ(board.latest(), nullptr);
    board.publish(at(1, 4, "a"));
    board.publish(at(1, 6, "b"));  // same length again: values updated, first seq kept
    ASSERT_TRUE(board.fluents_at(1));
    EXPECT_EQ(board.fluents_at(1)->seq, 4);
    EXPECT_EQ((*board.fluents_at(1)->fluents)["f"], "b");
    board.publish(at(2, 8, "c"));
    board.publish(at(3, 9, "d"));
    EXPECT_FALSE(board.fluents_at(1));  // only 2 kept
    EXPECT_EQ(board.kept().size(), 2u);
    EXPECT_EQ(board.kept().front().at, 2);
    EXPECT_EQ(board.latest()->history_length, 3);
}

TEST(SnapshotBoard, StepTiming) {
    SnapshotBoard board;
    EXPECT_FALSE(board.step_running_for());
    board.step_started();
    EXPECT_TRUE(board.step_running_for());
    board.step_ended();
    EXPECT_FALSE(board.step_running_for());
}

// A reader on another thread always sees a whole snapshot, the writer never waits.
TEST(SnapshotBoard, ConcurrentPublishAndRead) {
    SnapshotBoard board(10);
    std::atomic<bool> done{false};
    std::thread reader([&] {
        while (!done) {
            auto s = board.latest();
            if (s) {
                ASSERT_EQ((*s->fluents)["f"], std::to_string(s->history_length));
            }
        }
    });
    for (long i = 0; i < 20000; ++i) board.publish(at(i, i, std::to_string(i).c_str()));
    done = true;
    reader.join();
    EXPECT_EQ(board.latest()->history_length, 19999);
}

TEST(RecordRing, KeepsTheLastRecords) {
    RecordRing ring(3);
    for (long seq = 1; seq <= 5; ++seq) ring.append(seq, "r" + std::to_string(seq));
    RecordRing::Slice slice = ring.since(1, 100);
    EXPECT_EQ(slice.first_kept, 3);
    EXPECT_EQ(slice.last, 5);
    ASSERT_EQ(slice.records.size(), 3u);
    EXPECT_EQ(slice.records[0].json, "r3");
    slice = ring.since(5, 100);
    ASSERT_EQ(slice.records.size(), 1u);
    EXPECT_EQ(slice.records[0].seq, 5);
    EXPECT_TRUE(ring.since(6, 100).records.empty());
    EXPECT_EQ(ring.since(1, 2).records.size(), 2u);
    ring.append(1, "again");  // a new run (seq restarts): the old one is dropped
    EXPECT_EQ(ring.since(1, 100).records.size(), 1u);
}

TEST(RecordRing, OneWakeUpPerBurst) {
    RecordRing ring(100);
    int wakes = 0;
    ring.on_append([&] { ++wakes; });
    for (long seq = 1; seq <= 10; ++seq) ring.append(seq, "r");
    EXPECT_EQ(wakes, 1);
    ring.rearm();
    ring.append(11, "r");
    EXPECT_EQ(wakes, 2);
    ring.on_append({});
    ring.rearm();
    ring.append(12, "r");
    EXPECT_EQ(wakes, 2);
}

}  // namespace
}  // namespace indigologd::inspector
