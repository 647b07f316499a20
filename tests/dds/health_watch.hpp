// The service's atm/health as a test follows it: the last sample, and waiting for one that passes.
#pragma once

#include <chrono>
#include <functional>

#include "atc/dds/reader.hpp"
#include "atm.h"
#include "test_support.hpp"

namespace atc::dds::test {

class HealthWatch {
 public:
  explicit HealthWatch(Reader<atm::ServiceHealth>& reader) : reader_(reader) {}

  /// Takes health samples until the last one passes `done`, or `timeout` passes.
  bool until(const std::function<bool(const atm::ServiceHealth&)>& done,
             std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    return eventually(
        [&] {
          for (const auto& r : reader_.take(std::chrono::milliseconds(0))) {
            if (r.meta.valid_data) {
              last_ = r.data;
              seen_ = true;
            }
          }
          return seen_ && done(last_);
        },
        timeout);
  }
  /// The last sample taken (default until one came).
  const atm::ServiceHealth& last() const { return last_; }

 private:
  Reader<atm::ServiceHealth>& reader_;
  atm::ServiceHealth last_;
  bool seen_ = false;
};

}  // namespace atc::dds::test
