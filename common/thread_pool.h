// Worker threads that run tasks in the order they are submitted: the sweep's runs,
// the renders of `climb render` and of `--images`.
//
// Tasks are taken one at a time under the pool's lock. If `keep_going` is given, it
// is asked (under that lock) before each task is taken; from its first "no" on, every
// task left, and every one submitted later, is dropped instead: its `dropped` function
// (if any) is called in its place. So when a pool stops early, the tasks that ran are
// the first ones submitted. A task must not throw (as with std::thread,
// an exception that leaves one ends the program).
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace climb::common {

class ThreadPool {
public:
    // At least one thread.
    explicit ThreadPool(int threads, std::function<bool()> keep_going = {});
    ~ThreadPool();  // wait()
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    // From any thread, until wait() is called.
    void submit(std::function<void()> task, std::function<void()> dropped = {});
    // Runs (or drops) every task submitted, then joins the threads. Idempotent.
    void wait();

private:
    void work();
    std::function<bool()> keep_going_;
    std::mutex mu_;
    std::condition_variable cv_;
    std::deque<std::pair<std::function<void()>, std::function<void()>>> todo_;
    bool closing_ = false, stopped_ = false;
    std::vector<std::thread> threads_;
};

}  // namespace climb::common
