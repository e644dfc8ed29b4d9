#include "cli/sweep_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>

#include "cli/parameters.h"
#include "cli/progress.h"
#include "cli/sweep_worker.h"
#include "cli/wall_file.h"
#include "climbmpc/model.h"

extern char** environ;

namespace climb::cli {

namespace {

using Clock = std::chrono::steady_clock;

// fd moved to a number above 4 (the worker's 3 and 4 are its pipes), close-on-exec.
int high_fd(int fd) {
    if (fd > 4) return fd;
    const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, 5);
    ::close(fd);
    return moved;
}

std::string signal_text(int sig) {
    const char* abbrev = ::sigabbrev_np(sig);
    const char* what = ::sigdescr_np(sig);
    return fmt::format("signal {}{}{}", abbrev ? "SIG" : "", abbrev ? abbrev : std::to_string(sig),
                       what ? fmt::format(" ({})", what) : std::string());
}

struct Worker {
    pid_t pid = -1;
    int to = -1, from = -1, err = -1;  // its stdin-like pipe, its replies, its stderr
    std::string from_buf, err_buf;
    int task = -1;                     // index into todo, -1: idle
    Clock::time_point started, deadline;
    std::string last_words;            // its last line on stderr during this task
    bool dead = false;
};

class Workers {
public:
    Workers(std::string binary, std::string dir) : binary_(std::move(binary)), dir_(std::move(dir)) {}
    ~Workers() {
        for (Worker& w : pool_) kill_and_reap(w);
    }

    Worker& spawn() {
        int to[2], from[2], err[2];
        if (::pipe2(to, O_CLOEXEC) != 0 || ::pipe2(from, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0)
            throw std::runtime_error(std::string("cannot make a worker's pipes: ") + std::strerror(errno));
        for (int* p : {to, from, err}) p[0] = high_fd(p[0]), p[1] = high_fd(p[1]);
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_adddup2(&fa, to[0], 3);
        posix_spawn_file_actions_adddup2(&fa, from[1], 4);
        posix_spawn_file_actions_adddup2(&fa, err[1], 2);
        std::vector<std::string> args = {binary_, "sweep-worker", "--out", dir_, "--parent", std::to_string(::getpid())};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        pid_t pid = -1;
        const int rc = ::posix_spawn(&pid, binary_.c_str(), &fa, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&fa);
        ::close(to[0]);
        ::close(from[1]);
        ::close(err[1]);
        if (rc != 0) {
            ::close(to[1]), ::close(from[0]), ::close(err[0]);
            throw std::runtime_error(binary_ + ": cannot start a worker process: " + std::strerror(rc));
        }
        Worker w;
        w.pid = pid, w.to = to[1], w.from = from[0], w.err = err[0];
        for (Worker& slot : pool_)
            if (slot.dead) return slot = std::move(w);
        pool_.push_back(std::move(w));
        return pool_.back();
    }

    std::vector<Worker>& all() { return pool_; }

    // Its exit status, after closing its pipes (a worker killed first if still running).
    static int kill_and_reap(Worker& w, bool kill = true) {
        int status = 0;
        if (w.pid > 0) {
            if (kill) ::kill(w.pid, SIGKILL);
            while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
            }
        }
        for (int* fd : {&w.to, &w.from, &w.err})
            if (*fd >= 0) ::close(*fd), *fd = -1;
        w.pid = -1;
        w.dead = true;
        w.task = -1;
        return status;
    }

private:
    std::string binary_, dir_;
    std::vector<Worker> pool_;
};

// Reads what is there; false at the end of the pipe.
bool read_some(int fd, std::string& buf) {
    char chunk[65536];
    for (;;) {
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        buf.append(chunk, static_cast<std::size_t>(n));
        return true;
    }
}

double time_limit_of(const RunSpec& spec) {
    try {
        const climb::walls::Wall& w = *spec.wall;
        return make_run_options(spec.solver, w.goal_height, w.sigma ? &*w.sigma : nullptr, spec.parameters).climb.time_limit;
    } catch (const std::exception&) {
        return climb::solver::ClimbOptions{}.time_limit;
    }
}

}  // namespace

