// libFuzzer target: any bytes as a pcap capture, its UDP datagrams read to the end. A crash, a
// sanitizer report or an exception other than the reader's InputError (a file that is not a
// capture) is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "atc/common/input_error.hpp"
#include "atc/surveillance/pcap_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    atc::surveillance::PcapReader capture(in, "fuzz");
    std::size_t bytes = 0;
    while (const auto d = capture.next()) bytes += d->payload.size();
    if (bytes > size) __builtin_trap();
  } catch (const atc::common::InputError&) {
  }
  return 0;
}
