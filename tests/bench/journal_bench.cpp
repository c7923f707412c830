// journal_step_us: median microseconds per cycle step with --journal on,
// the loop of step_bench (10 fluents, internal device) once the history
// holds 10 000 actions, against the same loop without the journal in the
// same process (journal_baseline_step_us, journal_step_ratio); the best
// median of 3 interleaved rounds of each. The journal
// is written on the build directory's disk: fdatasync is real work there.
//
// The journaled loops compact the journal as the daemon does by default
// (--journal-compact 10000).
//
// resume_ms_100k: milliseconds from reading the journal of a run of 100 000
// actions (compacted as by default: a snapshot and what followed it) to the
// first live action. resume_ms_100k_uncompacted: the same from a journal
// that kept all 100 000 actions (--journal-compact 0: the whole replay);
// that journal is the loop's own, extended to 100k steps by the pattern
// the run with the journal wrote.
//
// journal_sync_us: median microseconds of one durable append (write +
// fdatasync) on the build directory's disk: what an action to a device
// process adds to its step (the loop above runs on the internal device,
// whose intents are synced in batches: docs/journal.md).
//
// journal_step_us_tmpfs: the same loop with the journal on /dev/shm, where
// fdatasync costs nothing: what the journal costs apart from the disk.
#include <SWI-Prolog.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cycle/cycle.hpp"
#include "cycle/exog_queue.hpp"
#include "em/internal_device.hpp"
#include "journal/app_identity.hpp"
#include "journal/cycle_journal.hpp"
#include "journal/journal_reader.hpp"
#include "journal/journal_writer.hpp"
#include "log/log.hpp"
#include "prolog/runtime.hpp"
#include "trace/trace_writer.hpp"

using namespace indigologd;
using Clock = std::chrono::steady_clock;

namespace {

constexpr long kWindow = 1000;
// JOURNAL_BENCH_MARK, JOURNAL_BENCH_RESUME: smaller runs when looking into it.
long setting(const char* name, long otherwise) {
    const char* value = std::getenv(name);
    return value ? std::atol(value) : otherwise;
}
const long kMark = setting("JOURNAL_BENCH_MARK", 10000);
const long kResumeActions = setting("JOURNAL_BENCH_RESUME", 100000);

// Stamps every execution; stops the run after `total` of them.
class StampingDevice : public em::ActionExecutor {
public:
    explicit StampingDevice(long total) : total_(total) { stamps_.reserve(total + 1); }
    void stop_with(cycle::Cycle* cycle) { cycle_ = cycle; }
    em::ActionOutcome execute(const em::ActionOrder& order) override {
        stamps_.push_back(Clock::now());
        if (static_cast<long>(stamps_.size()) >= total_ && cycle_) cycle_->request_stop();
        return device_.execute(order);
    }
    double median_us(long from) const {
        std::vector<double> steps;
        for (long i = from; i < from + kWindow && i + 1 < static_cast<long>(stamps_.size()); ++i)
            steps.push_back(std::chrono::duration<double, std::micro>(stamps_[i + 1] - stamps_[i]).count());
        if (steps.empty()) return -1;
        std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
        return steps[steps.size() / 2];
    }
    const std::vector<Clock::time_point>& stamps() const { return stamps_; }

private:
    long total_;
    cycle::Cycle* cycle_ = nullptr;
    em::InternalDevice device_;
    std::vector<Clock::time_point> stamps_;
};

constexpr long kCompactEvery = 10000;  // the daemon's default --journal-compact

double run_loop(journal::CycleJournal* journal, cycle::ExogQueue& queue, long total = kMark + kWindow + 2) {
    StampingDevice device(total);
    trace::TraceWriter no_trace("");
    cycle::Cycle cycle(device, no_trace, queue);
    cycle.set_journal(journal);
    device.stop_with(&cycle);
    cycle.run({});
    return device.median_us(kMark);
}

}  // namespace

