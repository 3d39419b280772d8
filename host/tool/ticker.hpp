#pragma once
// A thread that calls a function at a steady period until it is destroyed: the progress line's
// clock while the main thread waits for a frame.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace hf::tool {

class Ticker {
  public:
    /// Calls `tick` every `period` on a thread of its own, from one period after now.
    Ticker(std::function<void()> tick, std::chrono::milliseconds period);
    /// Stops the thread and waits for it: `tick` is not called after this returns.
    ~Ticker();

    Ticker(const Ticker&) = delete;
    Ticker& operator=(const Ticker&) = delete;

  private:
    void run();

    std::function<void()> tick_;
    std::chrono::milliseconds period_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stop_ = false;
    std::thread thread_;
};

} // namespace hf::tool
