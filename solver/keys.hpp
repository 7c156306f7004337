#pragma once
// Case keys declared once, next to the value they set. A struct of options (a scene, a method
// family's options, a section of a case file) declares its keys in one member template
//
//   template <class K> void keys(K& k) {
//     k.real(alpha, {"alpha", "artificial viscosity alpha", range::at_least(0)});
//     k.boolean(balsara, {"balsara", "Balsara 1995 shear switch"});
//     k.check(alpha_min <= alpha, "alpha_min", "must be <= sph.alpha");
//   }
//
// and every visitor K walks that one declaration: the case loader reads and validates the
// keys of a TOML file (verification/case_keys.hpp), `verify --show` prints their table, and
// keys::validate() below checks the values a run is given. A key's default is the value its
// member holds when the key is read: the struct's initialiser, or a default computed from
// keys read before it, set_default(member, value) (the reader assigns it; the other visitors
// leave the member alone). What K offers:
//   real, integer, boolean, text        a number (in Key::range), an integer, a bool, a string
//   choice(v, names, key)               one name of a NameTable (enum) or of a list of names
//   point(v, key)                       one number for every axis or one per axis
//   interval(v, key)                    [low, high] with low < high (both in Key::range)
//   list(v, key), choices(v, names, key) arrays of numbers or of names (a single value is a
//                                       list of one; never empty)
//   table(v, key), tables(v, key)       a sub-table (T::keys), an array of tables
//   check(ok, key, message)             a condition over several keys (reported at `key`)
//   set_default(member, value)          the default of a key computed from others (before it)
//   applies(condition)                  whether a key exists for these values (the key table
//                                       lists it anyway): `if (k.applies(circular)) ...`
//   scene()                             the scene read so far (dimension, box, gamma, ...)
// std::optional members are keys without a default: absent, they stay empty.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "solver/error.hpp"

namespace hydro {
struct Scene;
}

namespace hydro::keys {

/// The allowed values of a number: [lo, hi], open at an end when the flag says so.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool open_lo = false, open_hi = false;

  bool contains(double x) const {
    return (open_lo ? x > lo : x >= lo) && (open_hi ? x < hi : x <= hi);
  }
  bool unbounded() const { return std::isinf(lo) && std::isinf(hi) && !open_lo && !open_hi; }
  /// "> 0.0", "<= 1.0", "[0.0, 1.0)" (empty when unbounded).
  std::string text() const;
};

/// x as TOML writes a float: the shortest text that reads back as x, with ".0" when it would
/// read as an integer ("1.0", "0.5", "1e-06").
std::string number_text(double x);

/// One key as a struct declares it.
struct Key {
  std::string_view name;
  std::string_view meaning;
  Range range = {};       ///< of a number, or of each number of a list
  bool required = false;  ///< no default: the file must give it
  /// The default as the key table shows it, when it is not the member's value (computed
  /// from other keys, "<box centre>"); empty: the member's value.
  std::string_view default_text = {};
  /// Of a name key (choice): what a name of its list is, for "unknown NOUN 'x'"; empty: the
  /// key's name.
  std::string_view noun = {};
};

/// Throws Error "PATH.KEY: MESSAGE" for the first value that breaks its range or a check of
/// the declaration of `value` (keys::validate). What a run checks before it starts; the case
/// loader reports the same breaches with file and line first.
class Validator {
 public:
  Validator(std::string path, const Scene& scene) : path_(std::move(path)), scene_(scene) {}

