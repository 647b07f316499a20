// The model file: round trip, model_id, and rejection of truncated, corrupted or wrong files.
#include "atc/policy/model_file.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "atc/policy/checksums.hpp"

namespace atc::policy {
namespace {

Model small_model() {
  Model model;
  model.header = {{"encoder", {{"name", "grid"}, {"cells", 8}}},
                  {"actions", {"hold", "left_15", "right_15"}},
                  {"layers", {3, 2}},
                  {"training", {{"learning_rate", 0.00025}, {"gamma", 0.99}}},
                  {"training_hash", "abc123"},
                  {"seeds", {{"init", 7}, {"replay", 8}}},
                  {"steps", 123456},
                  {"git_revision", "deadbeef"}};
  model.tensors.push_back({"w1", {2, 3}, {1.0F, -0.0F, 1e-40F, 3.4e38F, -1.5F, 0.1F}});
  model.tensors.push_back({"b1", {3}, {0.0F, -2.25F, std::numeric_limits<float>::min()}});
  return model;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  out.push_back(static_cast<std::uint8_t>(value));
  out.push_back(static_cast<std::uint8_t>(value >> 8));
  out.push_back(static_cast<std::uint8_t>(value >> 16));
  out.push_back(static_cast<std::uint8_t>(value >> 24));
}

// A file built by hand from the documented layout, with a correct CRC-32.
std::vector<std::uint8_t> craft(const std::string& header, const std::vector<float>& values,
                                std::uint32_t version = 1) {
  std::vector<std::uint8_t> out = {'A', 'T', 'C', 'D', 'Q', 'N', 0, 1};
  put_u32(out, version);
  put_u32(out, static_cast<std::uint32_t>(header.size()));
  out.insert(out.end(), header.begin(), header.end());
  while (out.size() % 4 != 0) {
    out.push_back(0);
  }
  for (const float value : values) {
    put_u32(out, std::bit_cast<std::uint32_t>(value));
  }
  put_u32(out, crc32(out));
  return out;
}

// Expects parse() to throw ModelFileError whose message contains `part`.
void expect_error(const std::vector<std::uint8_t>& bytes, const std::string& part) {
  try {
    parse(bytes, "model.bin");
    ADD_FAILURE() << "no error, expected one containing: " << part;
  } catch (const ModelFileError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("model.bin: ", 0), 0U) << message;
    EXPECT_NE(message.find(part), std::string::npos) << message;
  }
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::path(testing::TempDir()) / name).string();
}

TEST(ModelFile, RoundTripIsBitExact) {
  const Model model = small_model();
  const Model back = parse(serialize(model), "model.bin");
  EXPECT_EQ(back.header, model.header);
  ASSERT_EQ(back.tensors.size(), model.tensors.size());
  for (std::size_t t = 0; t < model.tensors.size(); ++t) {
    EXPECT_EQ(back.tensors[t].name, model.tensors[t].name);
    EXPECT_EQ(back.tensors[t].shape, model.tensors[t].shape);
    ASSERT_EQ(back.tensors[t].values.size(), model.tensors[t].values.size());
    for (std::size_t i = 0; i < model.tensors[t].values.size(); ++i) {
      EXPECT_EQ(std::bit_cast<std::uint32_t>(back.tensors[t].values[i]),
                std::bit_cast<std::uint32_t>(model.tensors[t].values[i]))
          << model.tensors[t].name << "[" << i << "]";
    }
  }
}

TEST(ModelFile, RoundTripOfScalarAndEmptyTensors) {
  Model model;
  model.header = nlohmann::json::object();
  model.tensors.push_back({"scale", {}, {2.5F}});
  model.tensors.push_back({"none", {0, 4}, {}});
  const Model back = parse(serialize(model), "model.bin");
  ASSERT_EQ(back.tensors.size(), 2U);
  EXPECT_EQ(back.tensors[0].values, std::vector<float>{2.5F});
  EXPECT_EQ(back.tensors[1].shape, (std::vector<std::size_t>{0, 4}));
  EXPECT_TRUE(back.tensors[1].values.empty());
}

