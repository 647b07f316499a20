// A private DDS domain for one run of the programs that start their own (atc-loop, atc-shadow
// run): leased by a lock file, so that two runs on one machine never share a domain. Their
// programs on loopback would otherwise hear each other's samples (two atc-shadow runs whose
// process ids agreed mod 11 once recorded each other's tracks).
#pragma once

#include <filesystem>
#include <optional>

namespace atc::dds {

/// The domains leased when none is asked for (221..231: out of the way of the operational
/// defaults and of the tests' domains; 232's participant ports do not fit).
inline constexpr int kFirstPrivateDomain = 221;
inline constexpr int kLastPrivateDomain = 231;

/// Holds the lock `DIR/atc-domain-N.lock` (flock, released when the lease is destroyed or the
/// process ends, however it ends). Moved, not copied.
class PrivateDomain {
 public:
  /// As below, from this process's own start in the private domains (its id spreads the runs).
  static PrivateDomain lease(std::optional<int> wanted);
  /// `wanted`: that domain, or a ConfigError naming it if another run holds it; none: the
  /// first free of [first, last] from `start` on (wrapping; a process's own start spreads the
  /// runs), or a ConfigError when every one is held. `dir`: where the locks are (default the
  /// temporary directory). Throws std::system_error when a lock file cannot be opened.
  static PrivateDomain lease(std::optional<int> wanted, int start, int first = kFirstPrivateDomain,
                             int last = kLastPrivateDomain, const std::filesystem::path& dir = {});
  PrivateDomain(PrivateDomain&& other) noexcept;
  PrivateDomain& operator=(PrivateDomain&& other) noexcept;
  PrivateDomain(const PrivateDomain&) = delete;
  PrivateDomain& operator=(const PrivateDomain&) = delete;
  ~PrivateDomain();

  int id() const { return id_; }

 private:
  PrivateDomain(int id, int fd) : id_(id), fd_(fd) {}
  int id_;
  int fd_;
};

}  // namespace atc::dds
