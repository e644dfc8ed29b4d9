#include "common/thread_pool.h"

#include <algorithm>

namespace climb::common {

ThreadPool::ThreadPool(int threads, std::function<bool()> keep_going) : keep_going_(std::move(keep_going)) {
    for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() { wait(); }

void ThreadPool::submit(std::function<void()> task, std::function<void()> dropped) {
    {
        std::lock_guard<std::mutex> lock(mu_);
        todo_.emplace_back(std::move(task), std::move(dropped));
    }
    cv_.notify_one();
}

void ThreadPool::work() {
    for (;;) {
        std::function<void()> run;
        {
            std::unique_lock<std::mutex> lock(mu_);
            cv_.wait(lock, [this] { return closing_ || !todo_.empty(); });
            if (todo_.empty()) return;
            if (!stopped_ && keep_going_ && !keep_going_()) stopped_ = true;
            run = stopped_ ? std::move(todo_.front().second) : std::move(todo_.front().first);
            todo_.pop_front();
        }
        if (run) run();
    }
}

void ThreadPool::wait() {
    {
        std::lock_guard<std::mutex> lock(mu_);
        closing_ = true;
    }
    cv_.notify_all();
    for (std::thread& t : threads_)
        if (t.joinable()) t.join();
    threads_.clear();
}

}  // namespace climb::common
