#pragma once
// The case-file side of solver/keys.hpp: Reader visits a struct's keys() on one TOML table of a
// case file, reads and validates each key the struct declares (type, range, name, the struct's
// checks) and records its resolved value; every problem is an Error "FILE:LINE: key 'a.b': ...".
// A key the file gives and no declaration reads is reported by check_unknown.
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <toml.hpp>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "solver/choices.hpp"
#include "solver/error.hpp"
#include "solver/keys.hpp"
#include "solver/names.hpp"
#include "solver/scene.hpp"

namespace hydro::verification {

using Value = toml::value;

/// "FILE:LINE" of a value, or "--set" for command-line overrides.
std::string where(const Value& v, const std::string& file);
using keys::number_text;
/// A value as inline TOML text.
std::string text_of(const Value& v);
std::string type_name(const Value& v);

/// What the tables of one file share.
struct ReadContext {
  std::string file;
  std::set<const Value*> used;                                ///< every value a declaration read
  std::vector<std::pair<std::string, std::string>> resolved;  ///< `key = value`, reading order
  const Scene* scene = nullptr;                               ///< the scene as read so far
  std::deque<Value> empty;  ///< empty tables standing for absent optional ones
};

/// Throws the Error for the first key of `table` (below `path`) that no declaration read:
/// "unknown key", or "not used by this case" for a key that `documented` knows elsewhere.
void check_unknown(const ReadContext& ctx, const Value& table, const std::string& path,
                   const std::set<std::string>& documented);

/// The dotted path of a key with array indices dropped and the names of a [sweep] or [quick]
/// method table replaced by METHOD: the form of the key table's entries.
std::string pattern_of(const std::string& path);

class Reader {
 public:
  Reader(ReadContext& ctx, const Value& table, std::string path)
      : ctx_(ctx), v_(table), path_(std::move(path)) {}

