#include "cli/sweep_runner.h"

#include <condition_variable>
#include <mutex>
#include <optional>

#include "cli/progress.h"
#include "cli/run_climb.h"
#include "common/thread_pool.h"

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

    // The workers take runs in list order and stop taking them once `stop` is raised
    // (Ctrl-C, or a write error below): the runs taken are a prefix of the list.
    std::mutex mu;
    std::condition_variable ready;
    std::vector<std::optional<RunRecord>> slots(n);
    std::vector<char> dropped(n, 0);  // never started: interrupted
    // The planner's verdict once per wall and robot, shared by the workers.
    PlanCache plans;
    climb::common::ThreadPool pool(jobs, [&] { return !stop.load(); });
    for (int i = 0; i < n; ++i)
        pool.submit(
            [&, i] {
                RunRecord rec = run_climb(*todo[i], &plans);
                std::lock_guard<std::mutex> lock(mu);
                slots[i] = std::move(rec);
                ready.notify_all();
            },
            [&, i] {
                std::lock_guard<std::mutex> lock(mu);
                dropped[i] = 1;
                ready.notify_all();
            });

    // The main thread writes, in list order; when the workers stop early, every run
    // they took is written.
    Progress progress(n, jobs);
    std::exception_ptr write_error;
    for (int i = 0; i < n; ++i) {
        std::optional<RunRecord> rec;
        {
            std::unique_lock<std::mutex> lock(mu);
            ready.wait(lock, [&] { return slots[i].has_value() || dropped[i]; });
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
    pool.wait();
    progress.done();
    if (write_error) std::rethrow_exception(write_error);
    sum.interrupted = sum.finished + sum.skipped < sum.total;
    return sum;
}

}  // namespace climb::cli
