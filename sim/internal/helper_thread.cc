#include "riskplan/sim/internal/helper_thread.h"

#include <utility>

#include "riskplan/core/cpu_clock.h"

namespace riskplan::sim::internal {

HelperThread::HelperThread() : thread_([this] { Loop(); }) {}

HelperThread::~HelperThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void HelperThread::Start(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = std::move(task);
    has_task_ = true;
  }
  wake_.notify_one();
}

void HelperThread::Wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return !has_task_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void HelperThread::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return has_task_ || stop_; });
    if (stop_) return;
    std::function<void()> task = std::move(task_);
    lock.unlock();
    const double start = ThreadCpuSeconds();
    std::exception_ptr error;
    try {
      task();
    } catch (...) {
      error = std::current_exception();  // thrown on the owner's thread by Wait()
    }
    const double spent = ThreadCpuSeconds() - start;
    lock.lock();
    cpu_seconds_ += spent;
    error_ = error;
    has_task_ = false;
    done_.notify_one();
  }
}

}  // namespace riskplan::sim::internal
