// The strict TOML reader and the default file of a key table.
#include "atc/common/config_keys.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

namespace atc::common {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kColumns = 100;

std::string range_text(double lo, double hi) {
  if (lo == -kInf && hi == kInf) return "any number";
  if (hi == kInf) return number_text(lo) + " or more";
  return number_text(lo) + " to " + number_text(hi);
}

// "1 or more", "1 to 8".
std::string integer_range_text(std::int64_t lo, std::int64_t hi) {
  if (hi == std::numeric_limits<std::int64_t>::max() || hi == std::numeric_limits<int>::max())
    return std::to_string(lo) + " or more";
  return std::to_string(lo) + " to " + std::to_string(hi);
}

// "a", "b" or "c".
std::string names_text(const std::vector<std::string_view>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += '"' + std::string(names[i]) + '"';
  }
  return text;
}

// The value of a node as it appears in an error message.
std::string value_text(const toml::node& n) {
  if (const auto s = n.value_exact<std::string>()) return '"' + *s + '"';
  if (const auto i = n.value_exact<std::int64_t>()) return std::to_string(*i);
  if (const auto d = n.value_exact<double>()) return number_text(*d);
  if (const auto b = n.value_exact<bool>()) return *b ? "true" : "false";
  if (const toml::array* a = n.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < a->size(); ++i)
      text += (i == 0 ? "" : ", ") + value_text(*a->get(i));
    return text + ']';
  }
  if (n.is_table()) return "{...}";
  return "a date or time";
}

std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

// `text` as # lines of at most kColumns characters, broken between words.
std::string comment_lines(std::string_view text) {
  std::string out, line = "#";
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t end = text.find(' ', i);
    const std::string_view word = text.substr(i, end == std::string_view::npos ? end : end - i);
    if (line.size() > 1 && line.size() + 1 + word.size() > kColumns) {
      out += line + '\n';
      line = "#";
    }
    line += ' ';
    line += word;
    if (end == std::string_view::npos) break;
    i = end + 1;
  }
  if (line.size() > 1) out += line + '\n';
  return out;
}

// "<what>; <parts>; <more>." with the parts not given left out.
std::string comment_of(const KeyDoc& doc, const std::string& parts) {
  std::string text(doc.what);
  if (!parts.empty()) text += "; " + parts;
  if (!doc.more.empty()) text += "; " + std::string(doc.more);
  return text + '.';
}

}  // namespace

std::string one_of(const std::vector<std::string_view>& names) {
  std::string text = "must be one of ";
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : ", ") + std::string(names[i]);
  return text;
}

std::string number_text(double v) {
  if (v == kInf) return "inf";
  if (v == -kInf) return "-inf";
  if (std::floor(v) == v && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return {buffer.data(), result.ptr};
}

std::string read_config_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError(path + ": not a readable configuration file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read the configuration file");
  return text.str();
}

struct TomlReader::Impl {
  toml::table root;
  std::string source;
  /// The keys asked for, by table ("learner", "learner.prioritized_replay"); a nested table's
  /// parents are known tables too.
  std::map<std::string, std::set<std::string>, std::less<>> known;
  std::map<std::string, std::size_t, std::less<>> lines;
  /// The arrays of tables asked for ("source", "source[0].sensor").
  std::set<std::string, std::less<>> arrays;

  /// A table, or an array of tables: named, never shown as a value.
  static bool is_tables(const toml::node& n) {
    return n.is_table() || (n.is_array() && n.as_array()->is_array_of_tables());
  }

  [[noreturn]] void fail(const toml::node& n, std::string_view table, std::string_view key,
                         const std::string& what) const {
    std::string where(table);
    if (!key.empty()) where += "." + std::string(key);
    if (!is_tables(n)) where += " = " + value_text(n);
    throw ConfigError({source, static_cast<std::size_t>(n.source().begin.line), where}, what);
  }

  const toml::node* find(const KeyDoc& doc) {
    const std::string table(doc.table);
    known[table].insert(std::string(doc.key));
    for (std::size_t dot = table.find('.'); dot != std::string::npos;
         dot = table.find('.', dot + 1))
      known[table.substr(0, dot)];
    const toml::node* t = root.at_path(table).node();
    if (t == nullptr) return nullptr;
    if (!t->is_table()) fail(*t, table, "", "expected a table");
    const toml::node* n = t->as_table()->get(doc.key);
    if (n != nullptr) lines[table + "." + std::string(doc.key)] = n->source().begin.line;
    return n;
  }

