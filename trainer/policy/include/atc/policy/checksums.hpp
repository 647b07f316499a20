// CRC-32 (IEEE 802.3, as in zlib) and SHA-256 (FIPS 180-4) of byte strings.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

namespace atc::policy {

/// A SHA-256 digest, most significant byte first (as printed in hex).
using Sha256Digest = std::array<std::uint8_t, 32>;

/// CRC-32 of `bytes`: reflected polynomial 0xEDB88320, initial value and final XOR 0xFFFFFFFF
/// (zlib's crc32(), the CRC of IEEE 802.3). crc32("123456789") == 0xCBF43926.
/// Pure function; safe to call from any thread.
std::uint32_t crc32(std::span<const std::uint8_t> bytes) noexcept;

/// SHA-256 of `bytes` (FIPS 180-4). Pure function; safe to call from any thread.
Sha256Digest sha256(std::span<const std::uint8_t> bytes) noexcept;

/// `bytes` as lowercase hexadecimal, two digits per byte, in order.
std::string to_hex(std::span<const std::uint8_t> bytes);

}  // namespace atc::policy
