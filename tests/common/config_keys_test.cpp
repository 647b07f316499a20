// A key table read strictly from TOML, written as JSON and as the commented default file.
#include "atc/common/config_keys.hpp"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <span>
#include <string>
#include <vector>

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
  const std::string& text = w.text();
  EXPECT_EQ(text, "# " + std::string(30, 'a') + " " + std::string(30, 'b') + " " +
                      std::string(30, 'c') + "\n# " + std::string(30, 'd') + "\n");
}

// Booleans, arrays of integers and a nested table.
struct Schedule {
  std::vector<long> steps{10, 20};
  std::vector<int> shape{4, 4};
  bool replay = false;
  double alpha = 0.5;
  bool operator==(const Schedule&) const = default;
};

template <class V, class C>
void schedule_keys(V& v, C& c) {
  v.integers({"run", "steps", "Checkpoints", "steps"}, c.steps, 1, 1000);
  v.integers({"run", "shape", "Layers"}, c.shape, 1, std::numeric_limits<int>::max(), 2);
  v.boolean({"run.replay", "enabled", "Prioritised replay", "", "off by default"}, c.replay);
  v.number({"run.replay", "alpha", "Its exponent"}, c.alpha, 0.0, 1.0);
}

Schedule read_schedule(const std::string& text) {
  TomlReader r(text, "run.toml");
  Schedule run;
  schedule_keys(r, run);
  r.finish();
  return run;
}

