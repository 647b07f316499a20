// Writing and checked reading of the policy model file (layout in model_file.hpp).
#include "atc/policy/model_file.hpp"

#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <string_view>
#include <system_error>

#include "atc/policy/checksums.hpp"

namespace atc::policy {
namespace {

constexpr std::array<std::uint8_t, 8> kMagic = {'A', 'T', 'C', 'D', 'Q', 'N', 0, 1};
constexpr std::size_t kPreambleBytes = 16;  // magic, version, header length
constexpr std::size_t kCrcBytes = 4;
constexpr char kTensorsKey[] = "tensors";

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string text = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    text += (i == 0 ? "" : ", ") + std::to_string(shape[i]);
  }
  return text + "]";
}

// Product of `shape`, or nothing if it overflows std::size_t.
std::optional<std::size_t> element_count(const std::vector<std::size_t>& shape) {
  std::size_t count = 1;
  for (const std::size_t dim : shape) {
    if (dim != 0 && count > std::numeric_limits<std::size_t>::max() / dim) {
      return std::nullopt;
    }
    count *= dim;
  }
  return count;
}

std::size_t padded_to_4(std::size_t offset) { return (offset + 3U) & ~std::size_t{3}; }

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) {
    out.push_back(static_cast<std::uint8_t>(value >> shift));
  }
}

// The caller guarantees that 4 bytes at `offset` lie inside `bytes`.
std::uint32_t get_u32(std::span<const std::uint8_t> bytes, std::size_t offset) {
  return std::uint32_t{bytes[offset]} | (std::uint32_t{bytes[offset + 1]} << 8) |
         (std::uint32_t{bytes[offset + 2]} << 16) | (std::uint32_t{bytes[offset + 3]} << 24);
}

// Throws unless `value` is finite; `index` is the position in the tensor's values.
void check_finite(const std::string& file, const std::string& tensor, std::size_t index,
                  float value) {
  if (!std::isfinite(value)) {
    throw ModelFileError(file, "tensor '" + tensor + "' value " + std::to_string(index) + " is " +
                                   (std::isnan(value) ? "NaN" : "infinite"));
  }
}

std::vector<std::uint8_t> serialize_named(const Model& model, const std::string& file) {
  if (!model.header.is_object()) {
    throw ModelFileError(file, "the header must be a JSON object");
  }
  if (model.header.contains(kTensorsKey)) {
    throw ModelFileError(file, "the header must not contain the reserved key \"tensors\"");
  }
  nlohmann::json header = model.header;
  nlohmann::json declarations = nlohmann::json::array();
  std::set<std::string_view> names;
  for (const Tensor& tensor : model.tensors) {
    if (tensor.name.empty()) {
      throw ModelFileError(file, "a tensor has an empty name");
    }
    if (!names.insert(tensor.name).second) {
      throw ModelFileError(file, "duplicate tensor name '" + tensor.name + "'");
    }
    const std::optional<std::size_t> count = element_count(tensor.shape);
    if (!count || *count != tensor.values.size()) {
      throw ModelFileError(file, "tensor '" + tensor.name + "' shape " + shape_text(tensor.shape) +
                                     " does not match its " + std::to_string(tensor.values.size()) +
                                     " values");
    }
    for (std::size_t i = 0; i < tensor.values.size(); ++i) {
      check_finite(file, tensor.name, i, tensor.values[i]);
    }
    declarations.push_back({{"name", tensor.name}, {"shape", tensor.shape}});
  }
  header[kTensorsKey] = std::move(declarations);
  std::string header_text;
  try {
    header_text = header.dump();
  } catch (const nlohmann::json::exception& e) {
    throw ModelFileError(file, std::string("the header cannot be written as JSON: ") + e.what());
  }
  if (header_text.size() > kMaxHeaderBytes) {
    throw ModelFileError(file, "the header is " + std::to_string(header_text.size()) +
                                   " bytes, more than " + std::to_string(kMaxHeaderBytes));
  }

  std::vector<std::uint8_t> out(kMagic.begin(), kMagic.end());
  put_u32(out, kModelFormatVersion);
  put_u32(out, static_cast<std::uint32_t>(header_text.size()));
  out.insert(out.end(), header_text.begin(), header_text.end());
  out.resize(padded_to_4(out.size()), 0);
  for (const Tensor& tensor : model.tensors) {
    for (const float value : tensor.values) {
      put_u32(out, std::bit_cast<std::uint32_t>(value));
    }
  }
  put_u32(out, crc32(out));
  return out;
}

