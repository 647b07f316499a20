// PrivateDomain: two leases never share a domain; a held one asked for by number is refused
// with its name; a lease ended frees its domain.
#include "atc/dds/private_domain.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "atc/dds/error.hpp"

namespace atc::dds {
namespace {

class PrivateDomains : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("atc-private-domain-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  PrivateDomain lease(std::optional<int> wanted, int start) const {
    return PrivateDomain::lease(wanted, start, 10, 12, dir_);
  }
  std::filesystem::path dir_;
};

TEST_F(PrivateDomains, LeasesNeverShareADomainAndWrapFromTheirStart) {
  std::vector<PrivateDomain> held;
  held.push_back(lease(std::nullopt, 11));
  held.push_back(lease(std::nullopt, 11));
  held.push_back(lease(std::nullopt, 11));
  EXPECT_EQ(held[0].id(), 11);
  EXPECT_EQ(held[1].id(), 12);
  EXPECT_EQ(held[2].id(), 10) << "wrapped to the range's first";
  try {
    lease(std::nullopt, 10);
    ADD_FAILURE() << "a fourth lease of three domains";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("every private DDS domain 10..12 is in use"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(PrivateDomains, ADomainAskedForIsRefusedWhileHeldAndFreeOnceReleased) {
  std::optional<PrivateDomain> first = lease(12, 10);
  EXPECT_EQ(first->id(), 12);
  try {
    lease(12, 10);
    ADD_FAILURE() << "domain 12 leased twice";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("DDS domain 12 is in use by another run"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(lease(std::nullopt, 12).id(), 10) << "the next free after the held 12";
  first.reset();
  EXPECT_EQ(lease(12, 10).id(), 12);
}

TEST_F(PrivateDomains, AMovedLeaseKeepsItsLock) {
  PrivateDomain moved = lease(std::nullopt, 10);
  PrivateDomain taken = std::move(moved);
  EXPECT_EQ(taken.id(), 10);
  EXPECT_EQ(lease(std::nullopt, 10).id(), 11);
}

}  // namespace
}  // namespace atc::dds