std::string schedule_error_of(const std::string& text) {
  try {
    read_schedule(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigKeys, ArraysBooleansAndNestedTablesAreReadStrictly) {
  const Schedule run = read_schedule("[run]\nsteps = [5]\n[run.replay]\nenabled = true\n");
  EXPECT_EQ(run.steps, std::vector<long>{5});
  EXPECT_EQ(run.shape, (std::vector<int>{4, 4}));
  EXPECT_TRUE(run.replay);
  EXPECT_DOUBLE_EQ(run.alpha, 0.5);
  EXPECT_DOUBLE_EQ(read_schedule("[run.replay]\nalpha = 1\n").alpha, 1.0);

  EXPECT_EQ(schedule_error_of("[run]\nsteps = [5, 0]\n"),
            "run.toml:2: run.steps = [5, 0]: every value must be 1 to 1000");
  EXPECT_EQ(schedule_error_of("[run]\nsteps = [5, \"x\"]\n"),
            "run.toml:2: run.steps = [5, \"x\"]: expected an array of integers");
  EXPECT_EQ(schedule_error_of("[run]\nshape = [8]\n"),
            "run.toml:2: run.shape = [8]: must hold 2 integers");
  EXPECT_EQ(schedule_error_of("[run.replay]\nenabled = 1\n"),
            "run.toml:2: run.replay.enabled = 1: expected true or false");
  EXPECT_EQ(schedule_error_of("[run.replay]\nbeta = 1\n"),
            "run.toml:2: run.replay.beta = 1: unknown key");
  EXPECT_EQ(schedule_error_of("[run.other]\n"), "run.toml:1: run.other: unknown table");
  EXPECT_EQ(schedule_error_of("[run]\nreplay = 3\n"),
            "run.toml:2: run.replay = 3: expected a table");
}

TEST(ConfigKeys, NestedTablesNestInTheJsonAndTheDefaultFileReadsBack) {
  JsonWriter j;
  const Schedule run;
  schedule_keys(j, run);
  EXPECT_EQ(j.json().dump(),
            R"({"run":{"replay":{"alpha":0.5,"enabled":false},"shape":[4,4],"steps":[10,20]}})");
  DefaultFileWriter w("Runs.");
  schedule_keys(w, run);
  EXPECT_EQ(w.text(),
            "# Runs.\n"
            "\n[run]\n"
            "# Checkpoints; steps, integers, each 1 to 1000.\n"
            "steps = [10, 20]\n"
            "# Layers; 2 integers, each 1 or more.\n"
            "shape = [4, 4]\n"
            "\n[run.replay]\n"
            "# Prioritised replay; true or false; off by default.\n"
            "enabled = false\n"
            "# Its exponent; 0 to 1.\n"
            "alpha = 0.5\n");
  EXPECT_TRUE(read_schedule(w.text()) == Schedule{});
}

TEST(ConfigKeys, ARuleErrorNamesTheLineOfTheFirstKeyTheFileSets) {
  TomlReader r("[timing]\ncount = 2\n\nperiod_s = 0\n", "demo.toml");
  Demo d;
  demo_keys(r, d);
  EXPECT_STREQ(r.rule_error({"timing.period_s", "timing.count"}, "period_s and count").what(),
               "demo.toml:4: period_s and count");
  EXPECT_STREQ(r.rule_error({"id.name"}, "no name").what(), "demo.toml: no name");
}

// A demo array of tables: [[feed]] with a name and a rate, each with [[feed.part]] counts.
struct Feed {
  std::string name = "x";
  double rate = 1.0;
  std::vector<int> parts;
};

std::vector<Feed> read_feeds(const std::string& text) {
  TomlReader r(text, "feeds.toml");
  std::vector<Feed> feeds(r.table_count("feed"));
  for (std::size_t i = 0; i < feeds.size(); ++i) {
    const std::string t = "feed[" + std::to_string(i) + "]";
    r.text({t, "name", "its name"}, feeds[i].name, 8, false);
    r.number({t, "rate", "its rate"}, feeds[i].rate, 0.0, 10.0);
    const std::size_t parts = r.table_count(t + ".part");
    for (std::size_t j = 0; j < parts; ++j) {
      int n = 0;
      r.integer({t + ".part[" + std::to_string(j) + "]", "n", "a count"}, n, 0, 9);
      feeds[i].parts.push_back(n);
    }
  }
  r.finish();
  return feeds;
}

std::string feeds_error_of(const std::string& text) {
  try {
    read_feeds(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigKeys, ArraysOfTablesAreReadElementByElementStrictly) {
  const std::vector<Feed> feeds = read_feeds(
      "[[feed]]\nname = \"a\"\n[[feed.part]]\nn = 1\n[[feed.part]]\nn = 2\n"
      "[[feed]]\nrate = 2.5\n");
  ASSERT_EQ(feeds.size(), 2U);
  EXPECT_EQ(feeds[0].name, "a");
  EXPECT_EQ(feeds[0].parts, (std::vector<int>{1, 2}));
  EXPECT_EQ(feeds[1].name, "x");
  EXPECT_DOUBLE_EQ(feeds[1].rate, 2.5);
  EXPECT_TRUE(feeds[1].parts.empty());
  EXPECT_TRUE(read_feeds("").empty());
  EXPECT_EQ(feeds_error_of("[[feed]]\nname = \"a\"\n[[feed]]\nnam = \"b\"\n"),
            "feeds.toml:4: feed[1].nam = \"b\": unknown key");
  EXPECT_EQ(feeds_error_of("[[feed]]\nrate = 11\n"),
            "feeds.toml:2: feed[0].rate = 11: must be 0 to 10");
  EXPECT_EQ(feeds_error_of("[[feed]]\n[[feed.part]]\nn = 10\n"),
            "feeds.toml:3: feed[0].part[0].n = 10: must be 0 to 9");
  EXPECT_EQ(feeds_error_of("feed = 3\n"),
            "feeds.toml:1: feed = 3: expected an array of tables ([[feed]])");
  EXPECT_EQ(feeds_error_of("[feed]\nname = \"a\"\n"),
            "feeds.toml:1: feed: expected an array of tables ([[feed]])");
  EXPECT_EQ(feeds_error_of("[[food]]\n"), "feeds.toml:1: food: unknown table");
}

TEST(ConfigKeys, AnArrayOfTablesIsWrittenAsACommentedExample) {
  DefaultFileWriter w("Feeds.");
  const Demo d;
  demo_keys(w, d);
  w.begin_example("feed", "A feed, for example:");
  const std::string name = "a";
  const double rate = 2.0;
  w.text({"feed", "name", "its name"}, name, 8, false);
  w.number({"feed", "rate", "its rate"}, rate, 0.0, 10.0);
  w.integer({"feed.limits", "n", "a count"}, 3, 0, 9);
  const std::string& text = w.text();
  EXPECT_NE(text.find("# A feed, for example:\n\n# [[feed]]\n# its name; not empty, at most 8 "
                      "characters.\n# name = \"a\"\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n# [feed.limits]\n# a count; integer 0 to 9.\n# n = 3\n"),
            std::string::npos)
      << text;
  // The example is all comments: the file reads back as the defaults, with no feed.
  EXPECT_TRUE(read(text) == Demo{});
  EXPECT_TRUE(read_feeds("").empty());
}

TEST(ConfigKeys, NumbersAreWrittenAsPeopleWriteThem) {
  EXPECT_EQ(number_text(600.0), "600");
  EXPECT_EQ(number_text(0.05), "0.05");
  EXPECT_EQ(number_text(-1.0), "-1");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
}

}  // namespace
}  // namespace atc::common
