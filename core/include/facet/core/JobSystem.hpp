#pragma once
// JobSystem: a fixed pool of worker threads fed from one shared queue. run() submits a batch and waits for it,
// with the calling thread working on the batch too, so a pool of N threads uses N-1 workers plus the caller.
// A simple queue rather than work stealing: Facet's batches are a handful of coarse system tasks per stage, where
// one queue's contention is negligible (documented in docs/ecs.md; revisit for fine-grained jobs on 16+ cores).
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

namespace facet::core {

class JobSystem {
public:
    // threads = 0 picks std::thread::hardware_concurrency() (at least 1).
    explicit JobSystem(unsigned threads = 0);
    ~JobSystem();
    JobSystem(const JobSystem&) = delete;
    JobSystem& operator=(const JobSystem&) = delete;

    unsigned threadCount() const { return unsigned(workers_.size()) + 1; }
    // Runs every task (in any order, concurrently) and returns when all have finished.
    void run(std::span<const std::function<void()>> tasks);
    // Calls f(begin, end) over [0, n) in chunks of at most `grain`.
    void parallelFor(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& f);

private:
    struct Batch {
        std::size_t remaining = 0;
    };
    struct Task {
        const std::function<void()>* fn;
        Batch* batch;
    };
    bool runOne(std::unique_lock<std::mutex>& lock);
    void workerLoop();

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::deque<Task> queue_;
    bool stopping_ = false;
};

}  // namespace facet::core
