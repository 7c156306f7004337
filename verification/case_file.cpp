#include "verification/case_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <toml.hpp>

#include "solver/families.hpp"
#include "solver/ic/ic.hpp"
#include "solver/io/snapshot.hpp"
#include "verification/case_reader.hpp"
#include "verification/external.hpp"
#include "verification/key_table.hpp"
#include "verification/toml_limits.hpp"

namespace hydro::verification {

namespace {

/// Splits "a.b.c=value" and inserts the value (parsed as TOML, else as a string) into root.
void apply_set(Value& root, const std::string& set) {
  const auto eq = set.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--set '" + set + "': expected dotted.key=value");
  const std::string key = set.substr(0, eq), text = set.substr(eq + 1);
  if (too_deep(text)) throw Error("--set: key '" + key + "': " + too_deep_message());
  if (not_utf8(set)) throw Error("--set: key '" + key + "': not UTF-8 text (or a NUL byte)");
  // A --set is one line of text (TOML strings cannot hold control characters but tab).
  const auto control = std::find_if(set.begin(), set.end(), [](unsigned char ch) {
    return (ch < 0x20 && ch != '\t') || ch == 0x7f;
  });
  if (control != set.end()) {
    char code[8];
    std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned char>(*control));
    throw Error("--set: key '" + key + "': control character " + code + " (a --set is one line)");
  }
  Value value;
  try {
    std::istringstream is("v = " + text);
    value = toml::find(toml::parse(is, "--set"), "v");
  } catch (const std::exception&) {
    std::string escaped;
    for (char ch : text)
      escaped += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
    std::istringstream is("v = \"" + escaped + "\"");
    value = toml::find(toml::parse(is, "--set"), "v");
  }
  Value* t = &root;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part =
        key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw Error("--set '" + set + "': empty key part");
    if (!t->is_table())
      throw Error("--set: key '" + key + "': '" + key.substr(0, start - 1) + "' is not a table");
    auto& table = t->as_table();
    if (dot == std::string::npos) {
      table[part] = value;
      return;
    }
    if (!table.count(part)) table[part] = toml::table{};
    t = &table[part];
    start = dot + 1;
  }
}

/// Registers the outside codes (external:NAME) that sweep.method and quick.method name, so
/// that the sweep's keys know them as methods.
void use_external_codes(const Value& root, const std::filesystem::path& path) {
  if (!root.is_table()) return;
  for (const char* name : {"sweep", "quick"}) {
    const auto table = root.as_table().find(name);
    if (table == root.as_table().end() || !table->second.is_table()) continue;
    const auto method = table->second.as_table().find("method");
    if (method == table->second.as_table().end()) continue;
    auto use = [&](const Value& v) {
      if (!v.is_string() || !is_external(v.as_string().str)) return;
      try {
        use_external_code(v.as_string().str, path);
      } catch (const Error& e) {
        throw Error(where(v, path.string()) + ": key '" + name + ".method': " + e.what());
      }
    };
    if (method->second.is_array())
      for (const Value& v : method->second.as_array()) use(v);
    else
      use(method->second);
  }
}

/// The reference's centre, if it has one (the default of compare.centre).
std::optional<Point> reference_centre(const Case& c) {
  if (!c.reference_params) return std::nullopt;
  return std::visit(
      [](const auto& p) -> std::optional<Point> {
        if constexpr (requires { p.centre; })
          return Point{p.centre[0], p.centre[1], p.centre[2]};
        else
          return std::nullopt;
      },
      *c.reference_params);
}

/// [reference]: none, converged-grid, or a reference of the list with its parameters.
void read_reference(Reader& root, Case& c) {
  Reader ref = root.sub_reader({"reference", ""});
  std::vector<std::string_view> types{"none", "converged-grid"};
  for (std::string_view n : reference::reference_names()) types.push_back(n);
  ref.choice(c.reference, types, {"type", "", {}, false, {}, "reference"});
  if (c.reference == "converged-grid") {
    ConvergedGridSpec spec;
    spec.keys(ref);
    c.reference_run = spec.run;
  } else if (c.reference != "none") {
    reference::with_reference(c.reference, [&]<class R>() {
      typename R::Params p{};
      p.keys(ref);
      c.reference_params = p;
    });
  }
}

