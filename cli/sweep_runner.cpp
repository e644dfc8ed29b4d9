#include "cli/sweep_runner.h"

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "cli/progress.h"
#include "cli/run_climb.h"

namespace climb::cli {

SweepSummary run_sweep(const std::vector<RunSpec>& all, int jobs, ResultsFolder& results, std::atomic<bool>& stop,
                       const std::function<void(const RunRecord&)>& on_record) {
    SweepSummary sum;
    sum.total = static_cast<int>(all.size());
    std::vector<const RunSpec*> todo;
    for (const RunSpec& r : all) {
        if (results.done().count(r.run_id)) ++sum.skipped;
        else todo.push_back(&r);
    }
    const int n = static_cast<int>(todo.size());
    jobs = std::max(1, std::min(jobs, std::max(1, n)));

    std::mutex mu;
    std::condition_variable ready;
    std::vector<std::optional<RunRecord>> slots(n);
    int next = 0;       // the next run a worker takes (under mu)
    int started = 0;    // runs taken
    int running = jobs;  // workers still going
    auto worker = [&] {
        for (;;) {
            int i;
            {
                std::lock_guard<std::mutex> lock(mu);
                if (next >= n || stop.load()) break;
                i = next++;
                ++started;
            }
            RunRecord rec = run_climb(*todo[i]);
            std::lock_guard<std::mutex> lock(mu);
            slots[i] = std::move(rec);
            ready.notify_all();
        }
        std::lock_guard<std::mutex> lock(mu);
        --running;
        ready.notify_all();
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);

    // The main thread writes, in list order. Runs are taken in order, so when the
    // workers stop early the runs taken form a prefix and every one of them is written.
    Progress progress(n, jobs);
    std::exception_ptr write_error;
    for (int i = 0; i < n; ++i) {
        std::optional<RunRecord> rec;
        {
            std::unique_lock<std::mutex> lock(mu);
            ready.wait(lock, [&] { return slots[i].has_value() || (running == 0 && i >= started); });
            if (!slots[i]) break;  // never started: interrupted
            rec = std::move(slots[i]);
            slots[i].reset();
        }
        if (!write_error) {
            try {
                results.write(*rec);
            } catch (...) {
                write_error = std::current_exception();  // stop taking runs; rethrown below
                stop.store(true);
            }
        }
        if (write_error) continue;
        ++sum.finished;
        if (rec->status == "climbed") ++sum.climbed;
        if (rec->status == "error") ++sum.errors;
        progress.finished(*rec, sum.climbed, sum.errors);
        if (on_record) on_record(*rec);
    }
    for (std::thread& t : threads) t.join();
    progress.done();
    if (write_error) std::rethrow_exception(write_error);
    sum.interrupted = sum.finished + sum.skipped < sum.total;
    return sum;
}

}  // namespace climb::cli
