#include "verification/case_reader.hpp"

#include <map>
#include <sstream>

namespace hydro::verification {

std::string where(const Value& v, const std::string& file) {
  const auto& loc = v.location();
  if (loc.file_name() == "--set") return "--set";
  if (loc.file_name() == "unknown file" || loc.file_name().empty()) return file;
  return loc.file_name() + ":" + std::to_string(loc.line());
}

std::string text_of(const Value& v) {
  if (v.is_boolean()) return v.as_boolean() ? "true" : "false";
  if (v.is_integer()) return std::to_string(v.as_integer());
  if (v.is_floating()) return number_text(v.as_floating());
  if (v.is_string()) return "\"" + v.as_string().str + "\"";
  if (v.is_array()) {
    std::string s = "[";
    for (const auto& e : v.as_array()) s += (s.size() > 1 ? ", " : "") + text_of(e);
    return s + "]";
  }
  if (v.is_table()) {
    std::map<std::string, std::string> sorted;
    for (const auto& [k, e] : v.as_table()) sorted[k] = text_of(e);
    std::string s = "{";
    for (const auto& [k, e] : sorted) s += (s.size() > 1 ? ", " : " ") + k + " = " + e;
    return s + " }";
  }
  return "?";
}

std::string type_name(const Value& v) {
  std::ostringstream os;
  os << v.type();
  return os.str();
}

std::string pattern_of(const std::string& path) {
  std::string p;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '[') {
      while (i < path.size() && path[i] != ']') ++i;
      continue;
    }
    p += path[i];
  }
  for (const char* section : {"sweep.", "quick."}) {
    if (!p.starts_with(section)) continue;
    const auto dot = p.find('.', std::string_view(section).size());
    if (dot != std::string::npos) p = std::string(section) + "METHOD" + p.substr(dot);
  }
  return p;
}

void check_unknown(const ReadContext& ctx, const Value& table, const std::string& path,
                   const std::set<std::string>& documented) {
  struct Unknown {
    std::uint_least32_t line;
    std::string message;
  };
  std::vector<Unknown> unknown;
  auto walk = [&](auto& self, const Value& t, const std::string& p) -> void {
    for (const auto& [k, child] : t.as_table()) {
      const std::string full = p.empty() ? k : p + "." + k;
      if (!ctx.used.count(&child)) {
        const bool elsewhere = documented.count(pattern_of(full)) != 0;
        unknown.push_back({child.location().line(),
                           where(child, ctx.file) + ": key '" + full + "': " +
                               (elsewhere ? "not used by this case (it belongs to another "
                                            "type or arrangement, or the dimension lacks "
                                            "the axis)"
                                          : "unknown key")});
        continue;
      }
      if (child.is_table()) self(self, child, full);
      if (child.is_array())
        for (std::size_t i = 0; i < child.as_array().size(); ++i)
          if (child.as_array()[i].is_table())
            self(self, child.as_array()[i], full + "[" + std::to_string(i) + "]");
    }
  };
  walk(walk, table, path);
  if (unknown.empty()) return;
  const auto first = std::min_element(unknown.begin(), unknown.end(),
                                      [](const auto& a, const auto& b) { return a.line < b.line; });
  throw Error(first->message);
}

Reader Reader::sub_reader(const keys::Key& key) {
  if (const Value* x = present(key.name)) {
    if (!x->is_table()) fail(*x, key.name, "expected a table, got " + type_name(*x));
    return Reader(ctx_, *x, this->key(key.name));
  }
  if (key.required) fail(key.name, "required table missing");
  ctx_.empty.push_back(toml::table{});
  return Reader(ctx_, ctx_.empty.back(), this->key(key.name));
}

void Reader::point(Point& v, const keys::Key& key) {
  const int dimension = scene().dimension;
  const Value* x = present(key.name);
  if (!x) {
    if (key.required) fail(key.name, "required key missing");
    record(key.name, toml_text(v));
    return;
  }
  if (x->is_array()) {
    const auto& a = x->as_array();
    if (static_cast<int>(a.size()) != dimension)
      fail(*x, key.name,
           "expected " + std::to_string(dimension) + " values (one per axis), got " +
               std::to_string(a.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
      v[i] = real_of(a[i], key.name);
      check_range(a[i], key, v[i]);
    }
  } else {
    const double d = real_of(*x, key.name);
    check_range(*x, key, d);
    for (int i = 0; i < dimension; ++i) v[static_cast<std::size_t>(i)] = d;
  }
  record(key.name, text_of(*x));
}

void Reader::boundary(std::array<std::array<Boundary, 2>, 3>& v, const keys::Key& key) {
  const int dimension = scene().dimension;
  const Value* x = present(key.name);
  if (!x) {
    record(key.name, "\"" + std::string(name_of(boundary_names, v[0][0])) + "\"");
    return;
  }
  const keys::Key one_key{key.name, "", {}, false, {}, "boundary"};
  auto one = [&](const Value& e) { return name_of_value(e, boundary_names, one_key); };
  auto pair = [&](const Value& e) -> std::array<Boundary, 2> {
    if (e.is_array()) {
      if (e.as_array().size() != 2) fail(e, key.name, "expected [low, high]");
      return {one(e.as_array()[0]), one(e.as_array()[1])};
    }
    const Boundary b = one(e);
    return {b, b};
  };
  if (x->is_array()) {
    if (static_cast<int>(x->as_array().size()) != dimension)
      fail(*x, key.name, "expected " + std::to_string(dimension) + " entries (one per axis)");
    for (int d = 0; d < dimension; ++d)
      v[static_cast<std::size_t>(d)] = pair(x->as_array()[static_cast<std::size_t>(d)]);
  } else {
    for (int d = 0; d < dimension; ++d) v[static_cast<std::size_t>(d)] = pair(*x);
  }
  record(key.name, text_of(*x));
}

double Reader::real_of(const Value& v, std::string_view k) const {
  if (v.is_floating()) {
    if (!std::isfinite(v.as_floating())) fail(v, k, "value " + text_of(v) + " is not finite");
    return v.as_floating();
  }
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  fail(v, k, "expected a number, got " + type_name(v));
}

long Reader::integer_of(const Value& v, std::string_view k) const {
  if (!v.is_integer()) fail(v, k, "expected an integer, got " + type_name(v));
  return static_cast<long>(v.as_integer());
}

std::string Reader::string_of(const Value& v, std::string_view k) const {
  if (!v.is_string()) fail(v, k, "expected a string, got " + type_name(v));
  return v.as_string().str;
}

std::array<double, 2> Reader::interval_of(const Value& v, const keys::Key& key) const {
  if (!v.is_array() || v.as_array().size() != 2) fail(v, key.name, "expected [low, high]");
  const std::array<double, 2> out{real_of(v.as_array()[0], key.name),
                                  real_of(v.as_array()[1], key.name)};
  for (double x : out) check_range(v, key, x);
  if (!(out[0] < out[1])) fail(v, key.name, "must satisfy low < high");
  return out;
}

void Reader::check_range(const Value& v, const keys::Key& key, double x) const {
  if (key.range.contains(x)) return;
  fail(v, key.name, "value " + text_of(v) + " out of range (must be " + key.range.text() + ")");
}

std::string Reader::noun(const keys::Key& key) {
  if (!key.noun.empty()) return std::string(key.noun);
  std::string s(key.name);
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

}  // namespace hydro::verification
