// Search for the XML profile files: explicit path, $ATC_DDS_PROFILES, the build tree, the install
// prefix, system.
#include "atc/dds/profiles.hpp"

#include <cstdlib>
#include <system_error>

#include "atc/dds/error.hpp"

namespace atc::dds {
namespace fs = std::filesystem;

std::vector<fs::path> profile_search_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("ATC_DDS_PROFILES"); env && *env) {  // NOLINT
    dirs.emplace_back(env);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    // A build tree (build/bin/...), then an installed prefix (PREFIX/bin/...).
    dirs.push_back((exe.parent_path() / ".." / ".." / "deploy" / "dds").lexically_normal());
    dirs.push_back((exe.parent_path() / ".." / "share" / "atc" / "dds").lexically_normal());
  }
  dirs.emplace_back("/usr/share/atc/dds");
  return dirs;
}

fs::path find_profile_file(const std::string& profile, const fs::path& explicit_file) {
  std::error_code ec;
  if (!explicit_file.empty()) {
    if (!fs::is_regular_file(explicit_file, ec)) {
      throw ConfigError("DDS profile file " + explicit_file.string() + " does not exist");
    }
    return explicit_file;
  }
  if (profile.empty() || profile.find('/') != std::string::npos) {
    throw ConfigError("DDS profile name '" + profile + "' is not a plain name");
  }
  std::string tried;
  for (const fs::path& dir : profile_search_dirs()) {
    fs::path candidate = dir / (profile + ".xml");
    if (fs::is_regular_file(candidate, ec)) {
      return candidate;
    }
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  throw ConfigError("DDS profile '" + profile + "' not found (tried " + tried +
                    "; set ATC_DDS_PROFILES to the directory of the XML profiles)");
}

}  // namespace atc::dds
