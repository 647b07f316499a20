// PrivateDomain: a lock file per domain, taken without waiting.
#include "atc/dds/private_domain.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>
#include <utility>

#include "atc/dds/error.hpp"

namespace atc::dds {
namespace {

// The lock of domain `id` in `dir`, held: its descriptor; -1 if another process holds it.
int try_lock(const std::filesystem::path& dir, int id) {
  const std::filesystem::path path = dir / ("atc-domain-" + std::to_string(id) + ".lock");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::system_error(errno, std::generic_category(), path.string());
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return fd;
  const int error = errno;
  ::close(fd);
  if (error == EWOULDBLOCK) return -1;
  throw std::system_error(error, std::generic_category(), "flock " + path.string());
}

}  // namespace

PrivateDomain PrivateDomain::lease(std::optional<int> wanted) {
  constexpr int kCount = kLastPrivateDomain - kFirstPrivateDomain + 1;
  return lease(wanted, kFirstPrivateDomain + static_cast<int>(::getpid() % kCount));
}

PrivateDomain PrivateDomain::lease(std::optional<int> wanted, int start, int first, int last,
                                   const std::filesystem::path& dir) {
  const std::filesystem::path where = dir.empty() ? std::filesystem::temp_directory_path() : dir;
  if (wanted) {
    const int fd = try_lock(where, *wanted);
    if (fd < 0)
      throw ConfigError(
          "DDS domain " + std::to_string(*wanted) + " is in use by another run on this machine (" +
          (where / ("atc-domain-" + std::to_string(*wanted) + ".lock")).string() + " is locked)");
    return {*wanted, fd};
  }
  const int count = last - first + 1;
  for (int k = 0; k < count; ++k) {
    const int id = first + ((start - first) % count + count + k) % count;
    if (const int fd = try_lock(where, id); fd >= 0) return {id, fd};
  }
  throw ConfigError("every private DDS domain " + std::to_string(first) + ".." +
                    std::to_string(last) +
                    " is in use by another run on this machine (give one "
                    "with --domain)");
}

PrivateDomain::PrivateDomain(PrivateDomain&& other) noexcept
    : id_(other.id_), fd_(std::exchange(other.fd_, -1)) {}

PrivateDomain& PrivateDomain::operator=(PrivateDomain&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    id_ = other.id_;
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

PrivateDomain::~PrivateDomain() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace atc::dds