TEST(ModelFile, LayoutIsTheDocumentedLittleEndianOne) {
  Model model;
  model.header = {{"steps", 1}};
  model.tensors.push_back({"w", {2}, {1.0F, -2.0F}});
  const std::vector<std::uint8_t> bytes = serialize(model);
  const std::string header = R"({"steps":1,"tensors":[{"name":"w","shape":[2]}]})";
  EXPECT_EQ(bytes, craft(header, {1.0F, -2.0F}));
  ASSERT_GE(bytes.size(), 16U);
  EXPECT_EQ(bytes[8], 1);  // version, least significant byte first
  EXPECT_EQ(bytes[9], 0);
  EXPECT_EQ(bytes[12], header.size());
  const std::size_t data = (16 + header.size() + 3) / 4 * 4;
  // 1.0f is 0x3F800000.
  EXPECT_EQ(bytes[data], 0x00);
  EXPECT_EQ(bytes[data + 2], 0x80);
  EXPECT_EQ(bytes[data + 3], 0x3F);
}

TEST(ModelFile, SerializeIsDeterministic) {
  EXPECT_EQ(serialize(small_model()), serialize(small_model()));
}

TEST(ModelId, IsTheSha256PrefixOfTheFile) {
  const std::string path = temp_path("model_id_test.bin");
  write_model(path, small_model());
  const std::vector<std::uint8_t> raw = file_bytes(path);
  ASSERT_FALSE(raw.empty());
  const std::string id = model_id_of_file(path);
  ASSERT_EQ(id.size(), 12U);
  EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos) << id;
  EXPECT_EQ(id, to_hex(sha256(raw)).substr(0, 12));
  EXPECT_EQ(id, model_id(serialize(small_model())));
  std::filesystem::remove(path);
}

TEST(ModelId, KnownVector) {
  const std::vector<std::uint8_t> abc = {'a', 'b', 'c'};
  EXPECT_EQ(model_id(abc), "ba7816bf8f01");
}

TEST(ModelFile, EveryTruncationFails) {
  const std::vector<std::uint8_t> bytes = serialize(small_model());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(n));
    EXPECT_THROW(parse(cut, "model.bin"), ModelFileError) << "length " << n;
  }
}

TEST(ModelFile, TruncationMessageNamesTheSizes) {
  std::vector<std::uint8_t> bytes = serialize(small_model());
  const std::size_t full = bytes.size();
  bytes.resize(full - 8);
  expect_error(bytes, "truncated: " + std::to_string(full - 8) + " bytes, the header declares " +
                          std::to_string(full));
}

TEST(ModelFile, EveryByteFlipIsDetected) {
  const std::vector<std::uint8_t> bytes = serialize(small_model());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (const std::uint8_t mask : {std::uint8_t{0x01}, std::uint8_t{0xFF}}) {
      std::vector<std::uint8_t> bad = bytes;
      bad[i] = static_cast<std::uint8_t>(bad[i] ^ mask);
      EXPECT_THROW(parse(bad, "model.bin"), ModelFileError) << "byte " << i;
    }
  }
}

TEST(ModelFile, CorruptedValueIsACrcMismatch) {
  std::vector<std::uint8_t> bytes = serialize(small_model());
  bytes[bytes.size() - 6] ^= 0x10;
  expect_error(bytes, "CRC-32 mismatch");
}

TEST(ModelFile, WrongMagic) {
  std::vector<std::uint8_t> bytes = serialize(small_model());
  bytes[0] = 'X';
  expect_error(bytes, "bad magic");
  expect_error({'P', 'K'}, "bad magic");
}

TEST(ModelFile, WrongVersion) {
  expect_error(craft(R"({"tensors":[]})", {}, 7), "format version 7 not supported (1)");
}

TEST(ModelFile, HeaderLengthBeyondTheFile) {
  std::vector<std::uint8_t> bytes = serialize(small_model());
  bytes[14] = 0x01;  // header length + 65536
  expect_error(bytes, "truncated: ");
  bytes[15] = 0xFF;  // beyond the limit
  expect_error(bytes, "exceeds the limit");
}

TEST(ModelFile, BadJson) {
  expect_error(craft(R"({"steps": ,"tensors":[]})", {}),
               "header is not valid JSON at byte 11 of the header");
  expect_error(craft(R"([1, 2])", {}), "not a JSON object");
  expect_error(craft(R"({"steps": 1})", {}), "no \"tensors\" array");
}

