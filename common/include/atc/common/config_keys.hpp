// A configuration declared once, key by key. The configuration's key table is a function that
// walks its keys with a visitor, `keys(visitor, config)`, calling for each key
// visitor.number(doc, field, lo, hi), .integer(...), .integers(...), .boolean(...), .text(...)
// or .choice(...). The strict TOML reader, the configuration's JSON and the commented default
// file are three visitors of that one table: a key's name, type, range, unit and comment are
// written once. A table may be nested ("learner.prioritized_replay").
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "atc/common/input_error.hpp"
#include "atc/common/named.hpp"

namespace atc::common {

/// One key as the default file documents it. Its comment reads "<what>; <unit>, <range>; <more>."
/// (a number), "<what>; <range>; <more>." (a string), "<what>: <names>; <more>." (a choice),
/// each part only where given.
struct KeyDoc {
  std::string_view table;
  std::string_view key;
  std::string_view what;       ///< what it sets, without the final full stop
  std::string_view unit = {};  ///< "data seconds", "metres"; a number's
  std::string_view more = {};  ///< what else bounds it, or what a special value means
};

/// "must be one of a, b, c": what a choice's error says.
std::string one_of(const std::vector<std::string_view>& names);

/// The same for an enumeration's names.
template <class E>
std::string one_of(std::span<const Named<E>> names) {
  std::vector<std::string_view> all;
  for (const Named<E>& n : names) all.push_back(n.name);
  return one_of(all);
}

/// A number as people write it: whole numbers without exponent or decimals, others shortest;
/// "inf" for infinity.
std::string number_text(double v);

/// The text of the configuration file `path`. Throws ConfigError "PATH: not a readable
/// configuration file" (absent, or not a regular file) or "PATH: cannot open (read) the
/// configuration file".
std::string read_config_file(const std::string& path);

/// Reads a TOML document strictly: every key a visit asks for, with its type and range; finish()
/// refuses any table or key no visit asked for. Errors are ConfigError naming the file, the line
/// and the key.
class TomlReader {
 public:
  /// Parses `text`, named `source` in errors (ConfigError on a syntax error).
  TomlReader(std::string_view text, std::string source);
  ~TomlReader();
  TomlReader(const TomlReader&) = delete;
  TomlReader& operator=(const TomlReader&) = delete;

  void number(const KeyDoc& doc, double& out, double lo, double hi);
  template <class T>
  void integer(const KeyDoc& doc, T& out, std::int64_t lo, std::int64_t hi) {
    if (const std::optional<std::int64_t> v = integer_value(doc, lo, hi)) out = static_cast<T>(*v);
  }
  /// An array of integers, each in [lo, hi]; exactly `count` of them unless `count` is 0.
  template <class T>
  void integers(const KeyDoc& doc, std::vector<T>& out, std::int64_t lo, std::int64_t hi,
                std::size_t count = 0) {
    if (const std::optional<std::vector<std::int64_t>> v = integers_value(doc, lo, hi, count))
      out.assign(v->begin(), v->end());
  }
  void boolean(const KeyDoc& doc, bool& out);
  /// A string of at most `max_chars` characters, not empty unless `may_be_empty`.
  void text(const KeyDoc& doc, std::string& out, std::size_t max_chars, bool may_be_empty);
  template <class E>
  void choice(const KeyDoc& doc, E& out, std::span<const Named<E>> names) {
    std::vector<std::string_view> all;
    for (const Named<E>& n : names) all.push_back(n.name);
    if (const std::optional<std::size_t> i = choice_index(doc, all)) out = names[*i].value;
  }

  /// The number of tables in the array of tables `path` ("source", "source[0].sensor"), 0 if
  /// the document has none; their keys are read with table "source[0]", "source[1]", ...
  /// Throws ConfigError if `path` is there but not an array of tables.
  std::size_t table_count(std::string_view path);

