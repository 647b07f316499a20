// Finding the Fast DDS XML profile file that defines a participant profile.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace atc::dds {

/// The default participant profile: shared memory + UDPv4 on 127.0.0.1 only.
inline constexpr const char* kDefaultProfile = "local";

/// The directories searched for `<profile>.xml` when no explicit file is given, in order:
/// $ATC_DDS_PROFILES, `<dir of the executable>/../../deploy/dds` (a build tree),
/// `<dir of the executable>/../share/atc/dds` (an install prefix), `/usr/share/atc/dds`.
std::vector<std::filesystem::path> profile_search_dirs();

/// The XML file for `profile`: `explicit_file` if not empty (it must exist), else the first
/// `<dir>/<profile>.xml` of profile_search_dirs(). Throws ConfigError listing what was tried.
std::filesystem::path find_profile_file(const std::string& profile,
                                        const std::filesystem::path& explicit_file = {});

}  // namespace atc::dds