TEST(ModelFile, TensorDeclarationDoesNotMatchTheData) {
  expect_error(craft(R"({"tensors":[{"name":"w1","shape":[64000,64]}]})", {1.0F, 2.0F, 3.0F}),
               "tensor 'w1' shape [64000, 64] needs 16384000 bytes, 12 remain");
  expect_error(craft(R"({"tensors":[{"name":"w1","shape":[2]}]})", {1.0F, 2.0F, 3.0F}),
               "trailing bytes");
  expect_error(craft(R"({"tensors":[{"name":"w1","shape":[-2]}]})", {1.0F}),
               "is not a non-negative integer");
  expect_error(craft(R"({"tensors":[{"name":"w1","shape":[2.0]}]})", {1.0F, 2.0F}),
               "is not a non-negative integer");
  expect_error(craft(R"({"tensors":[{"shape":[1]}]})", {1.0F}), "needs a string \"name\"");
}

TEST(ModelFile, ShapeProductOverflowIsRejected) {
  expect_error(
      craft(R"({"tensors":[{"name":"w","shape":[4294967296,4294967296,4294967296]}]})", {}),
      "too large");
  expect_error(craft(R"({"tensors":[{"name":"w","shape":[4611686018427387904]}]})", {}),
               "too large");
}

TEST(ModelFile, NonFiniteValuesAreRejected) {
  const std::string header = R"({"tensors":[{"name":"w1","shape":[2]}]})";
  expect_error(craft(header, {1.0F, std::numeric_limits<float>::quiet_NaN()}),
               "tensor 'w1' value 1 is NaN");
  expect_error(craft(header, {-std::numeric_limits<float>::infinity(), 1.0F}),
               "tensor 'w1' value 0 is infinite");
  Model model = small_model();
  model.tensors[1].values[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(serialize(model), ModelFileError);
}

TEST(ModelFile, DuplicateTensorNamesAreRejected) {
  expect_error(
      craft(R"({"tensors":[{"name":"w","shape":[1]},{"name":"w","shape":[1]}]})", {1.0F, 2.0F}),
      "duplicate tensor name 'w'");
  Model model = small_model();
  model.tensors[1].name = "w1";
  EXPECT_THROW(serialize(model), ModelFileError);
}

TEST(ModelFile, NonzeroPaddingIsRejected) {
  std::vector<std::uint8_t> bytes = craft(R"({"tensors":[]})", {});  // 14-byte header: 2 pad
  ASSERT_EQ(bytes.size(), 36U);
  bytes[31] = 1;
  bytes.resize(32);
  put_u32(bytes, crc32(bytes));
  expect_error(bytes, "nonzero padding");
}

TEST(ModelFile, SerializeRejectsInvalidModels) {
  Model reserved = small_model();
  reserved.header["tensors"] = 1;
  EXPECT_THROW(serialize(reserved), ModelFileError);
  Model not_object = small_model();
  not_object.header = nlohmann::json::array();
  EXPECT_THROW(serialize(not_object), ModelFileError);
  Model wrong_count = small_model();
  wrong_count.tensors[0].values.pop_back();
  EXPECT_THROW(serialize(wrong_count), ModelFileError);
  Model unnamed = small_model();
  unnamed.tensors[0].name.clear();
  EXPECT_THROW(serialize(unnamed), ModelFileError);
}

TEST(ModelFile, WriteAndReadThroughAFile) {
  const std::string path = temp_path("model_file_test.bin");
  write_model(path, small_model());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const Model back = read_model(path);
  EXPECT_EQ(back.header, small_model().header);
  ASSERT_EQ(back.tensors.size(), 2U);
  EXPECT_EQ(back.tensors[1].values, small_model().tensors[1].values);
  std::filesystem::remove(path);
}

TEST(ModelFile, ReadingAMissingFileNamesIt) {
  const std::string path = temp_path("no_such_model.bin");
  try {
    read_model(path);
    ADD_FAILURE() << "no error";
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": cannot open"), std::string::npos) << e.what();
  }
  EXPECT_THROW(model_id_of_file(path), ModelFileError);
}

}  // namespace
}  // namespace atc::policy
