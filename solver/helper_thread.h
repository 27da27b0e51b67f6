// The helper thread: a second core for work beside the solve (the initial trajectory's dense
// samples) and for half of the report's, without starting a thread for each plan (about 45 µs,
// a tenth of Fig. 3's report). One helper serves the process. Work it has not begun when its
// result is wanted is done by the thread that wants it, so that no caller waits behind another
// caller's work, and a forked child (which has no helper) still gets its work done.
#pragma once

#include <functional>
#include <memory>
#include <utility>

namespace manipopt {

/// \brief Work handed to the helper thread.
class HelperTask {
 public:
  explicit HelperTask(std::function<void()> work);
  /// Waits without rethrowing: a task is never left running after its owner is gone.
  ~HelperTask();
  HelperTask(const HelperTask&) = delete;
  HelperTask& operator=(const HelperTask&) = delete;

  /// \brief Returns once the work is done: by the helper, or here if it had not begun. Rethrows
  /// what the work threw.
  void Wait();

  struct State;  ///< what the task and the helper share (helper_thread.cc)

 private:
  std::shared_ptr<State> state_;
};

/// \brief A value computed on the helper thread (HelperTask), taken once with Get().
template <typename T>
class Beside {
 public:
  explicit Beside(std::function<T()> work)
      : task_([this, work = std::move(work)] { value_ = work(); }) {}
  Beside(const Beside&) = delete;
  Beside& operator=(const Beside&) = delete;

  T Get() {
    task_.Wait();
    return std::move(value_);
  }

 private:
  T value_;  // before task_: constructed before the work may write it
  HelperTask task_;
};

}  // namespace manipopt
