// The helper thread: work handed to it is done once, by it or by the thread that waits for it,
// its errors reach the waiter, and a forked child still gets its work done.
#include <manipopt/solver/helper_thread.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <unistd.h>
#include <sys/wait.h>

#include <gtest/gtest.h>

namespace manipopt {
namespace {

TEST(HelperThreadTest, WorkIsDoneOnceAndItsValueTaken) {
  std::atomic<int> runs{0};
  Beside<std::vector<int>> squares([&] {
    ++runs;
    std::vector<int> out;
    for (int i = 0; i < 100; ++i) out.push_back(i * i);
    return out;
  });
  const std::vector<int> got = squares.Get();
  ASSERT_EQ(got.size(), 100u);
  EXPECT_EQ(got[99], 99 * 99);
  EXPECT_EQ(runs.load(), 1);
}

TEST(HelperThreadTest, WhatTheWorkThrowsReachesTheWaiter) {
  HelperTask task([] { throw std::runtime_error("broken"); });
  EXPECT_THROW(task.Wait(), std::runtime_error);
  EXPECT_NO_THROW(task.Wait());  // rethrown once
}

TEST(HelperThreadTest, WorkTheBusyHelperHasNotBegunIsDoneByItsWaiter) {
  // The helper is held on a first task until the second has been waited for: the waiter must
  // do the second itself rather than wait behind the first.
  std::mutex mutex;
  std::condition_variable released;
  bool release = false;
  std::atomic<bool> holding{false};
  HelperTask blocker([&] {
    holding = true;
    std::unique_lock<std::mutex> lock(mutex);
    released.wait(lock, [&] { return release; });
  });
  while (!holding) std::this_thread::yield();
  const std::thread::id waiter = std::this_thread::get_id();
  std::thread::id ran_on;
  HelperTask second([&] { ran_on = std::this_thread::get_id(); });
  second.Wait();
  EXPECT_EQ(ran_on, waiter);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    release = true;
  }
  released.notify_all();
  blocker.Wait();
}

TEST(HelperThreadTest, ManyCallersAtOnceAllGetTheirWork) {
  std::atomic<int> done{0};
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&] {
      for (int k = 0; k < 200; ++k) {
        HelperTask task([&] { ++done; });
        task.Wait();
      }
    });
  }
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(done.load(), 800);
}

TEST(HelperThreadTest, AForkedChildGetsItsWorkDone) {
  HelperTask warm([] {});  // the parent's helper exists before the fork
  warm.Wait();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int value = 0;
    HelperTask task([&] { value = 42; });
    task.Wait();
    _exit(value == 42 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace manipopt
