#pragma once
// Sweep expansion: the Cartesian product of a case's axes (resolution x kernel x eta x method
// x riemann x limiter x cfl), with the axes a method does not use collapsed so that no run is
// repeated, and a stable run id per point (the hash of the full configuration and version).
#include <string>
#include <vector>

#include "verification/case.hpp"

namespace hydro::verification {

/// The axes `method` uses (methods.hpp); the others are collapsed to one point and written as
/// null. Error for an unknown method.
inline const Axes& axes_of(const std::string& method) {
  return method_info(method).axes;
}

/// One point of a sweep: the method choice (unused axes keep their defaults; the options of
/// the method's family from the case) and its id.
struct SweepPoint {
  MethodChoice choice;
  std::string id;
};

/// Axes given on the command line (empty = as in the case); `quick` applies [quick] first.
struct SweepOverrides {
  SweepAxes axes;
  bool quick = false;
};

/// Parses a comma-separated command-line list for one axis ("all" allowed for kernels,
/// riemann and limiter); `option` names the option in errors ("--methods").
void parse_axis_option(SweepAxes& axes, const std::string& option, const std::string& list);

/// The points of `c`'s sweep after [quick] (if asked), each method's own axes ([sweep.METHOD],
/// then [quick.METHOD] if asked) and the command-line overrides, in the order method, kernel,
/// eta, riemann, limiter, cfl, resolution (innermost), without duplicates.
std::vector<SweepPoint> expand(const Case& c, const SweepOverrides& overrides = {});

/// The stable id of one run: FNV-1a 64 of the scene's resolved keys, the used axes of the
/// choice, the run limits and HYDRO_VERSION, as 16 hex digits.
std::string run_id(const Case& c, const MethodChoice& choice);

/// A one-line label of the used axes of a choice ("grid-muscl hllc vanleer cfl=0.8 n=200").
std::string label(const MethodChoice& choice);

}  // namespace hydro::verification