int main(int argc, char** argv) {
    log::set_level(std::getenv("JOURNAL_BENCH_LOG") ? log::Level::info : log::Level::warn);
    const std::string domain = argc > 1 ? argv[1] : std::string(TEST_SOURCE_DIR) + "/tests/bench/step_domain.pl";
    const std::string dir = std::string(TEST_BINARY_DIR) + "/journal_bench";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/run.journal";
    prolog::Runtime::initialize(argv[0]);
    prolog::Runtime::load_user_files({domain});
    const nlohmann::ordered_json identity = journal::application_identity({domain}, "", "");

    // Interleaved rounds, the best median of each kind: the machines here
    // are shared, and one round of either can land on a busy moment.
    constexpr int kRounds = 3;
    double baseline = 1e9, journaled = 1e9, on_shm = 1e9;
    const std::string shm = "/dev/shm/indigologd_journal_bench." + std::to_string(getpid());
    const bool have_shm = std::filesystem::is_directory("/dev/shm");
    for (int round = 0; round < kRounds; ++round) {
        {
            cycle::ExogQueue queue;
            baseline = std::min(baseline, run_loop(nullptr, queue));
        }
        {
            cycle::ExogQueue queue;
            auto journal = journal::CycleJournal::start(dir + "/compacted.journal", identity, queue);
            journal->set_compaction(kCompactEvery);
            journaled = std::min(journaled, run_loop(journal.get(), queue));
        }
        // The same on tmpfs, where fdatasync costs nothing: the journal's own
        // work per step, apart from the disk's.
        if (have_shm) {
            cycle::ExogQueue queue;
            auto journal = journal::CycleJournal::start(shm, identity, queue);
            journal->set_compaction(kCompactEvery);
            on_shm = std::min(on_shm, run_loop(journal.get(), queue));
            journal.reset();
            std::filesystem::remove(shm);
        }
    }
    {
        // Without compaction: its journal is the pattern of the 100k one below.
        cycle::ExogQueue queue;
        auto journal = journal::CycleJournal::start(path, identity, queue);
        run_loop(journal.get(), queue);
    }
    std::printf("journal_baseline_step_us: %.2f us\n", baseline);
    std::printf("journal_step_us: %.2f us\n", journaled);
    std::printf("journal_step_ratio: %.2f ratio\n", journaled / baseline);
    if (have_shm) {
        std::printf("journal_step_us_tmpfs: %.2f us\n", on_shm);
        std::printf("journal_step_ratio_tmpfs: %.2f ratio\n", on_shm / baseline);
    }

    // What an action to a device process pays on top: its intent is
    // fdatasynced before it is sent (the internal device's are batched).
    {
        journal::JournalWriter writer(dir + "/sync.journal", {journal::JournalWriter::line_of(1, "header", {})}, 2);
        std::vector<double> latencies;
        for (int i = 0; i < 200; ++i) {
            const Clock::time_point before = Clock::now();
            writer.append_durable("action", {{"step", i}, {"term", "inc(1)"}, {"device", "robot"}});
            latencies.push_back(std::chrono::duration<double, std::micro>(Clock::now() - before).count());
        }
        std::nth_element(latencies.begin(), latencies.begin() + latencies.size() / 2, latencies.end());
        std::printf("journal_sync_us: %.2f us\n", latencies[latencies.size() / 2]);
    }

    // The run's own journal says which action each step took; the 100k
    // journal goes on with the same period.
    journal::JournalContents contents = journal::read_journal(path);
    std::vector<std::string> period;
    for (const auto& record : contents.records) {
        if (record.value("kind", "") != "action") continue;
        if (record.value("step", 0L) != static_cast<long>(period.size()) + 1) break;
        period.push_back(record.value("term", ""));
        if (period.size() == 10) break;
    }
    if (period.size() != 10) {
        std::fprintf(stderr, "unexpected journal: no period of 10 actions\n");
        return 1;
    }
    std::vector<std::string> lines{contents.header.dump()};
    long seq = 2;
    for (long step = 1; step <= kResumeActions; ++step) {
        const std::string& term = period[(step - 1) % period.size()];
        lines.push_back(journal::JournalWriter::line_of(
            seq++, "action", {{"step", step}, {"term", term}, {"device", "internal"}, {"sensing", false}}));
        lines.push_back(journal::JournalWriter::line_of(
            seq++, "outcome", {{"step", step}, {"term", term}, {"outcome", "ok"}}));
    }
    { journal::JournalWriter write(path, lines, seq); }

    // The resume from the whole 100k journal, then from the compacted
    // journal of a real run of 100k actions.
    const auto resume = [&](const std::string& journal_path, const char* figure, long expect_replayed) {
        cycle::ExogQueue queue;
        StampingDevice device(1);  // the first live action ends the run
        trace::TraceWriter no_trace("");
        cycle::Cycle cycle(device, no_trace, queue);
        device.stop_with(&cycle);
        const Clock::time_point started = Clock::now();
        const std::clock_t cpu_started = std::clock();
        auto journal = journal::CycleJournal::resume(journal_path, identity, queue);
        cycle.set_journal(journal.get());
        cycle.run({});
        if (device.stamps().empty() || (expect_replayed >= 0 && journal->replayed_actions() != expect_replayed)) {
            std::fprintf(stderr, "the resume replayed %ld actions, expected %ld\n", journal->replayed_actions(),
                         expect_replayed);
            return false;
        }
        std::printf("%s: %.1f ms\n", figure,
                    std::chrono::duration<double, std::milli>(device.stamps().front() - started).count());
        // CPU time too: machines here are shared, and wall time shows it.
        std::printf("%s: %.1f ms\n", (std::string(figure) + "_cpu").c_str(),
                    1000.0 * (std::clock() - cpu_started) / CLOCKS_PER_SEC);
        std::printf("%s_replayed_actions: %ld count\n", figure, journal->replayed_actions());
        return true;
    };
    if (!resume(path, "resume_ms_100k_uncompacted", kResumeActions)) return 1;
    const std::string run_100k = dir + "/run_100k.journal";
    {
        cycle::ExogQueue queue;
        auto journal = journal::CycleJournal::start(run_100k, identity, queue);
        journal->set_compaction(kCompactEvery);
        run_loop(journal.get(), queue, kResumeActions);
        std::printf("journal_compactions_100k: %ld count\n", journal->compactions());
    }
    std::error_code ignored;
    std::printf("journal_bytes_100k: %ld bytes\n", static_cast<long>(std::filesystem::file_size(run_100k, ignored)));
    if (!resume(run_100k, "resume_ms_100k", -1)) return 1;
    std::filesystem::remove_all(dir);
    PL_cleanup(0);
    return 0;
}