// The tensor declarations of the file's header, checked; removes "tensors" from `header`.
std::vector<Tensor> take_declarations(nlohmann::json& header, const std::string& file) {
  if (!header.contains(kTensorsKey) || !header.at(kTensorsKey).is_array()) {
    throw ModelFileError(file, "the header has no \"tensors\" array");
  }
  const nlohmann::json declarations = std::move(header.at(kTensorsKey));
  header.erase(kTensorsKey);
  std::vector<Tensor> tensors;
  std::set<std::string> names;
  for (const nlohmann::json& entry : declarations) {
    const std::string where = "tensors[" + std::to_string(tensors.size()) + "]";
    if (!entry.is_object() || !entry.contains("name") || !entry.at("name").is_string() ||
        !entry.contains("shape") || !entry.at("shape").is_array()) {
      throw ModelFileError(file, where + R"(: needs a string "name" and an array "shape")");
    }
    Tensor tensor;
    tensor.name = entry.at("name").get<std::string>();
    if (tensor.name.empty()) {
      throw ModelFileError(file, where + ": empty name");
    }
    if (!names.insert(tensor.name).second) {
      throw ModelFileError(file, where + ": duplicate tensor name '" + tensor.name + "'");
    }
    for (const nlohmann::json& dim : entry.at("shape")) {
      if (!dim.is_number_unsigned() ||
          dim.get<std::uint64_t>() > std::numeric_limits<std::size_t>::max()) {
        throw ModelFileError(file, where + " ('" + tensor.name + "'): shape " + dim.dump() +
                                       " is not a non-negative integer");
      }
      tensor.shape.push_back(static_cast<std::size_t>(dim.get<std::uint64_t>()));
    }
    tensors.push_back(std::move(tensor));
  }
  return tensors;
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ModelFileError(path, std::string("cannot open: ") + std::strerror(errno));
  }
  std::vector<std::uint8_t> bytes;
  std::array<char, 65536> buffer{};
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    const auto* first = reinterpret_cast<const std::uint8_t*>(buffer.data());
    bytes.insert(bytes.end(), first, first + got);
  }
  if (in.bad()) {
    throw ModelFileError(path, "read error");
  }
  return bytes;
}

}  // namespace

ModelFileError::ModelFileError(const std::string& file, const std::string& problem)
    : common::InputError(common::InputLocation{file, 0, ""}, problem) {}

std::vector<std::uint8_t> serialize(const Model& model) { return serialize_named(model, ""); }

