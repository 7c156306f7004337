#include "verification/key_table.hpp"

#include <sstream>
#include <type_traits>
#include <variant>

#include "solver/families.hpp"
#include "verification/case.hpp"

namespace hydro::verification {
namespace {

using keys::number_text;

/// The visitor of solver/keys.hpp that writes a row per key (every branch taken).
class Docs {
 public:
  Docs(std::vector<KeyRow>& rows, const Scene& scene, std::string path, std::string when)
      : rows_(rows), scene_(scene), path_(std::move(path)), when_(std::move(when)) {}

  template <class T>
  void real(const T& v, const keys::Key& key) {
    add(key, text(v));
  }
  template <class T>
  void integer(const T& v, const keys::Key& key) {
    add(key, text(v));
  }
  void boolean(bool v, const keys::Key& key) { add(key, v ? "true" : "false"); }
  template <class T>
  void text(const T& v, const keys::Key& key) {
    add(key, text(v));
  }
  template <class T, class Names>
  void choice(const T& v, const Names& names, const keys::Key& key) {
    add(key, name_text(v, names), names_of_list(names));
  }
  void point(const Point& v, const keys::Key& key) { add(key, "[" + number_text(v[0]) + ", ...]"); }
  template <class T>
  void interval(const T& v, const keys::Key& key) {
    add(key, text(v));
  }
  template <class T>
  void boundary(const T&, const keys::Key& key) {
    add(key, "\"periodic\"", "periodic | reflective | transmissive");
  }
  template <class T>
  void list(const std::vector<T>& v, const keys::Key& key) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + text(v[i]);
    add(key, v.empty() ? "" : s + "]");
  }
  template <class T, class Names>
  void choices(const std::vector<T>& v, const Names& names, const keys::Key& key) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + name_text(v[i], names);
    add(key, v.empty() ? "" : s + "]", names_of_list(names));
  }
  template <class T>
  void table(T& v, const keys::Key& key) {
    if constexpr (requires { v.has_value(); }) {
      typename T::value_type inner{};
      Docs d = sub(key.name);
      inner.keys(d);
    } else {
      Docs d = sub(key.name);
      v.keys(d);
    }
  }
  template <class T, class Init = void (*)(T&)>
  void tables(
      std::vector<T>&, const keys::Key& key, Init&& init = [](T&) {}) {
    add(key, "<none>", "", "array of tables");
    T element{};
    init(element);
    Docs d = sub(key.name);
    element.keys(d);
  }
  template <class... Ts, class Common>
  void one_of(std::variant<Ts...>&, const keys::Key& key, Common&& common) {
    static constexpr std::array<std::string_view, sizeof...(Ts)> names{Ts::name...};
    add({"type", key.meaning, {}, key.required}, "", joined(names), "", key.name);
    (
        [&] {
          Ts alternative{};
          Docs d(rows_, scene_, join(key.name), "initial.type = \"" + std::string(Ts::name) + "\"");
          alternative.keys(d);
        }(),
        ...);
    Docs d = sub(key.name);
    common(d);
  }
  void check(bool, std::string_view, const std::string&) const {}
  /// Computed defaults are assigned, so that the table shows them (for its example scene:
  /// 3D, unit box, t_end 0.1).
  template <class T, class V>
  void set_default(T& member, const V& value) const {
    member = value;
  }
  bool applies(bool) const { return true; }
  const Scene& scene() const { return scene_; }

  Docs sub(std::string_view name, std::string when = {}) const {
    return Docs(rows_, scene_, join(name), when.empty() ? when_ : std::move(when));
  }

 private:
  std::string join(std::string_view k) const {
    return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
  }
  void add(const keys::Key& key, std::string value, std::string names = {}, std::string kind = {},
           std::string_view table = {}) {
    std::string meaning(key.meaning);
    if (!kind.empty()) meaning = kind + (meaning.empty() ? "" : ": " + meaning);
    if (!names.empty()) meaning += (meaning.empty() ? "" : ": ") + names;
    if (!key.range.unbounded()) meaning += ", " + key.range.text();
    const std::string shown = !key.default_text.empty() ? std::string(key.default_text)
                              : key.required            ? "required"
                              : value.empty()           ? "<none>"
                                                        : value;
    const std::string k =
        table.empty() ? join(key.name) : join(table) + "." + std::string(key.name);
    rows_.push_back({k, when_, shown, meaning});
  }

  static std::string text(double x) { return number_text(x); }
  template <class T>
  requires std::is_integral_v<T>
  static std::string text(T n) { return std::to_string(n); }
  static std::string text(const std::string& s) { return "\"" + s + "\""; }
  template <class T>
  static std::string text(const std::optional<T>& v) {
    return v ? text(*v) : "";
  }
  static std::string text(const std::array<double, 2>& a) {
    return "[" + number_text(a[0]) + ", " + number_text(a[1]) + "]";
  }
  template <class E, std::size_t N>
  static std::string name_text(E e, const NameTable<E, N>& names) {
    return "\"" + std::string(name_of(names, e)) + "\"";
  }
  template <class E, std::size_t N>
  static std::string name_text(const std::optional<E>& e, const NameTable<E, N>& names) {
    return e ? name_text(*e, names) : "";
  }
  template <class Names>
  static std::string name_text(const std::string& s, const Names&) {
    return "\"" + s + "\"";
  }
  template <class Names>
  static std::string name_text(const std::optional<std::string>& s, const Names&) {
    return s ? "\"" + *s + "\"" : "";
  }
  template <class E, std::size_t N>
  static std::string names_of_list(const NameTable<E, N>& names) {
    std::string out;
    for (const auto& [n, e] : names) out += (out.empty() ? "" : " | ") + std::string(n);
    return out;
  }
  template <class Names>
  static std::string names_of_list(const Names& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : " | ") + std::string(n);
    return out;
  }

  std::vector<KeyRow>& rows_;
  const Scene& scene_;
  std::string path_;
  std::string when_;
};

