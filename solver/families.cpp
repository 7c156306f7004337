#include "solver/families.hpp"

#include <string>
#include <vector>

#include "solver/choices.hpp"
#include "solver/error.hpp"
#include "solver/run_config.hpp"

namespace hydro {

namespace {

/// The built-in methods, then the added ones, and their names.
struct MethodList {
  std::vector<MethodInfo> all;
  std::vector<std::string_view> names;
};

MethodList& method_list() {
  static MethodList list = [] {
    MethodList l;
    for_each_family([&]<class F>() {
      for (const MethodInfo& m : F::methods) l.all.push_back(m);
    });
    for (const MethodInfo& m : l.all) l.names.push_back(m.name);
    return l;
  }();
  return list;
}

}  // namespace

std::span<const MethodInfo> methods() {
  return method_list().all;
}

std::span<const std::string_view> method_names() {
  return method_list().names;
}

void add_method(const MethodInfo& info) {
  MethodList& l = method_list();
  for (std::string_view n : l.names)
    if (n == info.name) throw Error("method '" + std::string(info.name) + "' exists already");
  l.all.push_back(info);
  l.names.push_back(info.name);
}

const MethodInfo& method_info(std::string_view name) {
  for (const MethodInfo& m : methods())
    if (m.name == name) return m;
  throw Error("unknown method '" + std::string(name) + "' (known: " + joined(method_names()) + ")");
}

RunResult run_method(const RunConfig& config) {
  const std::string_view family = method_info(config.choice.method).family;
  RunResult result;
  bool ran = false;
  for_each_family([&]<class F>() {
    if (F::name != family) return;
    ran = true;
    check_memory(config, F::bytes_per_element);
    if (config.threads > 1 && estimated_elements(config) < F::min_elements_for_threads) {
      RunConfig single = config;  // too small for threads to pay
      single.threads = 1;
      result = F::run(single);
    } else {
      result = F::run(config);
    }
  });
  if (!ran)
    throw Error("method '" + config.choice.method + "' is not run by this library (family " +
                std::string(family) + ")");
  return result;
}

}  // namespace hydro