/// The method tables of [sweep] or [quick] (`section`): each names a method of `methods` and
/// gives only axes that method uses. When `methods` came from --set, the tables of the methods
/// it leaves out are checked and dropped (as --methods does), not an error.
std::map<std::string, SweepAxes> read_method_axes(Reader& t, const std::string& section,
                                                  const std::vector<std::string>& methods,
                                                  bool methods_set) {
  std::map<std::string, SweepAxes> out;
  for (const auto& [k, v] : t.value().as_table()) {
    if (!v.is_table()) continue;
    const auto known = method_names();
    if (std::find(known.begin(), known.end(), k) == known.end())
      t.fail(v, k,
             "unknown method '" + k + "' (known: " + joined(known) + ") (a table in [" + section +
                 "] names a method)");
    const bool listed = std::find(methods.begin(), methods.end(), k) != methods.end();
    if (!listed && !methods_set) t.fail(v, k, "names a method that sweep.method does not contain");
    SweepAxes axes;
    axes.overrides = true;
    axes.of = &method_info(k);
    Reader mt = t.sub_reader({k, ""});
    axes.keys(mt);
    if (listed) out[k] = axes;
  }
  return out;
}

/// [sweep], [quick] and their method tables.
void read_sweep(Reader& root, Case& c) {
  Reader sweep = root.sub_reader({"sweep", "", {}, true});
  c.sweep.keys(sweep);
  const Value* method = sweep.present("method");
  const bool methods_set = method && where(*method, root.context().file) == "--set";
  c.sweep_of = read_method_axes(sweep, "sweep", c.sweep.method, methods_set);
  if (!root.has("quick")) return;
  Reader quick = root.sub_reader({"quick", ""});
  c.quick.overrides = true;
  c.quick.keys(quick);
  c.quick_of = read_method_axes(quick, "quick", c.sweep.method, methods_set);
}

/// Reads with `read` the file that key initial.KEY names, `path`: relative to the case file's
/// folder (to the working folder when --set gives it), then made absolute in `path` and in the
/// resolved key (which results.json records). Errors name the key.
template <class Read>
auto read_initial_file(Reader& root, const Case& c, const char* key, std::string& path, Read read) {
  Reader initial = root.sub_reader({"initial", ""});
  const Value& at = *initial.present(key);
  std::filesystem::path file = path;
  if (file.is_relative() && where(at, root.context().file) != "--set")
    file = c.file.parent_path() / file;
  file = std::filesystem::absolute(file).lexically_normal();
  if (!std::filesystem::is_regular_file(file))
    initial.fail(at, key, "'" + file.string() + "': no such IC file");
  path = file.string();
  for (auto& [resolved, text] : root.context().resolved)
    if (resolved == "initial." + std::string(key)) text = text_of(Value(path));
  try {
    return read(file);
  } catch (const Error& e) {
    initial.fail(at, key, e.what());
  }
}

/// The files of the scene: initial.type = file's particles, initial.arrangement = file's tile.
void read_scene_files(Reader& root, Case& c) {
  Scene& s = c.scene;
  if (auto* file = std::get_if<FileIC>(&s.initial))
    s.particles = read_initial_file(root, c, "path", file->path, [&](const auto& path) {
      return std::make_shared<const Snapshot>(ic::particles_from_file(s, path));
    });
  if (s.arrangement == Arrangement::file)
    s.tile =
        read_initial_file(root, c, "arrangement_file", s.arrangement_file, [&](const auto& path) {
          Snapshot tile = io::read_snapshot(path);
          ic::tile_count(tile, s.dimension, path.string());
          return std::make_shared<const Snapshot>(std::move(tile));
        });
}

void read_simulation(Reader& root, Case& c) {
  root.context().scene = &c.scene;
  c.scene.keys(root);
  read_scene_files(root, c);
  root.table(c.series, {"series", ""});
  if (c.series) c.scene.output_times = c.series->times;
  read_reference(root, c);
  c.compare.series = c.series.has_value();
  c.compare.reference_centre = reference_centre(c);
  root.table(c.compare, {"compare", ""});
  read_sweep(root, c);
  for_each_family([&]<class F>() {
    typename F::Options options{};
    root.table(options, {F::name, ""});
    c.options[std::string(F::name)] = options;
  });
  root.table(c.limits, {"limits", ""});
  c.expect.context = {c.sweep.method, c.compare.fields, c.compare.front_density.has_value()};
  root.table(c.expect, {"expect", ""});
}

}  // namespace