  template <class T>
  void real(const T& v, const Key& key) {
    if constexpr (requires { v.has_value(); }) {
      if (v) number(*v, key);
    } else {
      number(v, key);
    }
  }
  template <class T>
  void integer(const T& v, const Key& key) {
    if constexpr (requires { v.has_value(); }) {
      if (v) number(static_cast<double>(*v), key);
    } else {
      number(static_cast<double>(v), key);
    }
  }
  template <class T>
  void boolean(const T&, const Key&) {}
  template <class T>
  void text(const T&, const Key&) {}
  template <class T, class Names>
  void choice(const T&, const Names&, const Key&) {}
  template <class T>
  void point(const T& v, const Key& key) {
    for (double x : v) number(x, key);
  }
  template <class T>
  void boundary(const T&, const Key&) {}
  template <class T>
  void interval(const T& v, const Key& key) {
    if (!v) return;
    number((*v)[0], key);
    number((*v)[1], key);
    check((*v)[0] < (*v)[1], key.name, "must satisfy low < high");
  }
  template <class T>
  void list(const std::vector<T>& v, const Key& key) {
    for (const T& x : v) number(static_cast<double>(x), key);
  }
  template <class T, class Names>
  void choices(const T&, const Names&, const Key&) {}
  template <class T>
  void table(T& v, const Key& key) {
    if constexpr (requires { v.has_value(); }) {
      if (v) sub(*v, std::string(key.name));
    } else {
      sub(v, std::string(key.name));
    }
  }
  template <class T, class Init = void (*)(T&)>
  void tables(
      std::vector<T>& v, const Key& key, Init&& = [](T&) {}) {
    for (std::size_t i = 0; i < v.size(); ++i)
      sub(v[i], std::string(key.name) + "[" + std::to_string(i) + "]");
  }
  /// A variant (initial.type): the keys of its alternative, then `common` on the same table.
  template <class V, class F>
  void one_of(V& v, const Key& key, F&& common) {
    Validator inner(where(key.name), scene_);
    std::visit([&](auto& alternative) { alternative.keys(inner); }, v);
    common(inner);
  }
  void check(bool ok, std::string_view key, const std::string& message) const {
    if (!ok) throw Error(where(key) + ": " + message);
  }
  template <class T, class V>
  void set_default(T&, const V&) const {}
  bool applies(bool condition) const { return condition; }
  const Scene& scene() const { return scene_; }

 private:
  std::string where(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  void number(double x, const Key& key) const {
    if (!std::isfinite(x)) throw Error(where(key.name) + ": must be a finite number");
    if (!key.range.contains(x))
      throw Error(where(key.name) + ": value " + std::to_string(x) + " out of range (must be " +
                  key.range.text() + ")");
  }
  template <class T>
  void sub(T& v, const std::string& name) {
    Validator inner(where(name), scene_);
    v.keys(inner);
  }

  std::string path_;
  const Scene& scene_;
};

/// Checks `value` against its declaration (ranges and checks) under the dotted `path`, with
/// `scene` for the keys that depend on it; throws Error naming the first breach.
template <class T>
void validate(const T& value, const std::string& path, const Scene& scene) {
  Validator v(path, scene);
  // keys() is one declaration for reading and checking; the Validator only reads.
  const_cast<T&>(value).keys(v);
}

}  // namespace hydro::keys

/// Ranges of numbers for Key::range (a struct's keys() cannot name namespace keys: its own
/// member keys hides it).
namespace hydro::range {

inline constexpr keys::Range any() {
  return keys::Range{};
}
inline constexpr keys::Range at_least(double lo) {
  return keys::Range{lo, std::numeric_limits<double>::infinity(), false, false};
}
inline constexpr keys::Range above(double lo) {
  return keys::Range{lo, std::numeric_limits<double>::infinity(), true, false};
}
inline constexpr keys::Range positive() {
  return above(0);
}
inline constexpr keys::Range in(double lo, double hi) {
  return keys::Range{lo, hi, false, false};
}
/// [lo, hi)
inline constexpr keys::Range in_right_open(double lo, double hi) {
  return keys::Range{lo, hi, false, true};
}
/// (lo, hi]
inline constexpr keys::Range in_left_open(double lo, double hi) {
  return keys::Range{lo, hi, true, false};
}
/// (lo, hi)
inline constexpr keys::Range in_open(double lo, double hi) {
  return keys::Range{lo, hi, true, true};
}

}  // namespace hydro::range