  // --- The visitor of solver/keys.hpp.
  template <class T>
  void real(T& v, const keys::Key& key) {
    read(v, key, [&](const Value& x) {
      const double d = real_of(x, key.name);
      check_range(x, key, d);
      return d;
    });
  }
  template <class T>
  void integer(T& v, const keys::Key& key) {
    read(v, key, [&](const Value& x) {
      const long n = integer_of(x, key.name);
      check_range(x, key, static_cast<double>(n));
      return static_cast<std::remove_cvref_t<decltype(value_type(v))>>(n);
    });
  }
  void boolean(bool& v, const keys::Key& key) {
    read(v, key, [&](const Value& x) {
      if (!x.is_boolean()) fail(x, key.name, "expected a boolean, got " + type_name(x));
      return x.as_boolean();
    });
  }
  template <class T>
  void text(T& v, const keys::Key& key) {
    read(v, key, [&](const Value& x) { return string_of(x, key.name); });
  }
  template <class T, class Names>
  void choice(T& v, const Names& names, const keys::Key& key) {
    if (const Value* x = present(key.name)) {
      v = name_of_value(*x, names, key);
      record(key.name, text_of(*x));
      return;
    }
    if (key.required) fail(key.name, "required key missing");
    if constexpr (requires { v.has_value(); }) {
      if (v) record(key.name, "\"" + name_text(*v, names) + "\"");
    } else {
      record(key.name, "\"" + name_text(v, names) + "\"");
    }
  }
  void point(Point& v, const keys::Key& key);
  template <class T>
  void interval(T& v, const keys::Key& key) {
    read(v, key, [&](const Value& x) { return interval_of(x, key); });
  }
  void boundary(std::array<std::array<Boundary, 2>, 3>& v, const keys::Key& key);
  template <class T>
  void list(std::vector<T>& v, const keys::Key& key) {
    const auto text = [&](const std::vector<T>& values) { return toml_text(values); };
    read_list(
        v, key,
        [&](const Value& x) {
          if constexpr (std::is_integral_v<T>) {
            const long n = integer_of(x, key.name);
            check_range(x, key, static_cast<double>(n));
            return static_cast<T>(n);
          } else {
            const double d = real_of(x, key.name);
            check_range(x, key, d);
            return d;
          }
        },
        text);
  }
  template <class T, class Names>
  void choices(std::vector<T>& v, const Names& names, const keys::Key& key) {
    const auto text = [&](const std::vector<T>& values) {
      std::string s = "[";
      for (std::size_t i = 0; i < values.size(); ++i)
        s += (i ? ", \"" : "\"") + name_text(values[i], names) + "\"";
      return s + "]";
    };
    read_list(
        v, key, [&](const Value& x) { return name_of_value(x, names, key); }, text);
  }
  template <class T>
  void table(T& v, const keys::Key& key) {
    if constexpr (requires { v.has_value(); }) {
      if (!has(key.name) && !key.required) return;
      v.emplace();
      table(*v, key);
    } else {
      Reader t = sub_reader(key);
      v.keys(t);
    }
  }
  template <class T, class Init = void (*)(T&)>
  void tables(
      std::vector<T>& v, const keys::Key& key, Init&& init = [](T&) {}) {
    const Value* x = present(key.name);
    if (!x) {
      if (key.required) fail(key.name, "required: at least one [[" + std::string(key.name) + "]]");
      return;
    }
    if (!x->is_array()) fail(*x, key.name, "expected an array of tables, got " + type_name(*x));
    v.clear();
    const auto& a = x->as_array();
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_table()) fail(a[i], key.name, "expected a table, got " + type_name(a[i]));
      Reader t(ctx_, a[i], this->key(key.name) + "[" + std::to_string(i) + "]");
      T element;
      init(element);
      element.keys(t);
      v.push_back(std::move(element));
    }
  }
  template <class... Ts, class Common>
  void one_of(std::variant<Ts...>& v, const keys::Key& key, Common&& common) {
    Reader t = sub_reader(key);
    static constexpr std::array<std::string_view, sizeof...(Ts)> names{Ts::name...};
    std::string type;
    t.text(type, {"type", "", {}, true});
    const Value& at = *t.present("type");
    if (std::find(names.begin(), names.end(), type) == names.end())
      t.fail(at, "type", "unknown " + noun(key) + " '" + type + "' (known: " + joined(names) + ")");
    (
        [&] {
          if (Ts::name != type) return;
          Ts alternative;
          alternative.keys(t);
          v = std::move(alternative);
        }(),
        ...);
    common(t);
  }
  void check(bool ok, std::string_view key, const std::string& message) const {
    if (ok) return;
    const Value* x = has(key) ? &v_.as_table().at(std::string(key)) : nullptr;
    fail(x ? *x : v_, key, message);
  }
  template <class T, class V>
  void set_default(T& member, const V& value) const {
    member = value;
  }
  bool applies(bool condition) const { return condition; }
  const Scene& scene() const { return *ctx_.scene; }

  // --- For the loader.
  bool has(std::string_view k) const { return v_.as_table().count(std::string(k)) != 0; }
  /// The value of key k if the table has it (marked read), else nullptr.
  const Value* present(std::string_view k) {
    const auto& t = v_.as_table();
    const auto it = t.find(std::string(k));
    if (it == t.end()) return nullptr;
    ctx_.used.insert(&it->second);
    return &it->second;
  }
  /// The sub-table k (an empty one when absent and not required).
  Reader sub_reader(const keys::Key& key);
  std::string key(std::string_view k) const {
    return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
  }
  const Value& value() const { return v_; }
  ReadContext& context() const { return ctx_; }
  [[noreturn]] void fail(const Value& at, std::string_view k, const std::string& msg) const {
    throw Error(where(at, ctx_.file) + ": key '" + key(k) + "': " + msg);
  }
  [[noreturn]] void fail(std::string_view k, const std::string& msg) const { fail(v_, k, msg); }
  void record(std::string_view k, std::string text) {
    ctx_.resolved.emplace_back(key(k), std::move(text));
  }

 private:
  /// Reads key k into v by `parse` (present), keeps v's default (absent; required: Error), and
  /// records the value either way (an empty optional is not recorded).
  template <class T, class Parse>
  void read(T& v, const keys::Key& key, Parse&& parse) {
    if (const Value* x = present(key.name)) {
      v = parse(*x);
      record(key.name, text_of(*x));
      return;
    }
    if (key.required) fail(key.name, "required key missing");
    if constexpr (requires { v.has_value(); }) {
      if (v) record(key.name, toml_text(*v));
    } else {
      record(key.name, toml_text(v));
    }
  }
  /// An array (not empty) or a single value (a list of one), each element by `parse`.
  template <class T, class Parse, class Text>
  void read_list(std::vector<T>& v, const keys::Key& key, Parse&& parse, Text&& text) {
    const Value* x = present(key.name);
    if (!x) {
      if (key.required) fail(key.name, "required key missing");
      if (!v.empty()) record(key.name, text(v));
      return;
    }
    v.clear();
    if (x->is_array()) {
      if (x->as_array().empty()) fail(*x, key.name, "must not be empty");
      for (const Value& e : x->as_array()) v.push_back(parse(e));
    } else {
      v.push_back(parse(*x));
    }
    record(key.name, text_of(*x));
  }

  template <class T>
  static T value_type(const std::optional<T>&);
  template <class T>
  static T value_type(const T&);

  double real_of(const Value& v, std::string_view k) const;
  long integer_of(const Value& v, std::string_view k) const;
  std::string string_of(const Value& v, std::string_view k) const;
  std::array<double, 2> interval_of(const Value& v, const keys::Key& key) const;
  void check_range(const Value& v, const keys::Key& key, double x) const;
  static std::string noun(const keys::Key& key);

  template <class E, std::size_t N>
  E name_of_value(const Value& v, const NameTable<E, N>& names, const keys::Key& key) const {
    const std::string s = string_of(v, key.name);
    for (const auto& [n, e] : names)
      if (n == s) return e;
    std::array<std::string_view, N> known{};
    for (std::size_t i = 0; i < N; ++i) known[i] = names[i].first;
    fail(v, key.name, "unknown " + noun(key) + " '" + s + "' (known: " + joined(known) + ")");
  }
  template <class Names>
  std::string name_of_value(const Value& v, const Names& names, const keys::Key& key) const {
    const std::string s = string_of(v, key.name);
    if (std::find(std::begin(names), std::end(names), s) == std::end(names))
      fail(v, key.name, "unknown " + noun(key) + " '" + s + "' (known: " + joined(names) + ")");
    return s;
  }

  template <class E, std::size_t N>
  static std::string name_text(E e, const NameTable<E, N>& names) {
    return std::string(name_of(names, e));
  }
  template <class Names>
  static std::string name_text(const std::string& s, const Names&) {
    return s;
  }

  // TOML text of a value a key kept as its default.
  static std::string toml_text(double x) { return number_text(x); }
  static std::string toml_text(bool b) { return b ? "true" : "false"; }
  static std::string toml_text(const std::string& s) { return "\"" + s + "\""; }
  template <class T>
  requires std::is_integral_v<T>
  static std::string toml_text(T n) { return std::to_string(n); }
  template <class T, std::size_t N>
  std::string toml_text(const std::array<T, N>& a) const {
    std::string s = "[";
    const std::size_t n = N == 3 ? static_cast<std::size_t>(scene().dimension) : N;
    for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + toml_text(a[i]);
    return s + "]";
  }
  template <class T>
  std::string toml_text(const std::vector<T>& v) const {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + toml_text(v[i]);
    return s + "]";
  }
  ReadContext& ctx_;
  const Value& v_;
  std::string path_;
};

}  // namespace hydro::verification
