// The ordered worker pool (sweep/ordered_pool.h): items come back in item order for any number of
// threads, however their computation times interleave; stopping keeps exactly the items finished
// in order; an exception from an item is rethrown. Reference: the contract's "byte-identical
// whatever --jobs is" and "the .partial file keeps exactly the rows completed in order". The
// expected text is built by hand (item numbers, one per line). No timing is asserted: the sleeps
// only shuffle the order in which items finish.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "sweep/case_runner.h"
#include "sweep/ordered_pool.h"

namespace {

using namespace ascent::sweep;

std::string numbers(std::uint64_t first, std::uint64_t last) {
  std::string out;
  for (std::uint64_t i = first; i <= last; ++i) out += std::to_string(i) + "\n";
  return out;
}

TEST(OrderedPool, HandsItemsBackInOrderForAnyNumberOfThreads) {
  for (unsigned jobs : {1u, 2u, 3u, 8u}) {
    std::atomic<bool> stop{false};
    std::string out;
    std::uint64_t last_done = 0;
    PoolCallbacks callbacks;
    callbacks.compute = [](unsigned, std::uint64_t item, std::string& text) {
      // Later items finish sooner, so a pool that emitted as items finish would scramble them.
      std::this_thread::sleep_for(std::chrono::microseconds(item % 7 == 0 ? 3000 : 10));
      text = std::to_string(item) + "\n";
    };
    callbacks.emit = [&](std::string_view texts, std::uint64_t done) {
      out += texts;
      EXPECT_GT(done, last_done);
      last_done = done;
    };
    callbacks.should_stop = [] { return false; };
    const PoolOutcome outcome = run_in_order({5, 400}, jobs, stop, callbacks);
    EXPECT_FALSE(outcome.stopped);
    EXPECT_EQ(outcome.emitted, 396u);
    EXPECT_EQ(out, numbers(5, 400)) << jobs << " jobs";
  }
}

TEST(OrderedPool, StoppingKeepsTheItemsFinishedInOrder) {
  std::atomic<bool> stop{false};
  std::string out;
  PoolCallbacks callbacks;
  // Item 20 never finishes by itself: it waits to be abandoned, as a long case would.
  callbacks.compute = [&](unsigned, std::uint64_t item, std::string& text) {
    while (item == 20) {
      if (stop.load()) throw CaseAbandoned();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    text = std::to_string(item) + "\n";
  };
  callbacks.emit = [&](std::string_view texts, std::uint64_t) { out += texts; };
  // Asked to stop once the items before 20 are out.
  callbacks.should_stop = [&] { return out == numbers(1, 19); };
  const PoolOutcome outcome = run_in_order({1, 100000}, 2, stop, callbacks);
  EXPECT_TRUE(outcome.stopped);
  EXPECT_EQ(outcome.emitted, 19u);
  EXPECT_EQ(out, numbers(1, 19));
}

TEST(OrderedPool, RethrowsAnItemsException) {
  std::atomic<bool> stop{false};
  PoolCallbacks callbacks;
  callbacks.compute = [](unsigned, std::uint64_t item, std::string& text) {
    if (item == 3) throw std::runtime_error("item 3 broke");
    text = "x";
  };
  callbacks.emit = [](std::string_view, std::uint64_t) {};
  callbacks.should_stop = [] { return false; };
  EXPECT_THROW(run_in_order({1, 50}, 2, stop, callbacks), std::runtime_error);
}

TEST(OrderedPool, AnEmptyRangeRunsNothing) {
  std::atomic<bool> stop{false};
  PoolCallbacks callbacks;
  callbacks.compute = [](unsigned, std::uint64_t, std::string&) { FAIL() << "no item to compute"; };
  callbacks.emit = [](std::string_view, std::uint64_t) { FAIL() << "nothing to emit"; };
  callbacks.should_stop = [] { return false; };
  EXPECT_EQ(run_in_order({1, 0}, 4, stop, callbacks).emitted, 0u);
}

}  // namespace
