// The exceptions the DDS layer throws at start-up (never from a DDS thread).
#pragma once

#include <stdexcept>

#include "atc/common/input_error.hpp"

namespace atc::dds {

/// A bad value given by the user or the configuration (a profile name, a missing profile file):
/// programs map it to exit code 2.
using ConfigError = common::ConfigError;

/// Fast DDS refused to create an entity: programs map it to exit code 1.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace atc::dds
