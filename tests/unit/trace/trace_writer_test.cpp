// The trace writer on real files: records, the end record last, reopening
// after the file was moved (SIGHUP), write errors (/dev/full), and records
// gathered by its writer thread: none lost, in order, each in the file soon.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "trace/trace_writer.hpp"

namespace {

using indigologd::trace::TraceWriter;

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

int lines(const std::string& text) {
    int n = 0;
    for (char c : text) n += c == '\n';
    return n;
}

class TraceWriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::string(TEST_BINARY_DIR) + "/trace_writer_test." + std::to_string(::getpid());
        std::remove((dir_ + ".jsonl").c_str());
        std::remove((dir_ + ".jsonl.1").c_str());
        path_ = dir_ + ".jsonl";
    }
    void TearDown() override {
        std::remove(path_.c_str());
        std::remove((path_ + ".1").c_str());
    }
    std::string dir_, path_;
};

TEST_F(TraceWriterTest, NothingIsWrittenAfterTheEndRecord) {
    {
        TraceWriter trace(path_);
        trace.system("wait");
        trace.set_end_reason("SIGTERM");
        trace.set_end_reason("second reason, ignored");
        trace.end("[]", "halted", 3);
        trace.system("late");
        trace.record("status", {{"term", "status"}});
        EXPECT_FALSE(trace.failed());
    }
    const std::string text = slurp(path_);
    EXPECT_EQ(lines(text), 2) << text;
    EXPECT_NE(text.find(R"j("kind":"end","term":"[]","status":"halted","history_length":3,"reason":"SIGTERM")j"),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("late"), std::string::npos) << text;
}

TEST_F(TraceWriterTest, ANewTraceEmptiesTheFileUnlessAppending) {
    { std::ofstream(path_) << "{\"old\":1}\n"; }
    {
        TraceWriter trace(path_);  // --trace: one trace, one run
        trace.system("fresh");
    }
    std::string text = slurp(path_);
    EXPECT_EQ(text.find("old"), std::string::npos) << text;
    EXPECT_EQ(lines(text), 1) << text;
    {
        TraceWriter trace(path_, true);  // --trace-append
        trace.system("added");
    }
    text = slurp(path_);
    EXPECT_NE(text.find("fresh"), std::string::npos) << text;
    EXPECT_NE(text.find("added"), std::string::npos) << text;
    EXPECT_EQ(lines(text), 2) << text;
}

TEST_F(TraceWriterTest, ReopenOfTheSameFileAppends) {
    TraceWriter trace(path_);  // emptied at the start, never at a SIGHUP
    trace.system("before");
    EXPECT_EQ(trace.reopen(), "reopened the trace " + path_);
    trace.system("after");
    ASSERT_TRUE(trace.flush());  // records gather up to flush_interval otherwise
    const std::string text = slurp(path_);
    EXPECT_NE(text.find("before"), std::string::npos) << text;
    EXPECT_NE(text.find("after"), std::string::npos) << text;
}

TEST_F(TraceWriterTest, ReopenGoesOnInANewFileOfTheSameName) {
    TraceWriter trace(path_);
    trace.system("first");
    ASSERT_EQ(std::rename(path_.c_str(), (path_ + ".1").c_str()), 0);
    EXPECT_EQ(trace.reopen(), "reopened the trace " + path_);
    trace.system("second");
    trace.end("[]", "final", 0);
    const std::string old_file = slurp(path_ + ".1"), new_file = slurp(path_);
    EXPECT_NE(old_file.find("first"), std::string::npos) << old_file;
    EXPECT_EQ(old_file.find("second"), std::string::npos) << old_file;
    EXPECT_NE(new_file.find(R"j("seq":2,)j"), std::string::npos) << new_file;  // the numbering goes on
    EXPECT_NE(new_file.find("second"), std::string::npos) << new_file;
    EXPECT_NE(new_file.find(R"j("kind":"end")j"), std::string::npos) << new_file;
}

TEST_F(TraceWriterTest, ReopenOfAPathThatCannotBeOpenedKeepsTheOldFile) {
    // A file in a directory that goes away: the new open fails.
    const std::string sub = dir_ + ".d";
    ASSERT_EQ(::mkdir(sub.c_str(), 0700), 0);
    const std::string inner = sub + "/trace.jsonl";
    {
        TraceWriter trace(inner);
        trace.system("first");
        ASSERT_EQ(std::rename(inner.c_str(), path_.c_str()), 0);
        ASSERT_EQ(::rmdir(sub.c_str()), 0);
        EXPECT_NE(trace.reopen().find("writing on to the old file"), std::string::npos);
        trace.system("second");
        EXPECT_FALSE(trace.failed());
    }
    const std::string text = slurp(path_);
    EXPECT_NE(text.find("second"), std::string::npos) << text;
}

