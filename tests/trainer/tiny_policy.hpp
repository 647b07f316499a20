// A small policy for tests of the deciders and the evaluation: the paper's action table and the
// grid encoder's input, hidden layers of 4, Glorot weights from seed 5.
#pragma once

#include <nlohmann/json.hpp>
#include <utility>

#include "atc/policy/policy.hpp"
#include "atc/simulator/random.hpp"

namespace atc::trainer::test {

inline policy::Policy tiny_policy(nlohmann::json training = nlohmann::json::object()) {
  policy::QNetworkShape shape;
  shape.hidden1 = 4;
  shape.hidden2 = 4;
  policy::QNetwork net(shape);
  simulator::Rng rng(5);
  net.initialise(rng);
  return policy::Policy(policy::ActionTable::paper(), std::move(net), std::move(training));
}

}  // namespace atc::trainer::test