  // Refuses the first table or key under `table` (path `path`, "" for the root) not asked for.
  void check_known(const toml::table& table, const std::string& path) const {
    const auto keys = known.find(path);
    for (const auto& [key_name, node] : table) {
      const std::string key(key_name.str());
      const std::string full = path.empty() ? key : path + "." + key;
      if (arrays.contains(full)) {
        const toml::array& tables = *node.as_array();
        for (std::size_t i = 0; i < tables.size(); ++i)
          check_known(*tables[i].as_table(), full + "[" + std::to_string(i) + "]");
      } else if (known.contains(full)) {
        if (!node.is_table()) fail(node, full, "", "expected a table");
        check_known(*node.as_table(), full);
      } else if (path.empty()) {
        fail(node, key, "", is_tables(node) ? "unknown table" : "unknown key");
      } else if (keys == known.end() || !keys->second.contains(key)) {
        fail(node, path, key, is_tables(node) ? "unknown table" : "unknown key");
      }
    }
  }
};

TomlReader::TomlReader(std::string_view text, std::string source)
    : impl_(std::make_unique<Impl>()) {
  impl_->source = std::move(source);
  try {
    impl_->root = toml::parse(text, impl_->source);
  } catch (const toml::parse_error& e) {
    throw ConfigError({impl_->source, static_cast<std::size_t>(e.source().begin.line), ""},
                      std::string(e.description()));
  }
}

TomlReader::~TomlReader() = default;

void TomlReader::number(const KeyDoc& doc, double& out, double lo, double hi) {
  const toml::node* n = impl_->find(doc);
  if (n == nullptr) return;
  if (!n->is_floating_point() && !n->is_integer())
    impl_->fail(*n, doc.table, doc.key, "expected a number");
  const double v = n->value<double>().value_or(0.0);
  if (!std::isfinite(v) || v < lo || v > hi)
    impl_->fail(*n, doc.table, doc.key, "must be " + range_text(lo, hi));
  out = v;
}

std::optional<std::int64_t> TomlReader::integer_value(const KeyDoc& doc, std::int64_t lo,
                                                      std::int64_t hi) {
  const toml::node* n = impl_->find(doc);
  if (n == nullptr) return std::nullopt;
  if (!n->is_integer()) impl_->fail(*n, doc.table, doc.key, "expected an integer");
  const std::int64_t v = n->value_exact<std::int64_t>().value_or(0);
  if (v < lo || v > hi)
    impl_->fail(*n, doc.table, doc.key,
                "must be " + range_text(static_cast<double>(lo), static_cast<double>(hi)));
  return v;
}

void TomlReader::text(const KeyDoc& doc, std::string& out, std::size_t max_chars,
                      bool may_be_empty) {
  const toml::node* n = impl_->find(doc);
  if (n == nullptr) return;
  if (!n->is_string()) impl_->fail(*n, doc.table, doc.key, "expected a string");
  std::string v = n->value_exact<std::string>().value_or("");
  if (v.empty() && !may_be_empty) impl_->fail(*n, doc.table, doc.key, "must not be empty");
  if (v.size() > max_chars)
    impl_->fail(*n, doc.table, doc.key,
                "must be at most " + std::to_string(max_chars) + " characters");
  out = std::move(v);
}

std::optional<std::size_t> TomlReader::choice_index(const KeyDoc& doc,
                                                    const std::vector<std::string_view>& names) {
  const toml::node* n = impl_->find(doc);
  if (n == nullptr) return std::nullopt;
  if (!n->is_string()) impl_->fail(*n, doc.table, doc.key, "expected a string");
  const std::string v = n->value_exact<std::string>().value_or("");
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == v) return i;
  impl_->fail(*n, doc.table, doc.key, one_of(names));
}

std::optional<std::vector<std::int64_t>> TomlReader::integers_value(const KeyDoc& doc,
                                                                    std::int64_t lo,
                                                                    std::int64_t hi,
                                                                    std::size_t count) {
  const toml::node* n = impl_->find(doc);
  if (n == nullptr) return std::nullopt;
  const toml::array* a = n->as_array();
  const bool integers = a != nullptr && std::all_of(a->begin(), a->end(), [](const toml::node& e) {
                          return e.is_integer();
                        });
  if (!integers) impl_->fail(*n, doc.table, doc.key, "expected an array of integers");
  if (count != 0 && a->size() != count)
    impl_->fail(*n, doc.table, doc.key, "must hold " + std::to_string(count) + " integers");
  std::vector<std::int64_t> values;
  for (const toml::node& e : *a) {
    const std::int64_t v = e.value_exact<std::int64_t>().value_or(0);
    if (v < lo || v > hi)
      impl_->fail(
          *n, doc.table, doc.key,
          "every value must be " + range_text(static_cast<double>(lo), static_cast<double>(hi)));
    values.push_back(v);
  }
  return values;
}

void TomlReader::boolean(const KeyDoc& doc, bool& out) {
  const toml::node* n = impl_->find(doc);
  if (n == nullptr) return;
  if (!n->is_boolean()) impl_->fail(*n, doc.table, doc.key, "expected true or false");
  out = n->value_exact<bool>().value_or(false);
}

