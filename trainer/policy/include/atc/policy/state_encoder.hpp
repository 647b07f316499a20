// The state a policy decides on, encoded by the encoder its model names: the paper's grid or the
// relative encoder.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "atc/policy/grid_encoder.hpp"
#include "atc/policy/relative_encoder.hpp"

namespace atc::policy {

/// Which encoder a model reads its state with.
enum class EncoderKind { kGrid, kRelative };

/// What a policy decides on: every aircraft as surveillance sees it, the pair first (A, B), and
/// the pair's intents (read by the relative encoder only).
struct DecisionInput {
  std::span<const Observation> traffic;
  std::array<ReferenceIntent, 2> intents;
};

/// A state as one of the encoders gives it.
using EncodedState = std::variant<SparseState, RelativeState>;

/// One of the encoders. Pure; thread-safe.
class StateEncoder {
 public:
  explicit StateEncoder(EncoderKind kind = EncoderKind::kGrid);

  EncodedState encode(const DecisionInput& input) const;
  EncoderKind kind() const { return kind_; }
  /// The name the model file records ("grid-20x20x20-v1", "relative-v1").
  std::string name() const;
  /// The kind of the encoder a model file names, if this build has it.
  static std::optional<EncoderKind> from_model_name(std::string_view name);

 private:
  EncoderKind kind_;
  GridEncoder grid_;
  RelativeEncoder relative_;
};

}  // namespace atc::policy
