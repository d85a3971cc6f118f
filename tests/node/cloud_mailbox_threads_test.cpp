// The node's mailbox of one: the newest item wins, every item is either taken or counted as
// dropped, and Close wakes a waiting worker. Run under ThreadSanitizer too.
#include "cloud_mailbox.h"

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace foothold::node {
namespace {

TEST(CloudMailbox, NewestReplacesTheWaitingOne) {
  CloudMailbox<int> box;
  EXPECT_FALSE(box.Put(1));
  EXPECT_TRUE(box.Put(2));
  EXPECT_TRUE(box.Put(3));
  EXPECT_EQ(box.Take(), 3);
  EXPECT_EQ(box.received(), 3u);
  EXPECT_EQ(box.dropped(), 2u);
  EXPECT_FALSE(box.Put(4));
  EXPECT_EQ(box.Take(), 4);
  EXPECT_EQ(box.dropped(), 2u);
}

TEST(CloudMailbox, CloseHandsOverTheWaitingItemThenNothing) {
  CloudMailbox<int> box;
  box.Put(7);
  box.Close();
  EXPECT_EQ(box.Take(), 7);
  EXPECT_EQ(box.Take(), std::nullopt);
  EXPECT_TRUE(box.Put(8));  // after Close: dropped
  EXPECT_EQ(box.Take(), std::nullopt);
  EXPECT_EQ(box.received(), 2u);
  EXPECT_EQ(box.dropped(), 1u);
}

TEST(CloudMailbox, CloseWakesAWaitingTake) {
  CloudMailbox<int> box;
  std::atomic<bool> returned{false};
  std::thread worker([&] {
    EXPECT_EQ(box.Take(), std::nullopt);
    returned = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(returned);
  box.Close();
  worker.join();
  EXPECT_TRUE(returned);
}

// A fast producer and a slow consumer: the consumer sees an increasing subsequence ending with
// the last item, and taken + dropped = received.
TEST(CloudMailbox, SlowConsumerSeesTheNewestAndEveryItemIsAccountedFor) {
  CloudMailbox<int> box;
  constexpr int kItems = 20000;
  std::vector<int> taken;
  std::thread worker([&] {
    while (std::optional<int> item = box.Take()) {
      taken.push_back(*item);
      if (taken.size() % 16 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  for (int i = 0; i < kItems; ++i) box.Put(i);
  box.Close();  // the item still waiting, if any, is handed over first
  worker.join();
  ASSERT_FALSE(taken.empty());
  EXPECT_EQ(taken.back(), kItems - 1);
  for (std::size_t i = 1; i < taken.size(); ++i) EXPECT_LT(taken[i - 1], taken[i]);
  EXPECT_EQ(box.received(), static_cast<std::size_t>(kItems));
  EXPECT_EQ(taken.size() + box.dropped(), static_cast<std::size_t>(kItems));
  EXPECT_GT(box.dropped(), 0u);
}

}  // namespace
}  // namespace foothold::node
