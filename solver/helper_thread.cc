// One helper thread and its queue; a task is claimed once, by the helper or by its owner.
#include <manipopt/solver/helper_thread.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include <unistd.h>

namespace manipopt {

struct HelperTask::State {
  std::function<void()> work;
  std::atomic<bool> claimed{false};
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::exception_ptr error;

  // Runs the work unless someone has claimed it first; true if it ran here.
  bool RunIfUnclaimed() {
    if (claimed.exchange(true)) return false;
    std::exception_ptr thrown;
    try {
      work();
    } catch (...) {
      thrown = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    error = thrown;
    done = true;
    finished.notify_all();
    return true;
  }
};

namespace {

class Helper {
 public:
  Helper() : pid_(getpid()) {
    std::thread([this] { Loop(); }).detach();
  }

  pid_t pid() const { return pid_; }

  void Post(std::shared_ptr<HelperTask::State> task) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(std::move(task));
      pending_.store(true, std::memory_order_release);
    }
    wake_.notify_one();
  }

 private:
  void Loop() {
    for (;;) {
      std::shared_ptr<HelperTask::State> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        if (queue_.empty()) {
          // After work, stay awake a while, as OpenMP's threads do: the next task of a plan (the
          // report's share after the initial samples) comes within milliseconds, and waking a
          // sleeping thread costs about what starting one does.
          lock.unlock();
          const auto until = std::chrono::steady_clock::now() + kStayAwake;
          while (!pending_.load(std::memory_order_acquire) &&
                 std::chrono::steady_clock::now() < until) {
            std::this_thread::yield();
          }
          lock.lock();
        }
        wake_.wait(lock, [this] { return !queue_.empty(); });
        task = std::move(queue_.front());
        queue_.pop_front();
        pending_.store(!queue_.empty(), std::memory_order_release);
      }
      task->RunIfUnclaimed();
    }
  }

  static constexpr std::chrono::milliseconds kStayAwake{5};

  const pid_t pid_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<HelperTask::State>> queue_;
  std::atomic<bool> pending_{false};  ///< queue_ is not empty (read without the lock)
};

// The process's helper, made on first use and never destroyed (its thread is detached, so that
// exit never waits for it). A forked child, which the parent's thread did not follow into, gets
// a helper of its own.
Helper& TheHelper() {
  static std::mutex mutex;
  static Helper* helper = nullptr;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!helper || helper->pid() != getpid()) helper = new Helper;
  return *helper;
}

}  // namespace

HelperTask::HelperTask(std::function<void()> work) : state_(std::make_shared<State>()) {
  state_->work = std::move(work);
  TheHelper().Post(state_);
}

HelperTask::~HelperTask() {
  try {
    Wait();
  } catch (...) {
  }
}

void HelperTask::Wait() {
  if (!state_->RunIfUnclaimed()) {
    std::unique_lock<std::mutex> lock(state_->mutex);
    state_->finished.wait(lock, [this] { return state_->done; });
  }
  if (state_->error) {
    const std::exception_ptr error = state_->error;
    state_->error = nullptr;  // rethrown once
    std::rethrow_exception(error);
  }
}

}  // namespace manipopt
