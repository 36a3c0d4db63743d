#include <algorithm>

#include <facet/core/JobSystem.hpp>

namespace facet::core {

JobSystem::JobSystem(unsigned threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

JobSystem::~JobSystem() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
}

// Pops and runs one task with the lock released while it runs. Returns false when the queue is empty.
bool JobSystem::runOne(std::unique_lock<std::mutex>& lock) {
    if (queue_.empty()) return false;
    const Task task = queue_.front();
    queue_.pop_front();
    lock.unlock();
    (*task.fn)();
    lock.lock();
    if (--task.batch->remaining == 0) done_.notify_all();
    return true;
}

void JobSystem::workerLoop() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        if (stopping_ && queue_.empty()) return;
        runOne(lock);
    }
}

void JobSystem::run(std::span<const std::function<void()>> tasks) {
    if (tasks.empty()) return;
    Batch batch{tasks.size()};
    std::unique_lock lock(mutex_);
    for (const auto& t : tasks) queue_.push_back({&t, &batch});
    wake_.notify_all();
    while (batch.remaining > 0) {
        if (!runOne(lock)) done_.wait(lock, [&] { return batch.remaining == 0 || !queue_.empty(); });
    }
}

void JobSystem::parallelFor(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& f) {
    grain = std::max<std::size_t>(grain, 1);
    std::vector<std::function<void()>> tasks;
    for (std::size_t begin = 0; begin < n; begin += grain) {
        const std::size_t end = std::min(n, begin + grain);
        tasks.emplace_back([&f, begin, end] { f(begin, end); });
    }
    run(tasks);
}

}  // namespace facet::core
