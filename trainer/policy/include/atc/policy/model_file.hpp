// The policy model file: a JSON header and float32 tensors, little-endian, with a CRC-32.
//
// Layout (format version 1), all integers little-endian:
//   offset 0   8 bytes   magic "ATCDQN\0\1" (41 54 43 44 51 4E 00 01)
//   offset 8   uint32    format version, 1
//   offset 12  uint32    header length H in bytes (at most kMaxHeaderBytes)
//   offset 16  H bytes   UTF-8 JSON object: the caller's header plus "tensors":
//                        [{"name": ..., "shape": [...]}, ...] in file order
//              0-3 bytes zero padding to a multiple of 4 bytes from the start of the file
//              for each tensor in order, product(shape) float32 values (IEEE 754, row-major)
//   end - 4    uint32    CRC-32 (IEEE 802.3 / zlib) of every byte before it
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "atc/common/input_error.hpp"

namespace atc::policy {

/// The format version this code writes and the only one it reads.
inline constexpr std::uint32_t kModelFormatVersion = 1;
/// Upper bound on the JSON header's length in bytes, to reject absurd declarations early.
inline constexpr std::uint32_t kMaxHeaderBytes = 16U * 1024U * 1024U;

/// An invalid, unreadable or unwritable model file, or a model that cannot be written.
/// what() reads "file: problem", e.g. "model.bin: truncated: 1234 bytes, the header declares
/// 5678"; without a file (serialize()) it is just the problem.
class ModelFileError : public common::InputError {
 public:
  ModelFileError(const std::string& file, const std::string& problem);
};

/// One named array of float32 values, row-major; values.size() must equal the product of
/// shape (1 for an empty shape), and every value must be finite.
struct Tensor {
  std::string name;
  std::vector<std::size_t> shape;
  std::vector<float> values;
};

/// A model as stored: `header` is a JSON object chosen by the caller (encoder, action table,
/// layer sizes, training configuration and its hash, seeds, step count, git revision) and must
/// not contain the key "tensors", which the file format reserves; tensor names are unique and
/// non-empty.
// nlohmann::json's destructor may allocate (it flattens nested values), hence the NOLINT.
struct Model {  // NOLINT(bugprone-exception-escape)
  nlohmann::json header;
  std::vector<Tensor> tensors;
};

/// The bytes of the model file for `model`. Deterministic: equal models give equal bytes (the
/// header's keys are written sorted). Throws ModelFileError if the header is not an object,
/// contains "tensors" or an invalid UTF-8 string, or a tensor is invalid (empty or duplicate
/// name, values.size() not the product of shape, a NaN or infinite value). Thread-safe.
std::vector<std::uint8_t> serialize(const Model& model);

/// The model stored in `bytes`, checked completely: magic, version, lengths against the size,
/// JSON syntax, tensor declarations, CRC-32, padding, trailing bytes, finite values. Never
/// reads outside `bytes`. The returned header is the file's header without "tensors". Throws
/// ModelFileError whose message starts with `name_for_messages`; a JSON syntax error gives the
/// 1-based byte position within the header. Thread-safe.
Model parse(std::span<const std::uint8_t> bytes, const std::string& name_for_messages);

/// Writes serialize(model) to `path + ".tmp"`, then renames it to `path`, so that `path` never
/// holds a partial file. Throws ModelFileError naming `path` on an invalid model or an I/O
/// failure (the temporary file is removed). Not safe against concurrent writers of one path.
void write_model(const std::string& path, const Model& model);

/// Reads and parses the model file at `path`. Throws ModelFileError naming `path`.
Model read_model(const std::string& path);

/// The model's identity: the first 12 lowercase hex digits of the SHA-256 of the file's bytes.
/// Does not check that the bytes are a valid model file. Thread-safe.
std::string model_id(std::span<const std::uint8_t> file_bytes);

/// model_id() of the bytes of the file at `path`; throws ModelFileError if it cannot be read.
std::string model_id_of_file(const std::string& path);

}  // namespace atc::policy
