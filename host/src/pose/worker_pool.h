// Internal: a fixed set of worker threads for the per-pose passes. Starting threads costs tens of
// microseconds and allocates, and a pose must do neither, so the threads are started once (with
// the plan) and park between parallel loops.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace quintess::pose {

class WorkerPool {
  public:
    /// A range kernel: processes [begin, end) of a loop; `context` is the caller's.
    using Kernel = void (*)(void* context, uint32_t begin, uint32_t end);

    /// `threads` in all, the calling thread included (0: one per hardware thread).
    explicit WorkerPool(unsigned threads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    unsigned threads() const { return unsigned(workers_.size()) + 1; }
    /// Runs kernel over [0, count) in chunks of at least `grain`, on every thread, and returns
    /// when all are done. Small loops run on the calling thread alone. Only the workers that
    /// joined the loop are waited for: on a loaded machine a worker that has not woken yet does
    /// not hold the loop up (the caller takes its chunks).
    void run(uint32_t count, uint32_t grain, Kernel kernel, void* context);

  private:
    void work();
    void drain(Kernel kernel, void* context, uint32_t count, uint32_t chunk);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    uint64_t generation_ = 0;
    unsigned active_ = 0;   ///< workers that joined the current loop and have not left it
    bool stop_ = false;
    Kernel kernel_ = nullptr;
    void* context_ = nullptr;
    uint32_t count_ = 0, chunk_ = 1;
    std::atomic<uint32_t> next_{0};
};

} // namespace quintess::pose