std::size_t TomlReader::table_count(std::string_view path) {
  const std::string full(path);
  const std::size_t dot = full.rfind('.');
  const std::string parent = dot == std::string::npos ? "" : full.substr(0, dot);
  const std::string name = dot == std::string::npos ? full : full.substr(dot + 1);
  Impl& r = *impl_;
  r.arrays.insert(full);
  if (!parent.empty()) {
    r.known[parent].insert(name);
    for (std::size_t d = parent.find('.'); d != std::string::npos; d = parent.find('.', d + 1))
      r.known[parent.substr(0, d)];
  }
  const toml::node* n = r.root.at_path(full).node();
  if (n == nullptr) return 0;
  const toml::array* a = n->as_array();
  if (a == nullptr || !a->is_array_of_tables())
    r.fail(*n, full, "", "expected an array of tables ([[" + full + "]])");
  for (std::size_t i = 0; i < a->size(); ++i) r.known[full + "[" + std::to_string(i) + "]"];
  return a->size();
}

void TomlReader::finish() const { impl_->check_known(impl_->root, ""); }

std::optional<std::size_t> TomlReader::line_of(std::string_view full_key) const {
  const auto it = impl_->lines.find(full_key);
  if (it == impl_->lines.end()) return std::nullopt;
  return it->second;
}

const std::string& TomlReader::source() const { return impl_->source; }

ConfigError TomlReader::rule_error(std::initializer_list<std::string_view> keys,
                                   const std::string& problem) const {
  for (const std::string_view key : keys)
    if (const std::optional<std::size_t> line = line_of(key))
      return ConfigError({impl_->source, *line, ""}, problem);
  return ConfigError({impl_->source, 0, ""}, problem);
}

nlohmann::json& JsonWriter::at(const KeyDoc& doc) {
  nlohmann::json* table = &json_;
  std::string_view rest = doc.table;
  for (std::size_t dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
    table = &(*table)[std::string(rest.substr(0, dot))];
    rest.remove_prefix(dot + 1);
  }
  return (*table)[std::string(rest)][std::string(doc.key)];
}

DefaultFileWriter::DefaultFileWriter(std::string_view header) : out_(comment_lines(header)) {}

void DefaultFileWriter::number(const KeyDoc& doc, const double& v, double lo, double hi) {
  std::string parts(doc.unit);
  parts += (parts.empty() ? "" : ", ") + range_text(lo, hi);
  write(doc, comment_of(doc, parts), number_text(v));
}

void DefaultFileWriter::write_integer(const KeyDoc& doc, std::int64_t v, std::int64_t lo,
                                      std::int64_t hi) {
  std::string parts(doc.unit);
  parts += (parts.empty() ? "" : ", ") + ("integer " + integer_range_text(lo, hi));
  write(doc, comment_of(doc, parts), std::to_string(v));
}

void DefaultFileWriter::write_integers(const KeyDoc& doc, const std::vector<std::int64_t>& v,
                                       std::int64_t lo, std::int64_t hi, std::size_t count) {
  std::string parts(doc.unit);
  parts += (parts.empty() ? "" : ", ") + (count == 0 ? "" : std::to_string(count) + " ") +
           "integers, each " + integer_range_text(lo, hi);
  std::string value = "[";
  for (std::size_t i = 0; i < v.size(); ++i) value += (i == 0 ? "" : ", ") + std::to_string(v[i]);
  write(doc, comment_of(doc, parts), value + ']');
}

void DefaultFileWriter::boolean(const KeyDoc& doc, const bool& v) {
  write(doc, comment_of(doc, "true or false"), v ? "true" : "false");
}

void DefaultFileWriter::text(const KeyDoc& doc, const std::string& v, std::size_t max_chars,
                             bool may_be_empty) {
  std::string parts = may_be_empty ? "" : "not empty";
  if (max_chars != std::numeric_limits<std::size_t>::max())
    parts += (parts.empty() ? "" : ", ") + ("at most " + std::to_string(max_chars) + " characters");
  write(doc, comment_of(doc, parts), toml_string(v));
}

void DefaultFileWriter::write_choice(const KeyDoc& doc, std::string_view v,
                                     const std::vector<std::string_view>& names) {
  std::string text = std::string(doc.what) + ": " + names_text(names);
  if (!doc.more.empty()) text += "; " + std::string(doc.more);
  write(doc, text + '.', toml_string(v));
}

void DefaultFileWriter::begin_example(std::string_view array, std::string_view what) {
  example_ = array;
  table_.clear();
  out_ += "\n" + comment_lines(what);
}

void DefaultFileWriter::write(const KeyDoc& doc, const std::string& comment,
                              const std::string& value) {
  const bool example =
      !example_.empty() && (doc.table == example_ || doc.table.starts_with(example_ + "."));
  if (doc.table != table_) {
    table_ = doc.table;
    // The example's array is "[[source]]"; a table under it, "[source.editions]".
    const bool array = example && doc.table == example_;
    out_ += example ? (array ? "\n# [[" + table_ + "]]\n" : "\n# [" + table_ + "]\n")
                    : "\n[" + table_ + "]\n";
  }
  out_ +=
      comment_lines(comment) + (example ? "# " : "") + std::string(doc.key) + " = " + value + '\n';
}

}  // namespace atc::common
