// InputError's message names what it knows of where: file, line, key.
#include "atc/common/input_error.hpp"

#include <gtest/gtest.h>

namespace atc::common {
namespace {

TEST(InputError, NamesTheFileTheLineAndTheKeyItKnows) {
  EXPECT_STREQ(InputError({"a.toml", 12, "advice.k"}, "must be 1 to 8").what(),
               "a.toml:12: advice.k: must be 1 to 8");
  EXPECT_STREQ(InputError({"a.jsonl", 3, ""}, "not JSON").what(), "a.jsonl:3: not JSON");
  EXPECT_STREQ(InputError({"model.bin", 0, ""}, "truncated").what(), "model.bin: truncated");
  EXPECT_STREQ(InputError({"", 0, "--delay"}, "must be >= 0").what(), "--delay: must be >= 0");
  EXPECT_STREQ(InputError({"", 0, ""}, "no scenarios").what(), "no scenarios");
  const InputError e({"a.toml", 12, "advice.k"}, "must be 1 to 8");
  EXPECT_EQ(e.where().file, "a.toml");
  EXPECT_EQ(e.where().line, 12U);
  EXPECT_EQ(e.where().key, "advice.k");
}

TEST(InputError, AMessageAsGivenKnowsNoPlace) {
  const InputError e("--out x.csv: cannot be written");
  EXPECT_STREQ(e.what(), "--out x.csv: cannot be written");
  EXPECT_TRUE(e.where().file.empty());
  EXPECT_EQ(e.where().line, 0U);
}

}  // namespace
}  // namespace atc::common
