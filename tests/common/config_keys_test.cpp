// A key table read strictly from TOML, written as JSON and as the commented default file.
#include "atc/common/config_keys.hpp"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <span>
#include <string>

namespace atc::common {
namespace {

enum class Mode { kFast, kSafe };
constexpr std::array<Named<Mode>, 2> kModes{{{"fast", Mode::kFast}, {"safe", Mode::kSafe}}};

struct Demo {
  double period_s = 1.5;
  int count = 3;
  std::string name = "demo";
  Mode mode = Mode::kSafe;
  bool operator==(const Demo&) const = default;
};

template <class V, class C>
void demo_keys(V& v, C& c) {
  v.number({"timing", "period_s", "How often it runs", "seconds", "0: never"}, c.period_s, 0.0,
           60.0);
  v.integer({"timing", "count", "How many at once"}, c.count, 1, 8);
  v.text({"id", "name", "What it is called"}, c.name, 8, false);
  v.choice({"id", "mode", "How it runs"}, c.mode, std::span<const Named<Mode>>(kModes));
}

Demo read(const std::string& text) {
  TomlReader r(text, "demo.toml");
  Demo d;
  demo_keys(r, d);
  r.finish();
  return d;
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigKeys, AFileSetsOnlyTheKeysItNames) {
  const Demo d = read("[timing]\ncount = 5\n[id]\nmode = \"fast\"\n");
  EXPECT_EQ(d.count, 5);
  EXPECT_EQ(d.mode, Mode::kFast);
  EXPECT_DOUBLE_EQ(d.period_s, 1.5);
  EXPECT_EQ(d.name, "demo");
  EXPECT_TRUE(read("") == Demo{});
}

TEST(ConfigKeys, EveryBadValueNamesFileLineAndKey) {
  EXPECT_EQ(error_of("[timing]\ncount = 9\n"), "demo.toml:2: timing.count = 9: must be 1 to 8");
  EXPECT_EQ(error_of("[timing]\ncount = 2.0\n"),
            "demo.toml:2: timing.count = 2: expected an integer");
  EXPECT_EQ(error_of("[timing]\n\nperiod_s = 61\n"),
            "demo.toml:3: timing.period_s = 61: must be 0 to 60");
  EXPECT_EQ(error_of("[timing]\nperiod_s = \"1\"\n"),
            "demo.toml:2: timing.period_s = \"1\": expected a number");
  EXPECT_EQ(error_of("[id]\nname = \"\"\n"), "demo.toml:2: id.name = \"\": must not be empty");
  EXPECT_EQ(error_of("[id]\nname = \"ninechars\"\n"),
            "demo.toml:2: id.name = \"ninechars\": must be at most 8 characters");
  EXPECT_EQ(error_of("[id]\nmode = \"slow\"\n"),
            "demo.toml:2: id.mode = \"slow\": must be one of fast, safe");
  EXPECT_EQ(error_of("[id]\nnickname = \"x\"\n"), "demo.toml:2: id.nickname = \"x\": unknown key");
  EXPECT_EQ(error_of("[ids]\n"), "demo.toml:1: ids: unknown table");
  EXPECT_EQ(error_of("id = 3\n"), "demo.toml:1: id = 3: expected a table");
  EXPECT_EQ(error_of("[timing\n").rfind("demo.toml:1: ", 0), 0U) << error_of("[timing\n");
}

TEST(ConfigKeys, TheLineOfAKeyIsKnownOnceRead) {
  TomlReader r("[timing]\n\ncount = 2\n", "demo.toml");
  Demo d;
  demo_keys(r, d);
  EXPECT_EQ(r.line_of("timing.count"), 3U);
  EXPECT_FALSE(r.line_of("timing.period_s").has_value());
}

TEST(ConfigKeys, TheJsonHasEveryKeyChoicesByName) {
  JsonWriter w;
  const Demo d;
  demo_keys(w, d);
  EXPECT_EQ(w.json().dump(),
            R"({"id":{"mode":"safe","name":"demo"},"timing":{"count":3,"period_s":1.5}})");
}

TEST(ConfigKeys, TheDefaultFileCommentsEveryKeyAndReadsBackAsTheDefaults) {
  DefaultFileWriter w("A demo configuration.");
  const Demo d;
  demo_keys(w, d);
  EXPECT_EQ(w.text(),
            "# A demo configuration.\n"
            "\n[timing]\n"
            "# How often it runs; seconds, 0 to 60; 0: never.\n"
            "period_s = 1.5\n"
            "# How many at once; integer 1 to 8.\n"
            "count = 3\n"
            "\n[id]\n"
            "# What it is called; not empty, at most 8 characters.\n"
            "name = \"demo\"\n"
            "# How it runs: \"fast\" or \"safe\".\n"
            "mode = \"safe\"\n");
  EXPECT_TRUE(read(w.text()) == Demo{});
}

TEST(ConfigKeys, LongCommentsWrapAtOneHundredColumns) {
  DefaultFileWriter w(std::string(30, 'a') + " " + std::string(30, 'b') + " " +
                      std::string(30, 'c') + " " + std::string(30, 'd'));
  const std::string text = w.text();
  EXPECT_EQ(text, "# " + std::string(30, 'a') + " " + std::string(30, 'b') + " " +
                      std::string(30, 'c') + "\n# " + std::string(30, 'd') + "\n");
}

TEST(ConfigKeys, NumbersAreWrittenAsPeopleWriteThem) {
  EXPECT_EQ(number_text(600.0), "600");
  EXPECT_EQ(number_text(0.05), "0.05");
  EXPECT_EQ(number_text(-1.0), "-1");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
}

}  // namespace
}  // namespace atc::common
