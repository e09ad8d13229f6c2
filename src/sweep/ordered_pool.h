// Items computed on N worker threads, handed back in item order: the heart of a sweep's
// byte-identical output for any --jobs. Workers take item numbers from one atomic counter and
// leave each item's text in a slot of a bounded window (at most `window` items ahead of the
// oldest one not yet handed back, so memory stays bounded however slow one item is); the calling
// thread collects the slots in order and hands each run of consecutive finished items to `emit`.
// The only lock is taken once per item, never inside an item's computation.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "sweep/sweep_plan.h"

namespace ascent::sweep {

struct PoolOutcome {
  std::uint64_t emitted = 0;  // items handed to `emit`, all of them unless stopped
  bool stopped = false;       // `should_stop` said so before every item was done
};

struct PoolCallbacks {
  // Appends item `item`'s text to `text` (empty on entry) on worker thread `worker` (0..jobs-1).
  // May throw CaseAbandoned once `stop` is set: the item is then dropped.
  std::function<void(unsigned worker, std::uint64_t item, std::string& text)> compute;
  // On the calling thread: the texts of the next consecutive items, concatenated; `done` counts
  // the items emitted so far, these included.
  std::function<void(std::string_view texts, std::uint64_t done)> emit;
  // On the calling thread, after each batch and at least every 100 ms while waiting. Once true,
  // no item starts, `stop` is set for the running ones, and the items that finished in order are
  // emitted before run_in_order returns.
  std::function<bool()> should_stop;
};

// Runs `items` on `jobs` threads (at least 1). Worker threads start with SIGINT and SIGTERM
// blocked, so a signal handler runs on the calling thread, which polls should_stop. An exception
// other than CaseAbandoned from `compute` stops the pool and is rethrown here.
PoolOutcome run_in_order(CaseRange items, unsigned jobs, std::atomic<bool>& stop, const PoolCallbacks& callbacks);

}  // namespace ascent::sweep
