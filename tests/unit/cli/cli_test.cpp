// The command line as a user meets it: exit codes for every way a run ends
// and for bad usage, by running the real indigologd executable.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

const std::string kDaemon = std::string(TEST_BINARY_DIR) + "/indigologd";
const std::string kData = std::string(TEST_SOURCE_DIR) + "/tests/unit/cli/";

struct Result {
    int code;
    std::string output;  // stdout and stderr
};

Result run(const std::string& args) {
    std::string command = kDaemon + " " + args + " 2>&1";
    Result result{-1, ""};
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
    int status = pclose(pipe);
    result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

}  // namespace

TEST(Cli, FinishedProgramExitsZero) {
    Result r = run(kData + "tiny_domain.pl");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("action 2: go_home"), std::string::npos) << r.output;
}

TEST(Cli, FailedProgramExitsOne) {
    Result r = run(kData + "tiny_domain.pl --program '[step, ?(false)]'");
    EXPECT_EQ(r.code, 1) << r.output;
}

TEST(Cli, ControllerSelectsTheMainProgram) {
    Result r = run(kData + "tiny_domain.pl --controller 2 --trace -");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(R"j("kind":"action","term":"go_home")j"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find(R"j("term":"step")j"), std::string::npos) << r.output;
}

TEST(Cli, NamedControlOfTheNewerGeneration) {
    Result r = run(kData + "tiny_domain.pl --controller twice --trace -");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(R"j("history_length":2)j"), std::string::npos) << r.output;
}

TEST(Cli, RuntimeFaultExitsThree) {
    // A condition that calls an undefined predicate: an error in the middle
    // of the run, reported with Prolog's message, traced, exit code 3.
    Result r = run(kData + "tiny_domain.pl --program '[step, ?(no_such_goal(1)), go_home]' --trace -");
    EXPECT_EQ(r.code, 3) << r.output;
    EXPECT_NE(r.output.find("no_such_goal/1"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(R"j("kind":"end")j"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(R"j("status":"error")j"), std::string::npos) << r.output;
}

TEST(Cli, SyntaxErrorIsALoadErrorWithFileAndLine) {
    Result r = run(kData + "syntax_error_domain.pl");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("syntax_error_domain.pl:3"), std::string::npos) << r.output;
}

TEST(Cli, MissingFileIsBadUsage) {
    Result r = run("/no/such/file.pl");
    EXPECT_EQ(r.code, 2) << r.output;
}

TEST(Cli, UnknownOptionIsBadUsage) {
    Result r = run("--no-such-option " + kData + "tiny_domain.pl");
    EXPECT_EQ(r.code, 2) << r.output;
}

TEST(Cli, NoMainProgramIsALoadError) {
    Result r = run(kData + "no_main_domain.pl");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("proc(main"), std::string::npos) << r.output;
}

TEST(Cli, BadProgramTermIsBadUsage) {
    Result r = run(kData + "tiny_domain.pl --program 'step('");
    EXPECT_EQ(r.code, 2) << r.output;
}

TEST(Cli, HelpAndVersionExitZero) {
    Result help = run("--help");
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.output.find("--controller"), std::string::npos) << help.output;
    Result version = run("--version");
    EXPECT_EQ(version.code, 0);
    EXPECT_NE(version.output.find("indigologd"), std::string::npos);
}

TEST(Cli, SensingScriptAnswersSensingActions) {
    Result r = run(kData + "tiny_domain.pl --program '[peek, if(door = open, step, go_home)]' --sensing " +
                   kData + "tiny_sensing.txt --trace -");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(R"j("term":"peek","device":"internal","n":1,"outcome":"open")j"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(R"j("term":"step")j"), std::string::npos) << r.output;
}

TEST(Cli, SigtermEndsAWaitingRunCleanly) {
    std::string trace = std::string(TEST_BINARY_DIR) + "/cli_sigterm_trace.jsonl";
    std::remove(trace.c_str());
    std::string command = "( " + kDaemon + " " + kData + "tiny_domain.pl --program '[wait, step]' --trace " +
                          trace + " & pid=$!; sleep 1; kill -TERM $pid; wait $pid ) >/dev/null 2>&1";
    int status = std::system(command.c_str());
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0);
    std::ifstream in(trace);
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(content.find(R"j("status":"halted")j"), std::string::npos) << content;
}

TEST(Cli, HelpDocumentsSignalsAndExitCodes) {
    Result help = run("--help");
    EXPECT_EQ(help.code, 0);
    for (const char* text : {"SIGTERM", "SIGHUP", "SIGUSR1", "SIGPIPE", "Exit codes", "halt(N)"})
        EXPECT_NE(help.output.find(text), std::string::npos) << text << " not in:\n" << help.output;
}

TEST(Cli, HaltInAConditionEndsTheRunAsHalted) {
    Result r = run(kData + "tiny_domain.pl --program '[step, stop, go_home]' --trace -");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("called halt(0): ending the run"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(R"j("kind":"end","term":)j"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(R"j("status":"halted","history_length":1,"reason":"halt(0) called by the application")j"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find(R"j("term":"go_home")j"), std::string::npos) << r.output;
}

TEST(Cli, HaltWithANonZeroStatusExitsOne) {
    Result r = run(kData + "tiny_domain.pl --program '[step, stop_with(2)]' --trace -");
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find(R"j("reason":"halt(2) called by the application")j"), std::string::npos) << r.output;
}

TEST(Cli, UnwritableTraceIsARuntimeFaultNamingTheTrace) {
    Result r = run(kData + "tiny_domain.pl --trace /dev/full");
    EXPECT_EQ(r.code, 3) << r.output;
    EXPECT_NE(r.output.find("cannot write the trace /dev/full"), std::string::npos) << r.output;
}

TEST(Cli, UnopenableTraceIsBadUsage) {
    Result r = run(kData + "tiny_domain.pl --trace /no/such/dir/trace.jsonl");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("/no/such/dir/trace.jsonl"), std::string::npos) << r.output;
}
