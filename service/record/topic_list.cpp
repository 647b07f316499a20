// Topic lists on the command line.
#include "topic_list.hpp"

#include <algorithm>
#include <string_view>

#include "atc/common/input_error.hpp"

namespace atc::service::record {

std::vector<dds::Topic> parse_topic_list(const std::string& list) {
  std::vector<dds::Topic> named;
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    const std::string name = list.substr(at, comma - at);
    const std::optional<dds::Topic> t = dds::topic_from_name(name);
    if (!t) {
      throw common::UsageError("--topics: \"" + name +
                               "\" is not a topic (known: " + dds::known_topic_names() + ")");
    }
    named.push_back(*t);
    at = comma + 1;
  }
  std::vector<dds::Topic> out;
  for (const dds::Topic t : dds::kAllTopics)
    if (std::find(named.begin(), named.end(), t) != named.end()) out.push_back(t);
  return out;
}

}  // namespace atc::service::record
