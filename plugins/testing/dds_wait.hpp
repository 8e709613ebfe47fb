// Test helper for DDS tests: wait (at most 5 s) for a reader to match a writer, or for samples.
#pragma once

#include <chrono>
#include <thread>

#include "hanav/dds/dds.hpp"

namespace hanav::testing {

// Calls `f` for samples of `reader` until one came or 5 s passed; true when one came.
template <class T, class F>
bool take_within_5s(dds::Reader<T>& reader, F&& f) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < end) {
    if (reader.take(f) > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// True once `ready()` holds, polled every 10 ms for at most 5 s.
template <class F>
bool within_5s(F&& ready) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ready();
}

}  // namespace hanav::testing