/// f.template operator()<T>() for every alternative T of the variant V.
template <class V, class F>
void for_each_variant_alternative(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f.template operator()<std::variant_alternative_t<I, V>>(), ...);
  }
  (std::make_index_sequence<std::variant_size_v<V>>{});
}

/// The scene of the table: 3D, so that every axis's keys are listed.
Scene doc_scene() {
  Scene s;
  s.dimension = 3;
  return s;
}

std::vector<KeyRow> make_table() {
  std::vector<KeyRow> rows;
  const Scene scene = doc_scene();
  Docs top(rows, scene, "", "");
  std::string name, description;
  CaseType type = CaseType::simulation;
  top.text(
      name,
      {"name", "case name (--case NAME, output folder)", {}, false, "<file name without .toml>"});
  top.text(description, {"description", "one line, shown by --list"});
  top.choice(type, case_type_names, {"type", "what the case measures"});

  Docs sim(rows, scene, "", "type = \"simulation\"");
  Scene s;  // the defaults; the table's scene is 3D
  s.keys(sim);
  std::optional<SeriesSpec> series;
  sim.table(series, {"series", "a measure at given times and its growth rate"});
  Docs ref = sim.sub("reference");
  std::string reference = "none";
  ref.text(reference, {"type",
                       "none | converged-grid (a fine grid run of our own, cached) | "
                       "the references of reference/references.hpp"});
  for_each_choice(reference::AllReferences{}, [&]<class R>() {
    typename R::Params p{};
    Docs d = sim.sub("reference", "reference.type = \"" + std::string(R::name) + "\"");
    p.keys(d);
  });
  ConvergedGridSpec converged;
  Docs c = sim.sub("reference", "reference.type = \"converged-grid\"");
  converged.keys(c);
  Compare compare;
  sim.table(compare, {"compare", "what is compared with the reference"});
  SweepAxes sweep, quick, method;
  quick.overrides = method.overrides = true;
  sim.table(sweep, {"sweep", "the sweep's axes"});
  sim.table(quick, {"quick", "--quick: replaces the axes it gives"});
  Docs per_method = sim.sub("sweep.METHOD", "a method of sweep.method, also [quick.METHOD]");
  static constexpr MethodInfo any_method{"METHOD", "", "", {true, true, true}};
  method.of = &any_method;
  method.keys(per_method);
  for_each_family([&]<class F>() {
    typename F::Options o{};
    Docs d = sim.sub(F::name, "a method of the " + std::string(F::name) + " family");
    o.keys(d);
  });
  RunLimits limits;
  sim.table(limits, {"limits", "safety limits of every run"});
  Expect expect;
  sim.table(expect, {"expect", "the bounds that make the case pass"});

  Docs riemann(rows, scene, "", "type = \"riemann-solvers\"");
  RiemannSolversSpec rs;
  rs.keys(riemann);
  Docs kernels(rows, scene, "", "type = \"kernel-checks\"");
  KernelChecksCase kc;
  kc.keys(kernels);
  Docs integrators(rows, scene, "", "type = \"integrator-order\"");
  IntegratorOrderSpec io;
  io.keys(integrators);
  return rows;
}

}  // namespace

const std::vector<KeyRow>& key_table() {
  static const std::vector<KeyRow> rows = make_table();
  return rows;
}

const std::set<std::string>& documented_keys() {
  static const std::set<std::string> keys = [] {
    std::set<std::string> out;
    for (const KeyRow& r : key_table()) out.insert(r.key);
    return out;
  }();
  return keys;
}

std::string key_table_text() {
  std::ostringstream os;
  os << "# (defaults and ranges that depend on the scene are shown for a 3D unit box, t_end 0.1)\n";
  std::string when = "-";
  for (const KeyRow& r : key_table()) {
    if (r.when != when) {
      when = r.when;
      os << "\n# " << (when.empty() ? "every case" : "where " + when) << ":\n";
    }
    os << "# " << r.key << " = " << r.default_value << "  -- " << r.meaning << '\n';
  }
  return os.str();
}

std::string names_text() {
  std::ostringstream os;
  os << "# methods (sweep.method): name  -- family; axes besides resolution and cfl; what\n";
  for (const MethodInfo& m : methods()) {
    std::string axes;
    if (m.axes.kernel) axes += " kernel eta";
    if (m.axes.riemann) axes += " riemann";
    if (m.axes.limiter) axes += " limiter";
    os << "# method: " << m.name << "  -- " << m.family << ";" << (axes.empty() ? " -" : axes)
       << "; " << m.description
       << (m.equations == Equations::advection ? " (advection equation)" : "") << '\n';
  }
  const auto list = [&](std::string_view kind, const auto& names) {
    os << "# " << kind << ": " << joined(names) << '\n';
  };
  list("kernels (sweep.kernel)", kernels::names());
  list("riemann solvers (sweep.riemann)", riemann::solver_names());
  list("limiters (sweep.limiter)", reconstruction::limiter_names());
  std::vector<std::string_view> scenes;
  for_each_variant_alternative<InitialCondition>([&]<class T>() { scenes.push_back(T::name); });
  list("scenes (initial.type)", scenes);
  std::vector<std::string_view> references{"none", "converged-grid"};
  for (std::string_view n : reference::reference_names()) references.push_back(n);
  list("references (reference.type)", references);
  return os.str();
}

}  // namespace hydro::verification
