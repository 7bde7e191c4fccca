#pragma once
// The door of a DDS listener's calls. Fast DDS does not wait for a running on_data_available when
// its listener is unset or its reader deleted, and the owner may be destroyed the moment a call
// sets what its waiter waits for: the owner's destructor closes the gate, which no new call passes
// and which waits for the calls still running to leave, before DDS and the members they touch go.
#include <condition_variable>
#include <mutex>

namespace momentum::transport {

class ListenerGate {
 public:
  // One listener call, from entering to leaving; passed() is false once the gate is closed.
  class Call {
   public:
    explicit Call(ListenerGate& gate) : gate_(gate) {
      std::lock_guard<std::mutex> lock(gate_.mutex_);
      passed_ = !gate_.closed_;
      if (passed_) ++gate_.running_;
    }
    ~Call() {
      if (!passed_) return;
      // Notified under the lock: close() cannot wake, and the gate go, before it is released.
      std::lock_guard<std::mutex> lock(gate_.mutex_);
      --gate_.running_;
      gate_.left_.notify_all();
    }
    Call(const Call&) = delete;
    Call& operator=(const Call&) = delete;
    bool passed() const { return passed_; }

   private:
    ListenerGate& gate_;
    bool passed_ = false;
  };

  // No call passes from here on; returns when the running ones have left.
  void close() {
    std::unique_lock<std::mutex> lock(mutex_);
    closed_ = true;
    left_.wait(lock, [&] { return running_ == 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable left_;
  int running_ = 0;
  bool closed_ = false;
};

}  // namespace momentum::transport
