#include "sweep/ordered_pool.h"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "sweep/case_runner.h"

namespace ascent::sweep {
namespace {

struct Slot {
  std::string text;
  bool ready = false;
};

// Spawns threads with the interrupt signals blocked, restoring the caller's mask afterwards.
class SignalsBlocked {
 public:
  SignalsBlocked() {
    sigset_t blocked;
    sigemptyset(&blocked);
    sigaddset(&blocked, SIGINT);
    sigaddset(&blocked, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &blocked, &previous_);
  }
  ~SignalsBlocked() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalsBlocked(const SignalsBlocked&) = delete;
  SignalsBlocked& operator=(const SignalsBlocked&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace

PoolOutcome run_in_order(CaseRange items, unsigned jobs, std::atomic<bool>& stop, const PoolCallbacks& callbacks) {
  PoolOutcome outcome;
  if (items.size() == 0) return outcome;
  jobs = static_cast<unsigned>(std::clamp<std::uint64_t>(items.size(), 1, std::max(1u, jobs)));
  // Enough slots that no worker waits while another finishes a slow item, few enough to stay small.
  const std::uint64_t window = 64 * static_cast<std::uint64_t>(jobs);
  std::vector<Slot> slots(window);

  std::mutex mutex;
  std::condition_variable item_done;     // the calling thread waits on it
  std::condition_variable window_moved;  // workers wait on it
  std::uint64_t cursor = items.first;    // the next item to hand back (guarded by mutex)
  std::exception_ptr error;
  std::atomic<std::uint64_t> next_item{items.first};
  std::atomic<std::uint64_t> waited_for{items.first};  // = cursor, readable without the lock

  auto work = [&](unsigned worker) {
    std::string text;
    for (;;) {
      const std::uint64_t item = next_item.fetch_add(1);
      if (item > items.last) return;
      {
        std::unique_lock<std::mutex> lock(mutex);
        window_moved.wait(lock, [&] { return stop.load() || item < cursor + window; });
      }
      if (stop.load()) return;
      text.clear();
      try {
        callbacks.compute(worker, item, text);
      } catch (const CaseAbandoned&) {
        return;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop.store(true);
        item_done.notify_one();
        window_moved.notify_all();
        return;
      }
      {
        const std::lock_guard<std::mutex> lock(mutex);
        Slot& slot = slots[item % window];
        slot.text.swap(text);
        slot.ready = true;
      }
      // Only the item the calling thread waits for wakes it; the items after it are collected
      // with it. That is one wake-up per run of consecutive rows, not one per row.
      if (item == waited_for.load(std::memory_order_relaxed)) item_done.notify_one();
    }
  };

  std::vector<std::thread> workers;
  // Stops and joins the workers however this function is left: a thread that cannot be started
  // or an exception from the caller's callbacks must not destroy joinable threads
  // (std::terminate). Joining twice is harmless: joined threads are no longer joinable.
  auto stop_and_join = [&] {
    {
      // Under the lock, so a worker between its window test and its wait cannot miss it.
      const std::lock_guard<std::mutex> lock(mutex);
      stop.store(true);  // finished or stopping: no worker starts another item
    }
    window_moved.notify_all();
    for (std::thread& worker : workers) {
      if (worker.joinable()) worker.join();
    }
  };
  struct JoinOnExit {
    decltype(stop_and_join)& join;
    ~JoinOnExit() { join(); }
  } join_on_exit{stop_and_join};
  {
    const SignalsBlocked blocked;
    for (unsigned w = 0; w < jobs; ++w) workers.emplace_back(work, w);
  }

  // Takes every consecutive finished item from the cursor on, in order.
  std::string batch;
  auto collect = [&](std::unique_lock<std::mutex>&) {
    std::uint64_t taken = 0;
    while (cursor <= items.last && slots[cursor % window].ready) {
      Slot& slot = slots[cursor % window];
      batch += slot.text;
      slot.ready = false;
      ++cursor;
      ++taken;
    }
    waited_for.store(cursor, std::memory_order_relaxed);
    return taken;
  };
  auto hand_back = [&] {
    if (batch.empty()) return;
    outcome.emitted = cursor - items.first;
    callbacks.emit(batch, outcome.emitted);
    batch.clear();
  };

  for (;;) {
    std::uint64_t taken = 0;
    bool finished = false;
    {
      std::unique_lock<std::mutex> lock(mutex);
      item_done.wait_for(lock, std::chrono::milliseconds(100),
                         [&] { return slots[cursor % window].ready || stop.load(); });
      taken = collect(lock);
      finished = cursor > items.last;
    }
    if (taken > 0) {
      window_moved.notify_all();
      hand_back();
    }
    if (finished) break;
    if (stop.load() || callbacks.should_stop()) {
      outcome.stopped = true;
      break;
    }
  }

  stop_and_join();
  if (error) std::rethrow_exception(error);
  if (outcome.stopped) {
    // The items that finished while the running ones were stopped, as far as they run in order.
    std::unique_lock<std::mutex> lock(mutex);
    collect(lock);
    lock.unlock();
    hand_back();
  }
  return outcome;
}

}  // namespace ascent::sweep