SweepSummary run_sweep(const std::vector<RunSpec>& all, const SweepOptions& options, ResultsFolder& results,
                       std::atomic<bool>& stop, const std::function<void(const RunRows&)>& on_record) {
    SweepSummary sum;
    sum.total = static_cast<int>(all.size());
    std::vector<const RunSpec*> todo;
    for (const RunSpec& r : all) {
        if (results.done().count(r.run_id)) ++sum.skipped;
        else todo.push_back(&r);
    }
    const int n = static_cast<int>(todo.size());
    const int jobs = std::max(1, std::min(options.jobs, std::max(1, n)));
    std::string binary = options.worker_binary;
    if (binary.empty()) {
        std::error_code ec;
        binary = std::filesystem::read_symlink("/proc/self/exe", ec).string();
        if (ec) throw std::runtime_error("cannot find this program (/proc/self/exe) to start workers: " + ec.message());
    }
    // A worker that is gone must be an error row, not the end of the sweep.
    std::signal(SIGPIPE, SIG_IGN);

    Workers workers(binary, results.dir());
    std::vector<std::optional<RunRows>> slots(n);
    std::vector<std::string> progress_texts(n);
    std::vector<std::optional<std::string>> slot_write_errors(n);  // the run's files could not be written
    // The planner's verdict per run: sent with it, or handed back by its worker, or
    // (plan_later) another run's, filled into its row when it comes.
    std::vector<std::optional<PlanCell>> task_plans(n);
    std::vector<char> plan_later(n, 0);
    std::vector<PlanKey> keys(n);  // wall hash, robot, rules
    for (int i = 0; i < n; ++i) keys[i] = plan_key(*todo[i]);
    const auto key_of = [&](int i) { return keys[i]; };
    std::map<PlanKey, PlanCell> plans;   // known
    std::map<PlanKey, int> planning;     // being planned by that run's worker
    std::map<const climb::walls::Wall*, std::string> wall_yaml;
    int next = 0, committed = 0, busy = 0;
    std::optional<ResultsWriteError> write_error;
    Progress progress(n, jobs);

    // Ends task w.task as an error row (the worker is gone).
    auto fail_task = [&](Worker& w, const std::string& message) {
        const int i = w.task;
        const double seconds = std::chrono::duration<double>(Clock::now() - w.started).count();
        RunRecord rec = error_record(*todo[i], message, seconds);
        if (task_plans[i]) rec.plan = *task_plans[i];
        slots[i] = run_rows(rec);
        try {  // its solve_times (none) and wall copy, as for any errored run
            write_run_files(results.dir(), rec);
        } catch (const ResultsWriteError& e) {
            slot_write_errors[i] = e.what();
            stop.store(true);
        }
        progress_texts[i] = "error: " + message;
        --busy;
        // It was planning its wall: the runs waiting for that plan get none, the next run plans again.
        const auto p = planning.find(key_of(i));
        if (p != planning.end() && p->second == i) {
            planning.erase(p);
            for (int j = 0; j < n; ++j)
                if (plan_later[j] && !task_plans[j] && key_of(j) == key_of(i)) task_plans[j] = PlanCell{};
        }
    };

    auto dispatch = [&](Worker& w) {
        const RunSpec& spec = *todo[next];
        auto it = wall_yaml.find(spec.wall.get());
        if (it == wall_yaml.end()) it = wall_yaml.emplace(spec.wall.get(), climb::walls::write_wall(*spec.wall)).first;
        nlohmann::json msg = {{"spec", spec_to_json(spec, it->second)}};
        const PlanKey key = key_of(next);
        const auto known = plans.find(key);
        if (known != plans.end()) {
            msg["plan"] = plan_to_json(known->second);
            task_plans[next] = known->second;
        } else if (planning.count(key)) {
            msg["plan_later"] = true;
            plan_later[next] = 1;
        } else {
            planning[key] = next;
        }
        w.task = next++;
        ++busy;
        w.started = Clock::now();
        const double limit = options.run_timeout > 0 ? options.run_timeout : kDefaultTimeoutPerSimSecond * time_limit_of(spec);
        w.deadline = w.started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
        w.last_words.clear();
        const std::string line = json_line(msg);
        std::size_t done = 0;
        while (done < line.size()) {
            const ssize_t k = ::write(w.to, line.data() + done, line.size() - done);
            if (k < 0 && errno == EINTR) continue;
            if (k <= 0) break;  // the worker is gone: its pipe's end says so below
            done += static_cast<std::size_t>(k);
        }
    };

    // Its stderr: passed on line by line; the last line kept for a crash's message.
    auto forward_stderr = [&](Worker& w, bool final) {
        std::size_t pos;
        while ((pos = w.err_buf.find('\n')) != std::string::npos || (final && !w.err_buf.empty())) {
            const std::string line = pos == std::string::npos ? w.err_buf : w.err_buf.substr(0, pos);
            w.err_buf.erase(0, pos == std::string::npos ? w.err_buf.size() : pos + 1);
            std::fprintf(stderr, "%s\n", line.c_str());
            if (!line.empty() && w.task >= 0) w.last_words = line;
        }
        std::fflush(stderr);
    };

    // The worker's replies: its plan, then its rows (or why there are none).
    auto take_replies = [&](Worker& w) {
        std::size_t pos;
        while ((pos = w.from_buf.find('\n')) != std::string::npos) {
            const std::string line = w.from_buf.substr(0, pos);
            w.from_buf.erase(0, pos + 1);
            if (w.task < 0) continue;
            const int i = w.task;
            nlohmann::json j;
            try {
                j = nlohmann::json::parse(line);
            } catch (const std::exception& e) {
                j = {{"protocol_error", std::string("a reply that is not JSON: ") + e.what()}};
            }
            if (j.contains("plan")) {
                const PlanCell cell = plan_from_json(j.at("plan"));
                task_plans[i] = cell;
                plans.emplace(key_of(i), cell);
                planning.erase(key_of(i));
                for (int k = 0; k < n; ++k)
                    if (plan_later[k] && !task_plans[k] && key_of(k) == key_of(i)) task_plans[k] = cell;
                // The wall-clock limit is the climb's: it starts again once the plan is made.
                const auto limit = w.deadline - w.started;
                w.started = Clock::now();
                w.deadline = w.started + limit;
            } else if (j.contains("rows")) {
                slots[i] = rows_from_json(j.at("rows"));
                progress_texts[i] = j.value("progress", "");
                w.task = -1;
                --busy;
            } else if (j.contains("write_error")) {
                // Its files could not be written: the runs before it are still committed,
                // then the sweep stops there.
                slot_write_errors[i] = j.at("write_error").get<std::string>();
                slots[i] = RunRows{};
                task_plans[i] = PlanCell{};
                stop.store(true);
                w.task = -1;
                --busy;
            } else {
                fail_task(w, "the worker process failed: " + j.value("protocol_error", std::string("an unknown reply")));
                w.task = -1;
                Workers::kill_and_reap(w);
            }
        }
    };


    while (committed < n) {
        // Start runs on free workers, in list order (so the runs started are a prefix).
        while (!stop.load() && !write_error && next < n) {
            Worker* free = nullptr;
            for (Worker& w : workers.all())
                if (!w.dead && w.task < 0) free = &w;
            int alive = 0;
            for (Worker& w : workers.all()) alive += !w.dead;
            if (!free && alive < jobs) free = &workers.spawn();
            if (!free) break;
            dispatch(*free);
        }
        // Commit what is ready, in order (a plan_later run once its wall's plan is in).
        while (committed < n && slots[committed] && (!plan_later[committed] || task_plans[committed])) {
            RunRows rows = std::move(*slots[committed]);
            slots[committed].reset();
            if (slot_write_errors[committed] && !write_error) write_error.emplace(*slot_write_errors[committed]);
            if (write_error) break;
            if (plan_later[committed]) set_plan_columns(rows, *task_plans[committed]);
            if (!write_error) {
                try {
                    results.commit(rows);
                } catch (const ResultsWriteError& e) {
                    write_error.emplace(e);
                    stop.store(true);
                }
            }
            if (!write_error) {
                ++sum.finished;
                if (rows.status == "climbed") ++sum.climbed;
                if (rows.status == "error") ++sum.errors;
                progress.finished(rows.run_id, progress_texts[committed], sum.climbed, sum.errors);
                if (on_record) on_record(rows);
            }
            ++committed;
        }
        if (write_error) break;                                    // the runs under way are killed below
        if (busy == 0 && (stop.load() || next == n)) {             // nothing under way, nothing to start
            // Done runs still waiting for a plan that no run under way will make: none.
            bool waiting = false;
            for (int i = committed; i < next; ++i)
                if (slots[i] && plan_later[i] && !task_plans[i]) task_plans[i] = PlanCell{}, waiting = true;
            if (waiting) continue;
            break;
        }
        // Wait for a reply, a worker's end or the first deadline.
        std::vector<pollfd> fds;
        std::vector<std::pair<Worker*, bool>> who;  // the worker, and whether it is its stderr
        Clock::time_point first_deadline = Clock::time_point::max();
        for (Worker& w : workers.all()) {
            if (w.dead) continue;
            fds.push_back({w.from, POLLIN, 0});
            who.push_back({&w, false});
            if (w.err >= 0) {
                fds.push_back({w.err, POLLIN, 0});
                who.push_back({&w, true});
            }
            if (w.task >= 0) first_deadline = std::min(first_deadline, w.deadline);
        }
        int wait_ms = 1000;  // at least once a second: Ctrl-C
        if (first_deadline != Clock::time_point::max()) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(first_deadline - Clock::now()).count();
            wait_ms = static_cast<int>(std::clamp<long long>(left + 1, 0, wait_ms));
        }
        const int ready = ::poll(fds.data(), fds.size(), wait_ms);
        if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
        for (std::size_t k = 0; ready > 0 && k < fds.size(); ++k) {
            Worker& w = *who[k].first;
            if (w.dead || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            if (who[k].second) {
                if (read_some(w.err, w.err_buf)) {
                    forward_stderr(w, false);
                } else {  // it closed its stderr: its replies' end tells the rest
                    forward_stderr(w, true);
                    ::close(w.err);
                    w.err = -1;
                }
                continue;
            }
            if (read_some(w.from, w.from_buf)) {
                take_replies(w);
                continue;
            }
            // Its replies ended: the worker is gone. Its stderr first (its last words).
            while (w.err >= 0 && read_some(w.err, w.err_buf)) {
            }
            forward_stderr(w, true);
            const int task = w.task;
            const int status = Workers::kill_and_reap(w, false);
            if (task >= 0) {
                w.task = task;
                std::string message = WIFSIGNALED(status)
                                          ? "the run's process was killed by " + signal_text(WTERMSIG(status))
                                          : fmt::format("the run's process exited with status {} before the run ended",
                                                        WIFEXITED(status) ? WEXITSTATUS(status) : -1);
                if (!w.last_words.empty()) message += "; its last words on stderr: " + w.last_words;
                fail_task(w, message);
                w.task = -1;
            }
        }
        // Runs past their wall-clock limit.
        const auto now = Clock::now();
        for (Worker& w : workers.all()) {
            if (w.dead || w.task < 0 || now < w.deadline) continue;
            const double limit = std::chrono::duration<double>(w.deadline - w.started).count();
            const int task = w.task;
            Workers::kill_and_reap(w);
            w.task = task;
            fail_task(w, fmt::format("the run took longer than its wall-clock limit of {} s (--run-timeout): killed",
                                     format_number(limit)));
            w.task = -1;
        }
    }
    // Stopped by a write error: the runs under way cannot be written; end them.
    for (Worker& w : workers.all())
        if (!w.dead && w.task >= 0) Workers::kill_and_reap(w);
    // The idle ones end when their input does.
    for (Worker& w : workers.all()) {
        if (w.dead) continue;
        ::close(w.to);
        w.to = -1;
        while (w.err >= 0 && read_some(w.err, w.err_buf)) {
        }
        forward_stderr(w, true);
        Workers::kill_and_reap(w, false);
    }
    progress.done();
    if (write_error) throw *write_error;
    sum.interrupted = sum.finished + sum.skipped < sum.total;
    return sum;
}

}  // namespace climb::cli