std::vector<std::string_view> ConvergedGridSpec::grid_euler_methods() {
  std::vector<std::string_view> out;
  for (const MethodInfo& m : methods())
    if (m.family == grid::Family::name && m.equations == Equations::euler) out.push_back(m.name);
  return out;
}

Case load_case(const std::filesystem::path& path, const std::vector<std::string>& sets) {
  const std::string file = path.string();
  Value root = read_toml_file(path, "case file");
  for (const auto& s : sets) apply_set(root, s);
  use_external_codes(root, path);

  ReadContext ctx;
  ctx.file = file;
  Case c;
  ctx.scene = &c.scene;
  Reader t(ctx, root, "");
  c.file = path;
  c.name = path.stem().string();
  t.text(c.name, {"name", ""});
  t.check(is_plain_name(c.name), "name",  // a folder under --out
          "'" + c.name + "' is not a case name (letters, digits, '.', '_', '-'; not . or ..)");
  t.text(c.description, {"description", ""});
  t.choice(c.type, case_type_names, {"type", "", {}, false, {}, "case type"});
  switch (c.type) {
    case CaseType::simulation:
      read_simulation(t, c);
      break;
    case CaseType::riemann_solvers:
      c.checks.riemann.keys(t);
      break;
    case CaseType::kernel_checks:
      c.checks.kernels.keys(t);
      break;
    case CaseType::integrator_order:
      c.checks.integrators.keys(t);
      break;
  }
  check_unknown(ctx, root, "", documented_keys());
  c.resolved = std::move(ctx.resolved);
  return c;
}

std::vector<std::filesystem::path> case_folders(const std::filesystem::path& argv0) {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path source = std::filesystem::path(HYDRO_SOURCE_DIR) / "cases";
  if (std::filesystem::is_directory(source)) out.push_back(source);
  if (!argv0.empty()) {
    std::error_code ec;
    auto dir = std::filesystem::weakly_canonical(argv0, ec).parent_path();
    for (int up = 0; up < 5 && !dir.empty(); ++up, dir = dir.parent_path()) {
      const auto candidate = dir / "cases";
      if (std::filesystem::is_directory(candidate) &&
          std::find(out.begin(), out.end(), candidate) == out.end()) {
        out.push_back(candidate);
        break;
      }
      if (dir == dir.parent_path()) break;
    }
  }
  return out;
}

std::vector<std::filesystem::path> list_cases(const std::filesystem::path& argv0) {
  std::vector<std::filesystem::path> out;
  const auto folders = case_folders(argv0);
  if (folders.empty()) return out;
  for (const auto& e : std::filesystem::directory_iterator(folders.front()))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::filesystem::path find_case(const std::string& name_or_path,
                                const std::filesystem::path& argv0) {
  const std::filesystem::path p(name_or_path);
  if (std::filesystem::is_regular_file(p)) return p;
  if (std::filesystem::is_directory(p)) throw Error(name_or_path + ": a folder, not a case file");
  if (name_or_path.find('/') != std::string::npos || p.extension() == ".toml")
    throw Error(name_or_path + ": no such case file");
  for (const auto& folder : case_folders(argv0))
    if (std::filesystem::is_regular_file(folder / (name_or_path + ".toml")))
      return folder / (name_or_path + ".toml");
  std::string known;
  for (const auto& f : list_cases(argv0)) known += (known.empty() ? "" : ", ") + f.stem().string();
  throw Error("no case '" + name_or_path + "' (known: " + known + "; or give a path)");
}

std::vector<std::filesystem::path> find_cases(const std::string& name,
                                              const std::filesystem::path& argv0) {
  std::vector<std::filesystem::path> family;
  for (const auto& f : list_cases(argv0))
    if (f.stem().string().starts_with(name + "-")) family.push_back(f);
  try {
    return {find_case(name, argv0)};
  } catch (const Error&) {
    if (family.empty()) throw;
  }
  return family;
}

std::string show_case(const Case& c) {
  std::ostringstream os;
  os << "# " << c.file.string() << ", fully resolved (each line works as --set key=value)\n";
  for (const auto& [k, v] : c.resolved) os << k << " = " << v << '\n';
  os << "\n# every case key: default (\"required\" when none), meaning\n" << key_table_text();
  return os.str();
}

}  // namespace hydro::verification
