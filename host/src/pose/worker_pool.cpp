#include "worker_pool.h"

#include <algorithm>

namespace quintess::pose {

WorkerPool::WorkerPool(unsigned threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    workers_.reserve(threads - 1);
    for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void WorkerPool::drain(Kernel kernel, void* context, uint32_t count, uint32_t chunk) {
    for (;;) {
        const uint32_t begin = next_.fetch_add(chunk, std::memory_order_relaxed);
        if (begin >= count) return;
        kernel(context, begin, std::min(count, begin + chunk));
    }
}

void WorkerPool::work() {
    uint64_t seen = 0;
    for (;;) {
        Kernel kernel;
        void* context;
        uint32_t count, chunk;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            // the newest loop (one this worker slept through is finished: it finds no chunks)
            seen = generation_;
            kernel = kernel_, context = context_, count = count_, chunk = chunk_;
            ++active_;
        }
        drain(kernel, context, count, chunk);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (--active_ == 0) done_.notify_one();
        }
    }
}

void WorkerPool::run(uint32_t count, uint32_t grain, Kernel kernel, void* context) {
    if (count == 0) return;
    const uint32_t threads = uint32_t(workers_.size()) + 1;
    if (workers_.empty() || count <= grain) {
        kernel(context, 0, count);
        return;
    }
    // a few chunks per thread, so that uneven chunks balance
    const uint32_t chunk = std::max(grain, (count + 4 * threads - 1) / (4 * threads));
    {
        std::unique_lock<std::mutex> lock(mutex_);
        // a worker that joined the previous loop late may still be looking at its counter
        done_.wait(lock, [&] { return active_ == 0; });
        kernel_ = kernel, context_ = context, count_ = count, chunk_ = chunk;
        next_.store(0, std::memory_order_relaxed);
        ++generation_;
    }
    wake_.notify_all();
    drain(kernel, context, count, chunk);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return active_ == 0; });
}

} // namespace quintess::pose
