// A mailbox of one: the newest item waits for the worker, and an item that arrives while one is
// still waiting replaces it (the older is dropped and counted). A node whose pipeline is slower
// than its sensor thus always works on the newest cloud, with no queue growing behind it.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>
#include <utility>

namespace foothold::node {

template <typename T>
class CloudMailbox {
 public:
  /// Leaves `item` for Take. Returns whether an item was dropped: the one still waiting, which
  /// `item` replaces, or after Close `item` itself.
  bool Put(T item) {
    bool replaced = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++received_;
      if (closed_) {
        ++dropped_;
        return true;
      }
      replaced = waiting_.has_value();
      if (replaced) ++dropped_;
      waiting_ = std::move(item);
    }
    ready_.notify_one();
    return replaced;
  }

  /// Waits for an item and takes it; nothing once the mailbox is closed (a waiting item is
  /// still taken first).
  std::optional<T> Take() {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [this] { return waiting_.has_value() || closed_; });
    std::optional<T> item = std::move(waiting_);
    waiting_.reset();
    return item;
  }

  /// Wakes every Take; later Puts are dropped.
  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }

  /// Items put so far, and of those, dropped (replaced before they were taken, or put after
  /// Close).
  std::size_t received() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }
  std::size_t dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::optional<T> waiting_;
  bool closed_ = false;
  std::size_t received_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace foothold::node
