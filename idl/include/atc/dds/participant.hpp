// A DDS domain participant created from an XML profile (one per process).
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "atc/dds/profiles.hpp"

namespace atc::dds {

namespace detail {
struct ParticipantImpl;
}

/// How to create the participant. The domain id is already resolved (resolve_domain()).
struct ParticipantOptions {
  int domain_id = 0;                      ///< 0..232
  std::string profile = kDefaultProfile;  ///< participant profile name in the XML file
  std::filesystem::path profile_file;     ///< explicit XML file; empty: find_profile_file()
  /// The RTPS participant id, 0..119 (it sets the participant's ports within the domain's);
  /// -1: the lowest free one, Fast DDS's choice.
  int participant_id = -1;
  /// How long the other participants go without hearing from this one before they declare it
  /// gone, with its writers' instances; it announces itself every fifth of that. 0: the
  /// profile's (Fast DDS's default: 20 s, every 3 s).
  std::chrono::milliseconds lease{0};
};

/// The participant of `domain` with `profile`: a profile naming a file (it contains '/' or ends
/// in ".xml") loads that file's profile named after the file's stem; a plain name is found by
/// find_profile_file() when the participant is created.
ParticipantOptions participant_options(int domain, const std::string& profile);

/// Owns the Fast DDS participant, its publisher, subscriber and topics. The XML profiles are
/// loaded before any QoS is read, so transports come from the XML, never from code.
/// Writers and readers keep the underlying participant alive, so destruction order does not
/// matter. Thread safe: writers and readers may be created from any thread.
class Participant {
 public:
  /// Throws ConfigError (bad domain id, no profile file, unknown profile name) or DdsError.
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  int domain_id() const noexcept;
  const std::string& profile() const noexcept;
  /// The XML file the profile was loaded from.
  const std::filesystem::path& profile_file() const noexcept;

  /// For the endpoint implementations in atm_dds only.
  const std::shared_ptr<detail::ParticipantImpl>& impl() const noexcept { return impl_; }

 private:
  std::shared_ptr<detail::ParticipantImpl> impl_;
};

}  // namespace atc::dds