  /// Refuses the first table or key of the document that no visit asked for.
  void finish() const;
  /// The line of `full_key` ("advice.k") if the document sets it.
  std::optional<std::size_t> line_of(std::string_view full_key) const;
  const std::string& source() const;
  /// A rule between keys broken: "source:line: problem", the line of the first of `keys` the
  /// document sets (none if it sets none of them).
  ConfigError rule_error(std::initializer_list<std::string_view> keys,
                         const std::string& problem) const;

 private:
  struct Impl;
  std::optional<std::int64_t> integer_value(const KeyDoc& doc, std::int64_t lo, std::int64_t hi);
  std::optional<std::vector<std::int64_t>> integers_value(const KeyDoc& doc, std::int64_t lo,
                                                          std::int64_t hi, std::size_t count);
  std::optional<std::size_t> choice_index(const KeyDoc& doc,
                                          const std::vector<std::string_view>& names);
  std::unique_ptr<Impl> impl_;
};

/// The configuration as JSON: {"table": {"key": value}} (a nested table nested), choices by name.
class JsonWriter {
 public:
  void number(const KeyDoc& doc, const double& v, double, double) { at(doc) = v; }
  template <class T>
  void integer(const KeyDoc& doc, const T& v, std::int64_t, std::int64_t) {
    at(doc) = v;
  }
  template <class T>
  void integers(const KeyDoc& doc, const std::vector<T>& v, std::int64_t, std::int64_t,
                std::size_t = 0) {
    at(doc) = v;
  }
  void boolean(const KeyDoc& doc, const bool& v) { at(doc) = v; }
  void text(const KeyDoc& doc, const std::string& v, std::size_t, bool) { at(doc) = v; }
  template <class E>
  void choice(const KeyDoc& doc, const E& v, std::span<const Named<E>> names) {
    at(doc) = name_of(names, v);
  }
  nlohmann::json& json() { return json_; }

 private:
  nlohmann::json& at(const KeyDoc& doc);
  nlohmann::json json_ = nlohmann::json::object();
};

/// The commented default file: `header` (as # lines), then each table and each key with its
/// comment and value, lines wrapped at 100 columns.
class DefaultFileWriter {
 public:
  explicit DefaultFileWriter(std::string_view header);

  void number(const KeyDoc& doc, const double& v, double lo, double hi);
  template <class T>
  void integer(const KeyDoc& doc, const T& v, std::int64_t lo, std::int64_t hi) {
    write_integer(doc, static_cast<std::int64_t>(v), lo, hi);
  }
  template <class T>
  void integers(const KeyDoc& doc, const std::vector<T>& v, std::int64_t lo, std::int64_t hi,
                std::size_t count = 0) {
    write_integers(doc, std::vector<std::int64_t>(v.begin(), v.end()), lo, hi, count);
  }
  void boolean(const KeyDoc& doc, const bool& v);
  void text(const KeyDoc& doc, const std::string& v, std::size_t max_chars, bool may_be_empty);
  template <class E>
  void choice(const KeyDoc& doc, const E& v, std::span<const Named<E>> names) {
    std::vector<std::string_view> all;
    for (const Named<E>& n : names) all.push_back(n.name);
    write_choice(doc, name_of(names, v), all);
  }
  /// From here on, the keys of tables `array` and under it ("source", "source.sensor") are an
  /// example of one table of an array of tables: written commented out under "# [[source]]",
  /// after `what` as a comment.
  void begin_example(std::string_view array, std::string_view what);
  const std::string& text() const { return out_; }

 private:
  void write_integer(const KeyDoc& doc, std::int64_t v, std::int64_t lo, std::int64_t hi);
  void write_integers(const KeyDoc& doc, const std::vector<std::int64_t>& v, std::int64_t lo,
                      std::int64_t hi, std::size_t count);
  void write_choice(const KeyDoc& doc, std::string_view v,
                    const std::vector<std::string_view>& names);
  void write(const KeyDoc& doc, const std::string& comment, const std::string& value);
  std::string out_;
  std::string table_;
  std::string example_;  ///< the array of tables being written as an example, if any
};

}  // namespace atc::common