TEST_F(TraceWriterTest, ReopenWithoutAFileDoesNothing) {
    TraceWriter none("");
    EXPECT_EQ(none.reopen(), "no trace to reopen");
    TraceWriter out("-");
    EXPECT_EQ(out.name(), "stdout");
    EXPECT_NE(out.reopen().find("stdout"), std::string::npos);
}

TEST_F(TraceWriterTest, GatheredRecordsAreAllWrittenInOrder) {
    {
        TraceWriter trace(path_);
        for (int i = 0; i < 5000; ++i) trace.action("inc(" + std::to_string(i) + ")", "internal", i + 1, std::nullopt);
    }  // no end record: destruction writes the rest
    std::ifstream in(path_);
    std::string line;
    long expected = 1;
    while (std::getline(in, line)) {
        const auto j = nlohmann::json::parse(line);
        EXPECT_EQ(j.at("seq").get<long>(), expected) << line;
        EXPECT_EQ(j.at("term").get<std::string>(), "inc(" + std::to_string(expected - 1) + ")");
        ++expected;
    }
    EXPECT_EQ(expected, 5001);
}

TEST_F(TraceWriterTest, TheTraceIsCompleteWhenTheEndRecordReturns) {
    TraceWriter trace(path_);
    for (int i = 0; i < 100; ++i) trace.system("wait");
    trace.end("[]", "final", 100);
    EXPECT_EQ(lines(slurp(path_)), 101);  // the writer is still alive
}

TEST_F(TraceWriterTest, AFollowerSeesARecordWithoutAnyEnd) {
    TraceWriter trace(path_);
    trace.system("first");   // written at once
    trace.system("second");  // gathered, then written by the writer thread
    bool seen = false;
    for (int i = 0; i < 500 && !seen; ++i) {
        seen = slurp(path_).find("second") != std::string::npos;
        if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(seen) << slurp(path_);
    trace.system("third");
    EXPECT_TRUE(trace.flush());
    EXPECT_NE(slurp(path_).find("third"), std::string::npos);
}

TEST_F(TraceWriterTest, RecordsAreTheJsonTheyWereBefore) {
    {
        TraceWriter trace(path_);
        trace.action("say('caf\xc3\xa9 \"x\"\\n')", "sim", 3, std::string("ok"));
        trace.exog("bad\xff", "port", std::chrono::system_clock::time_point{});
        trace.device("sim", "connected");
        trace.record("debug", {{"term", "debug_exec"}, {"fluents", {{"loc", "kitchen"}}}, {"n", 2}});
    }
    std::ifstream in(path_);
    std::string line;
    std::vector<nlohmann::json> records;
    while (std::getline(in, line)) records.push_back(nlohmann::json::parse(line));
    ASSERT_EQ(records.size(), 4u);
    EXPECT_EQ(records[0].at("kind"), "action");
    EXPECT_EQ(records[0].at("term"), "say('caf\xc3\xa9 \"x\"\\n')");
    EXPECT_EQ(records[0].at("device"), "sim");
    EXPECT_EQ(records[0].at("n"), 3);
    EXPECT_EQ(records[0].at("outcome"), "ok");
    EXPECT_EQ(records[1].at("term"), "bad\xef\xbf\xbd");  // invalid UTF-8 replaced, never dropped
    EXPECT_EQ(records[1].at("arrived"), "1970-01-01T00:00:00.000Z");
    EXPECT_EQ(records[2].at("event"), "connected");
    EXPECT_EQ(records[3].at("fluents").at("loc"), "kitchen");
    EXPECT_EQ(records[3].at("n"), 2);
    for (std::size_t i = 0; i < records.size(); ++i) {
        EXPECT_EQ(records[i].at("seq"), static_cast<long>(i + 1));
        const std::string time = records[i].at("time");
        EXPECT_EQ(time.size(), 24u) << time;  // 2026-12-21T10:58:20.123Z
        EXPECT_EQ(time.back(), 'Z');
    }
}

TEST(TraceWriterFailure, AWriteErrorIsReportedOnceAndLaterRecordsAreDropped) {
    TraceWriter trace("/dev/full");
    std::atomic<int> calls{0};
    trace.on_failure([&] { ++calls; });
    EXPECT_FALSE(trace.failed());
    trace.system("wait");
    EXPECT_TRUE(trace.failed());
    EXPECT_EQ(trace.failure(), "cannot write the trace /dev/full: No space left on device");
    trace.system("again");
    trace.end("[]", "halted", 0);
    EXPECT_EQ(calls.load(), 1);
}

TEST(TraceWriterFailure, AFileThatCannotBeOpenedThrowsNamingIt) {
    try {
        TraceWriter trace("/no/such/dir/trace.jsonl");
        FAIL() << "no exception";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find("/no/such/dir/trace.jsonl"), std::string::npos) << error.what();
    }
}

}  // namespace
