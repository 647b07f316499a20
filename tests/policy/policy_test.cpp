// A policy saved and loaded as a model file, checked against its header, ranking feasible actions.
#include "atc/policy/policy.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

namespace atc::policy {
namespace {

class PolicyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("atc_policy_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }

  enum class Kind { kGrid, kDueling, kRelative };
  static Policy random_policy(Kind kind = Kind::kGrid) {
    QNetworkShape shape;
    shape.dueling = kind == Kind::kDueling;
    QFunction net = kind == Kind::kRelative ? QFunction(SetQNetwork(SetQNetworkShape{}))
                                            : QFunction(QNetwork(shape));
    simulator::Rng rng(3);
    net.initialise(rng);
    return Policy(ActionTable::paper(), std::move(net), {{"seed", 3}, {"steps", 0}});
  }

  // Rewrites the model file at `from` into `to` with the header edited by `edit`.
  static void edit_header(const std::string& from, const std::string& to,
                          const std::function<void(nlohmann::json&)>& edit) {
    Model m = read_model(from);
    m.header.erase("tensors");
    edit(m.header);
    write_model(to, m);
  }

  std::filesystem::path dir_;
};

EncodedState some_state(const Policy& p) {
  static const std::vector<Observation> traffic{{{30.0, 114.0}, 9000.0, 230.0, 90.0, 0.0, "A320"},
                                                {{30.0, 114.1}, 9000.0, 230.0, 270.0, 0.0, "B738"},
                                                {{30.1, 114.0}, 9300.0, 220.0, 180.0, 0.0, "A333"}};
  return p.encoder().encode({traffic, {ReferenceIntent{9000.0, 40000.0, 20.0}, ReferenceIntent{}}});
}

TEST_F(PolicyFile, SaveLoadGivesTheSameDecisionsAndHeader) {
  for (const Kind kind : {Kind::kGrid, Kind::kDueling, Kind::kRelative}) {
    const Policy p = random_policy(kind);
    p.save(path("m.bin"));
    const Policy q = Policy::load(path("m.bin"));
    EXPECT_EQ(q.actions().size(), 40u);
    EXPECT_TRUE(q.network().same_shape(p.network()));
    EXPECT_EQ(q.encoder().kind(), p.encoder().kind());
    EXPECT_EQ(q.encoder().kind() == EncoderKind::kRelative, kind == Kind::kRelative);
    EXPECT_EQ(q.header()["encoder"]["name"],
              kind == Kind::kRelative ? "relative-v1" : "grid-20x20x20-v1");
    EXPECT_EQ(q.training()["seed"], 3);
    const std::vector<bool> all(40, true);
    QFunction::Activations s1, s2;
    const std::vector<RankedAction> a = p.rank(some_state(p), all, s1),
                                    b = q.rank(some_state(q), all, s2);
    ASSERT_EQ(a.size(), 40u);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].index, b[i].index);
      EXPECT_EQ(a[i].q, b[i].q);
      if (i > 0) {
        EXPECT_GE(a[i - 1].q, a[i].q);  // best first
      }
    }
  }
}

TEST_F(PolicyFile, RankingSkipsMaskedActions) {
  const Policy p = random_policy();
  std::vector<bool> mask(40, false);
  mask[0] = mask[7] = mask[33] = true;
  QFunction::Activations s;
  const std::vector<RankedAction> r = p.rank(some_state(p), mask, s);
  ASSERT_EQ(r.size(), 3u);
  for (const RankedAction& a : r) EXPECT_TRUE(mask[a.index]);
  EXPECT_EQ(r[0].q, std::max({s.q(0), s.q(7), s.q(33)}));
}

TEST_F(PolicyFile, MismatchedHeadersAreRefusedNamingTheProblem) {
  random_policy().save(path("good.bin"));
  const auto expect_refused = [&](const char* name,
                                  const std::function<void(nlohmann::json&)>& edit,
                                  const std::string& words) {
    edit_header(path("good.bin"), path(name), edit);
    try {
      (void)Policy::load(path(name));
      ADD_FAILURE() << name << " loaded";
    } catch (const ModelFileError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path(name)), std::string::npos) << what;
      EXPECT_NE(what.find(words), std::string::npos) << what;
    }
  };
  expect_refused(
      "encoder.bin", [](nlohmann::json& h) { h["encoder"]["name"] = "egocentric-v1"; }, "encoder");
  expect_refused(
      "format.bin", [](nlohmann::json& h) { h["format"] = "onnx"; }, "format");
  expect_refused(
      "kind.bin",
      [](nlohmann::json& h) { h["action_table"]["commands"][3]["kind"] = "barrel_roll"; },
      "commands[3]");
  expect_refused(
      "outputs.bin", [](nlohmann::json& h) { h["action_table"]["commands"].erase(19); }, "outputs");
  expect_refused(
      "hidden.bin",
      [](nlohmann::json& h) {
        h["network"]["hidden"] = {128, 64};
      },
      "dense1/w");
  expect_refused(
      "nonetwork.bin", [](nlohmann::json& h) { h.erase("network"); }, "network");
  expect_refused(
      "gridasrelative.bin", [](nlohmann::json& h) { h["encoder"]["name"] = "relative-v1"; },
      "network kind");
}

TEST_F(PolicyFile, ARelativeModelsHeaderIsCheckedAgainstItsEncoder) {
  random_policy(Kind::kRelative).save(path("good.bin"));
  const auto refused = [&](const char* name, const std::function<void(nlohmann::json&)>& edit) {
    edit_header(path("good.bin"), path(name), edit);
    try {
      (void)Policy::load(path(name));
      return std::string("loaded");
    } catch (const ModelFileError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_NE(
      refused("asgrid.bin", [](nlohmann::json& h) { h["encoder"]["name"] = "grid-20x20x20-v1"; })
          .find("not the grid encoder's"),
      std::string::npos);
  EXPECT_NE(refused("element.bin", [](nlohmann::json& h) { h["network"]["element"] = 12; })
                .find("element features are not the encoder's"),
            std::string::npos);
  EXPECT_NE(refused("sethidden.bin",
                    [](nlohmann::json& h) {
                      h["network"]["set_hidden"] = {32, 64};
                    })
                .find("set1/w"),
            std::string::npos);
  EXPECT_NE(refused("odd.bin", [](nlohmann::json& h) { h["network"]["outputs"] = 41; }).find("odd"),
            std::string::npos);
}

TEST_F(PolicyFile, ACorruptFileIsRefused) {
  random_policy().save(path("m.bin"));
  std::fstream f(path("m.bin"), std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(5000);
  f.put('\x7f');
  f.close();
  EXPECT_THROW((void)Policy::load(path("m.bin")), ModelFileError);
}

}  // namespace
}  // namespace atc::policy
