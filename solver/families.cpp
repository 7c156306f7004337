#include "solver/families.hpp"

#include <string>
#include <vector>

#include "solver/choices.hpp"
#include "solver/error.hpp"
#include "solver/run_config.hpp"

namespace hydro {

std::span<const MethodInfo> methods() {
  static const std::vector<MethodInfo> all = [] {
    std::vector<MethodInfo> out;
    for_each_family([&]<class F>() {
      for (const MethodInfo& m : F::methods) out.push_back(m);
    });
    return out;
  }();
  return all;
}

std::span<const std::string_view> method_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const MethodInfo& m : methods()) out.push_back(m.name);
    return out;
  }();
  return names;
}

const MethodInfo& method_info(std::string_view name) {
  for (const MethodInfo& m : methods())
    if (m.name == name) return m;
  throw Error("unknown method '" + std::string(name) + "' (known: " + joined(method_names()) + ")");
}

RunResult run_method(const RunConfig& config) {
  const std::string_view family = method_info(config.choice.method).family;
  RunResult result;
  for_each_family([&]<class F>() {
    if (F::name != family) return;
    check_memory(config, F::bytes_per_element);
    if (config.threads > 1 && estimated_elements(config) < F::min_elements_for_threads) {
      RunConfig single = config;  // too small for threads to pay
      single.threads = 1;
      result = F::run(single);
    } else {
      result = F::run(config);
    }
  });
  return result;
}

}  // namespace hydro
