// The trace's observer (the broker publishes every record, issue 16): it
// gets each record's JSON text, in order, the same text as the file's
// lines, and records are made for it even when no trace file is kept.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "trace/trace_writer.hpp"

namespace {

using indigologd::trace::TraceWriter;

TEST(TraceObserver, SeesEveryRecordWithoutATraceFile) {
    TraceWriter trace("");
    EXPECT_FALSE(trace.enabled());
    std::vector<std::string> seen;
    trace.set_observer([&](const std::string& line) { seen.push_back(line); });
    EXPECT_TRUE(trace.enabled());
    trace.action("ask(1)", "mqtt", 1, std::nullopt);
    trace.exog("answer(1,1)", "mqtt:team/answers", std::chrono::system_clock::now());
    trace.end("[]", "final", 2);
    trace.action("late", "mqtt", 2, std::nullopt);  // nothing after the end
    ASSERT_EQ(seen.size(), 3u);
    EXPECT_NE(seen[0].find("\"seq\":1"), std::string::npos) << seen[0];
    EXPECT_NE(seen[0].find("\"kind\":\"action\",\"term\":\"ask(1)\",\"device\":\"mqtt\""), std::string::npos);
    EXPECT_NE(seen[1].find("\"source\":\"mqtt:team/answers\""), std::string::npos) << seen[1];
    EXPECT_NE(seen[2].find("\"kind\":\"end\""), std::string::npos);
    for (const auto& line : seen) EXPECT_EQ(line.find('\n'), std::string::npos);
}

TEST(TraceObserver, SeesWhatTheFileGets) {
    const std::string path = std::string(TEST_BINARY_DIR) + "/trace_observer_test." + std::to_string(::getpid());
    std::vector<std::string> seen;
    {
        TraceWriter trace(path);
        trace.set_observer([&](const std::string& line) { seen.push_back(line); });
        trace.system("wait");
        trace.device("lamp", "started");
        trace.set_observer({});  // removed: no more calls
        trace.system("wait");
    }
    std::ifstream in(path);
    std::vector<std::string> file;
    for (std::string line; std::getline(in, line);) file.push_back(line);
    std::remove(path.c_str());
    ASSERT_EQ(file.size(), 3u);
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(seen[0], file[0]);
    EXPECT_EQ(seen[1], file[1]);
}

}  // namespace
