// The choice between the grid and the relative encoder.
#include "atc/policy/state_encoder.hpp"

namespace atc::policy {

StateEncoder::StateEncoder(EncoderKind kind) : kind_(kind) {}

EncodedState StateEncoder::encode(const DecisionInput& input) const {
  if (kind_ == EncoderKind::kGrid) return grid_.encode(input.traffic, 0, 1);
  return relative_.encode(input.traffic, input.intents);
}

std::string StateEncoder::name() const {
  return kind_ == EncoderKind::kGrid ? grid_.name() : relative_.name();
}

std::optional<EncoderKind> StateEncoder::from_model_name(std::string_view name) {
  for (const EncoderKind kind : {EncoderKind::kGrid, EncoderKind::kRelative})
    if (StateEncoder(kind).name() == name) return kind;
  return std::nullopt;
}

}  // namespace atc::policy
