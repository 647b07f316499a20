// The strict TOML reader and the default file of a key table.
#include "atc/common/config_keys.hpp"

#include <toml++/toml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace atc::common {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kColumns = 100;

std::string range_text(double lo, double hi) {
  if (lo == -kInf && hi == kInf) return "any number";
  if (hi == kInf) return number_text(lo) + " or more";
  return number_text(lo) + " to " + number_text(hi);
}

std::string integer_range_text(std::int64_t lo, std::int64_t hi) {
  if (hi == std::numeric_limits<std::int64_t>::max() || hi == std::numeric_limits<int>::max())
    return "integer " + std::to_string(lo) + " or more";
  return "integer " + std::to_string(lo) + " to " + std::to_string(hi);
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
  if (n.is_array()) return "[...]";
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

struct TomlReader::Impl {
  toml::table root;
  std::string source;
  std::map<std::string, std::set<std::string>, std::less<>> known;
  std::map<std::string, std::size_t, std::less<>> lines;

  [[noreturn]] void fail(const toml::node& n, std::string_view table, std::string_view key,
                         const std::string& what) const {
    std::string where(table);
    if (!key.empty()) where += "." + std::string(key);
    if (!n.is_table()) where += " = " + value_text(n);
    throw ConfigError({source, static_cast<std::size_t>(n.source().begin.line), where}, what);
  }

  const toml::node* find(const KeyDoc& doc) {
    known[std::string(doc.table)].insert(std::string(doc.key));
    const toml::node* t = root.get(doc.table);
    if (t == nullptr) return nullptr;
    if (!t->is_table()) fail(*t, doc.table, "", "expected a table");
    const toml::node* n = t->as_table()->get(doc.key);
    if (n != nullptr)
      lines[std::string(doc.table) + "." + std::string(doc.key)] = n->source().begin.line;
    return n;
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

void TomlReader::finish() const {
  for (const auto& [table_key, table_node] : impl_->root) {
    const std::string table(table_key.str());
    const auto known = impl_->known.find(table);
    if (known == impl_->known.end())
      impl_->fail(table_node, table, "", table_node.is_table() ? "unknown table" : "unknown key");
    if (!table_node.is_table()) impl_->fail(table_node, table, "", "expected a table");
    for (const auto& [key, node] : *table_node.as_table())
      if (known->second.count(std::string(key.str())) == 0)
        impl_->fail(node, table, key.str(), "unknown key");
  }
}

std::optional<std::size_t> TomlReader::line_of(std::string_view full_key) const {
  const auto it = impl_->lines.find(full_key);
  if (it == impl_->lines.end()) return std::nullopt;
  return it->second;
}

const std::string& TomlReader::source() const { return impl_->source; }

DefaultFileWriter::DefaultFileWriter(std::string_view header) : out_(comment_lines(header)) {}

void DefaultFileWriter::number(const KeyDoc& doc, const double& v, double lo, double hi) {
  std::string parts(doc.unit);
  parts += (parts.empty() ? "" : ", ") + range_text(lo, hi);
  write(doc, comment_of(doc, parts), number_text(v));
}

void DefaultFileWriter::write_integer(const KeyDoc& doc, std::int64_t v, std::int64_t lo,
                                      std::int64_t hi) {
  std::string parts(doc.unit);
  parts += (parts.empty() ? "" : ", ") + integer_range_text(lo, hi);
  write(doc, comment_of(doc, parts), std::to_string(v));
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

void DefaultFileWriter::write(const KeyDoc& doc, const std::string& comment,
                              const std::string& value) {
  if (doc.table != table_) {
    table_ = doc.table;
    out_ += "\n[" + table_ + "]\n";
  }
  out_ += comment_lines(comment) + std::string(doc.key) + " = " + value + '\n';
}

}  // namespace atc::common
