// libFuzzer target: any bytes as an ASTERIX datagram, read block by block and record by record
// with every edition known for the block's category, each record's fields and target report
// taken. A crash or a sanitizer report (a read past the end above all) is a finding; the first
// byte picks the edition so that every table is reached.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "atc/surveillance/asterix_record.hpp"
#include "atc/surveillance/asterix_report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace atc::surveillance::asterix;
  if (size == 0) return 0;
  const std::uint8_t pick = data[0];
  BlockReader blocks(std::span<const std::uint8_t>(data + 1, size - 1));
  while (const auto block = blocks.next()) {
    const std::vector<std::string> editions = known_editions(block->category);
    if (editions.empty()) continue;
    const auto edition = find_edition(block->category, editions[pick % editions.size()]);
    std::size_t at = 0;
    while (at < block->records.size()) {
      Record r;
      if (read_record(*edition, block->records, at, r) != Malformed::kNone) break;
      for (std::size_t f = 0; f < kFieldKinds; ++f) {
        (void)r.number(static_cast<Field>(f));
        (void)r.text(static_cast<Field>(f));
      }
      (void)target_report(r);
    }
  }
  return 0;
}