Model parse(std::span<const std::uint8_t> bytes, const std::string& name_for_messages) {
  const std::string& file = name_for_messages;
  const std::size_t size = bytes.size();
  const std::string size_text = std::to_string(size) + " bytes";
  for (std::size_t i = 0; i < kMagic.size() && i < size; ++i) {
    if (bytes[i] != kMagic[i]) {
      throw ModelFileError(file, "bad magic (not an ATC model file)");
    }
  }
  if (size < kPreambleBytes + kCrcBytes) {
    throw ModelFileError(file, "truncated: " + size_text + ", the format needs at least " +
                                   std::to_string(kPreambleBytes + kCrcBytes));
  }
  const std::uint32_t version = get_u32(bytes, 8);
  if (version != kModelFormatVersion) {
    throw ModelFileError(file, "format version " + std::to_string(version) + " not supported (" +
                                   std::to_string(kModelFormatVersion) + ")");
  }
  const std::uint32_t header_length = get_u32(bytes, 12);
  if (header_length > kMaxHeaderBytes) {
    throw ModelFileError(file, "header length " + std::to_string(header_length) +
                                   " exceeds the limit " + std::to_string(kMaxHeaderBytes));
  }
  const std::size_t header_end = kPreambleBytes + header_length;
  const std::size_t data_begin = padded_to_4(header_end);
  if (size < data_begin + kCrcBytes) {
    throw ModelFileError(file, "truncated: " + size_text + ", the header length " +
                                   std::to_string(header_length) + " needs at least " +
                                   std::to_string(data_begin + kCrcBytes));
  }

  Model model;
  try {
    model.header = nlohmann::json::parse(bytes.begin() + kPreambleBytes,
                                         bytes.begin() + static_cast<std::ptrdiff_t>(header_end));
  } catch (const nlohmann::json::parse_error& e) {
    throw ModelFileError(file, "header is not valid JSON at byte " + std::to_string(e.byte) +
                                   " of the header: " + e.what());
  }
  if (!model.header.is_object()) {
    throw ModelFileError(file, "the header is not a JSON object");
  }
  model.tensors = take_declarations(model.header, file);

  // Sizes of the tensors, with the first one that does not fit before the CRC.
  std::size_t expected = data_begin;
  std::string first_short;
  for (const Tensor& tensor : model.tensors) {
    const std::optional<std::size_t> count = element_count(tensor.shape);
    if (!count || *count > (std::numeric_limits<std::size_t>::max() - expected - kCrcBytes) / 4) {
      throw ModelFileError(
          file, "tensor '" + tensor.name + "' shape " + shape_text(tensor.shape) + " is too large");
    }
    const std::size_t need = 4 * *count;
    const std::size_t remain = size - kCrcBytes > expected ? size - kCrcBytes - expected : 0;
    if (first_short.empty() && need > remain) {
      first_short = "tensor '" + tensor.name + "' shape " + shape_text(tensor.shape) + " needs " +
                    std::to_string(need) + " bytes, " + std::to_string(remain) + " remain";
    }
    expected += need;
  }
  expected += kCrcBytes;
  if (size < expected) {
    throw ModelFileError(file, "truncated: " + size_text + ", the header declares " +
                                   std::to_string(expected) + " (" + first_short + ")");
  }
  if (size > expected) {
    throw ModelFileError(
        file, "trailing bytes: " + size_text + ", the header declares " + std::to_string(expected));
  }
  const std::uint32_t stored_crc = get_u32(bytes, size - kCrcBytes);
  const std::uint32_t actual_crc = crc32(bytes.first(size - kCrcBytes));
  if (stored_crc != actual_crc) {
    throw ModelFileError(file, "CRC-32 mismatch (the file is corrupted)");
  }
  for (std::size_t offset = header_end; offset < data_begin; ++offset) {
    if (bytes[offset] != 0) {
      throw ModelFileError(file, "nonzero padding after the header");
    }
  }

  std::size_t offset = data_begin;
  for (Tensor& tensor : model.tensors) {
    const std::size_t count = *element_count(tensor.shape);
    tensor.values.resize(count);
    for (std::size_t i = 0; i < count; ++i, offset += 4) {
      tensor.values[i] = std::bit_cast<float>(get_u32(bytes, offset));
      check_finite(file, tensor.name, i, tensor.values[i]);
    }
  }
  return model;
}

void write_model(const std::string& path, const Model& model) {
  const std::vector<std::uint8_t> bytes = serialize_named(model, path);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw ModelFileError(path, "cannot create " + tmp + ": " + std::strerror(errno));
    }
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw ModelFileError(path, "cannot write " + tmp);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw ModelFileError(path, "cannot rename " + tmp + ": " + ec.message());
  }
}

Model read_model(const std::string& path) { return parse(read_bytes(path), path); }

std::string model_id(std::span<const std::uint8_t> file_bytes) {
  return to_hex(sha256(file_bytes)).substr(0, 12);
}

std::string model_id_of_file(const std::string& path) { return model_id(read_bytes(path)); }

}  // namespace atc::policy
